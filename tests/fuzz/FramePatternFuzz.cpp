// libFuzzer target for OBJ-sequence frame patterns ("frames/face_####.obj", "face_%04d.obj"): the
// input is the path itself. A parsed pattern must match the names it makes.
#include "FuzzInput.h"
#include "base/FramePattern.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path(reinterpret_cast<const char*>(data), size);
    if (path.find('\0') != std::string::npos) return 0;  // no path holds one
    (void)hasObjExtension(path);
    try {
        const std::optional<FramePattern> pattern = parseFramePattern(path);
        if (!pattern) return 0;
        fuzz::require(pattern->width >= 1, "a pattern has at least one digit");
        (void)pattern->display();
        (void)pattern->match(path);
        if (pattern->width <= 9)
            for (long n : {0L, 7L, 123456789L})
                fuzz::require(pattern->match(pattern->name(n)) == n, "a pattern matches the names it makes");
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
