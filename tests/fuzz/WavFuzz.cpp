// libFuzzer target for the WAV truncation check (the RIFF chunk walk done before libsndfile
// decodes a clip). It reports a problem or nothing; it never throws.
#include "FuzzInput.h"
#include "base/WavTruncation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "input.wav");
    const std::optional<std::string> problem = wavTruncation(path);
    if (problem) fuzz::require(problem->rfind("truncated WAV", 0) == 0, "the problem says what it is");
    return 0;
}
