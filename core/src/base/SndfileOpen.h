#pragma once
// Opening and checking an audio file with libsndfile, shared by the whole-file and the streamed
// reader: the messages for missing files, folders, unparsable formats and non-finite samples.
#include <sndfile.h>

#include <cstddef>
#include <memory>
#include <string>

namespace parley {

struct SndfileCloser {
    void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

// Throws parley::Error naming the file and the problem; `info` is filled on success.
SndfilePtr openForReading(const std::string& path, SF_INFO& info);

// Float WAVs can hold NaN/Inf, which the model would spread to every frame: throws naming the
// file, the first bad sample, its channel and time. `framesBefore`: frames decoded before `data`.
void requireFiniteAudio(const std::string& path, const float* data, std::size_t count, std::size_t framesBefore,
                        int channels, int sampleRate);

}  // namespace parley
