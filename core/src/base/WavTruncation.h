#pragma once
// libsndfile reads a WAV whose data chunk promises more bytes than the file holds without an
// error: it quietly shortens the clip, so a file cut off by a failed copy animates half its
// frames with exit status 0. This looks at the RIFF chunks itself to say so.
#include <optional>
#include <string>

namespace parley {

// The problem, e.g. "truncated WAV: the header promises 3.200 s of audio, the file holds
// 1.600 s", when `path` is a RIFF/WAVE file whose data chunk runs past the end of the file;
// nullopt otherwise (also for the 0 / 0xFFFFFFFF sizes streaming recorders leave in the header).
std::optional<std::string> wavTruncation(const std::string& path);

}  // namespace parley
