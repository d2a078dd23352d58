// libFuzzer target for the dataset manifest reader (parley-dataset.json / parley-corpus.json:
// fps and the train/val/test split lists in their three spellings).
#include <cmath>

#include "FuzzInput.h"
#include "base/DatasetManifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "parley-dataset.json");
    try {
        const datasets::DatasetManifest manifest = datasets::readManifest(path);
        if (manifest.fps) fuzz::require(std::isfinite(*manifest.fps) && *manifest.fps > 0, "fps is positive");
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
