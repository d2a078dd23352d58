#pragma once
// The format backends of SequenceStream: each takes frames in order as they are made and makes
// them appear at the target only on commit (a temporary file renamed over the cache, a staging
// folder swapped with the OBJ folder), so memory stays flat in the length and a failed,
// cancelled or killed export leaves the previous file or folder as it was.
#include <cstddef>
#include <memory>
#include <string>

#include "FramePattern.h"
#include "parley/base/Mesh.h"
#include "parley/base/SequenceIO.h"

namespace parley {

class SequenceSink {
public:
    virtual ~SequenceSink() = default;
    virtual void append(const float* frames, std::size_t count) = 0;
    virtual void commit() = 0;  // called once, after exactly the announced frames
};

// .npy, .pc2 or .mdd at `path`: their headers hold the frame count, so it is given up front.
std::unique_ptr<SequenceSink> makeCacheSink(SequenceFormat format, const std::string& path, std::size_t frames,
                                            std::size_t vertices, double fps, float startFrame);

// Frame t goes to pattern.name(firstNumber + t).
std::unique_ptr<SequenceSink> makeObjSink(const FramePattern& pattern, std::size_t frames, std::size_t vertices,
                                          const Mesh& topology, long firstNumber);

}  // namespace parley
