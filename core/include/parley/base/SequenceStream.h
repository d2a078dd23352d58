#pragma once
// A vertex sequence written frame by frame as it is made, in any of writeSequence's formats: the
// caches' headers hold only counts and the rate, known up front, so frames go to disk as they
// come and memory stays flat in the length of the animation. Atomic like writeSequence: nothing
// appears at the target until commit(); destroyed uncommitted (an error, a cancel) the previous
// file or folder is left as it was, and a killed writer's leftovers are removed by the next write
// of the same target.
#include <cstddef>
#include <memory>
#include <string>

#include "parley/base/Mesh.h"

namespace parley {

class SequenceSink;

class SequenceStream {
public:
    // `frames` is how many will be appended; `topology` gives OBJ frames their faces (required
    // there). `startFrameNumber` as in SequenceWriteOptions. Throws parley::Error naming `path`.
    SequenceStream(const std::string& path, std::size_t frames, std::size_t vertices, double fps,
                   const Mesh* topology = nullptr, double startFrameNumber = 0);
    ~SequenceStream();
    SequenceStream(const SequenceStream&) = delete;
    SequenceStream& operator=(const SequenceStream&) = delete;

    // `count` frames of 3 x vertices floats each; more than announced is an Error.
    void append(const float* frames, std::size_t count);
    void commit();  // an Error unless exactly the announced frames were appended

    std::size_t frames() const { return frames_; }
    std::size_t appended() const { return appended_; }
    std::size_t vertices() const { return vertices_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::size_t frames_, vertices_, appended_ = 0;
    std::unique_ptr<SequenceSink> sink_;
    bool committed_ = false;
};

}  // namespace parley
