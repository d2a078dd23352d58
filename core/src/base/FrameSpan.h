#pragma once
// A read-only view of consecutive frames of a VertexSequence, so exporters can write a frame
// range at another rate without copying the vertex data.
#include <cstddef>
#include <string>

#include "FramePattern.h"
#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"
#include "parley/base/VertexSequence.h"

namespace parley {

struct FrameSpan {
    const float* data = nullptr;
    std::size_t frames = 0;
    std::size_t vertices = 0;
    double fps = 30.0;

    static FrameSpan of(const VertexSequence& s) { return {s.data.data(), s.frames, s.vertices, s.fps}; }
    const float* frame(std::size_t t) const { return data + t * vertices * 3; }
};

// Throws naming `path` when the sequence's data does not match its frame and vertex counts.
void checkSequenceShape(const std::string& path, const VertexSequence& s);

void writePc2Span(const std::string& path, const FrameSpan& span, float startFrame, const Progress& progress);
void writeMddSpan(const std::string& path, const FrameSpan& span, const Progress& progress);
// Frame t goes to pattern.name(firstNumber + t). All frames are written into a hidden staging
// folder first and moved into place only when every one succeeded, so a failed or cancelled
// export leaves the target folder exactly as it was.
void writeObjSpan(const FramePattern& pattern, const FrameSpan& span, const Mesh& topology, long firstNumber,
                  const Progress& progress);

}  // namespace parley
