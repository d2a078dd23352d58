#pragma once
// A read-only view of consecutive frames of a VertexSequence, so exporters can write a frame
// range at another rate without copying the vertex data.
#include <cstddef>
#include <string>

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

}  // namespace parley
