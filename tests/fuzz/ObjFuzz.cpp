// libFuzzer target for the native OBJ reader (v/vt/f lines, negative indices, groups, materials), through readMesh,
// which also validates every index.
#include "FuzzReaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return parley::fuzz::fuzzMesh(data, size, "input.obj");
}
