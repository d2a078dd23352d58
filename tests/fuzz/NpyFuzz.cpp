// libFuzzer target for the .npy reader (header dict, versions 1-3, dtypes, shape x size checks):
// readNpyShape, readNpy and readSequenceNpy on the same bytes.
#include <cmath>

#include "FuzzInput.h"
#include "parley/base/Npy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "input.npy");
    try {
        (void)readNpyShape(path);
        const NpyArray array = readNpy(path);
        std::size_t count = 1;
        for (std::size_t d : array.shape) count *= d;
        fuzz::require(array.data.size() == count, "npy data size matches its shape");
        const VertexSequence s = readSequenceNpy(path, 30.0);
        fuzz::require(s.data.size() == s.frames * s.vertices * 3, "sequence size matches frames x vertices");
        for (float v : s.data) fuzz::require(std::isfinite(v), "npy sequences are finite");
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
