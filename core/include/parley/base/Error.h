#pragma once
// Every failure Parley reports to a user is a parley::Error whose message names the file (when
// there is one) and the problem, e.g. "clip.npy: truncated data (expected 4800 bytes, got 512)".
#include <stdexcept>
#include <string>

namespace parley {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    Error(const std::string& path, const std::string& problem)
        : std::runtime_error(path.empty() ? problem : path + ": " + problem) {}
};

// Thrown when a long job notices its cancel token; callers treat it as a clean stop, not a failure.
class Cancelled : public Error {
public:
    Cancelled() : Error("cancelled") {}
};

}  // namespace parley
