// libFuzzer target for the MDD point-cache reader (header counts against the file size, frame
// data, finiteness).
#include "FuzzReaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return parley::fuzz::fuzzPointCache(data, size, "input.mdd",
                                        [](const std::string& path) { return parley::readMdd(path, 30.0); });
}
