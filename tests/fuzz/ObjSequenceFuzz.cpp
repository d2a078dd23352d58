// libFuzzer target for the OBJ-sequence frame scanner (only `v` lines, parsed with from_chars),
// on a single .obj file read as a one-frame sequence.
#include <cmath>

#include "FuzzInput.h"
#include "parley/base/SequenceIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "frame.obj");
    try {
        const VertexSequence s = readObjSequence(path, 30.0);
        fuzz::require(s.frames == 1 && s.vertices > 0, "one file is one frame with vertices");
        fuzz::require(s.data.size() == s.vertices * 3, "frame size matches its vertices");
        for (float v : s.data) fuzz::require(std::isfinite(v), "OBJ frames are finite");
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
