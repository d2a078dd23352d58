// libFuzzer target for OFF meshes: OffStructureCheck (counts against the file size) then OpenMesh's reader, through
// readMesh, which also validates every index.
#include "FuzzReaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return parley::fuzz::fuzzMesh(data, size, "input.off");
}
