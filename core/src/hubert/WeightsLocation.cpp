#include "parley/hubert/WeightsLocation.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "parley/base/Error.h"

namespace fs = std::filesystem;

namespace parley::hubert {
namespace {

bool holdsWeights(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return false;
    const bool config = fs::exists(dir / "config.json", ec);
    for (const char* f : {"model.safetensors", "pytorch_model.bin", "model.pt", "model.pth"})
        if (fs::exists(dir / f, ec) && (config || std::string(f) != "model.safetensors")) return true;
    return false;
}

}  // namespace

std::string defaultWeightsRoot() {
    if (const char* dir = std::getenv("PARLEY_HUBERT_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
        return (fs::path(xdg) / "parley" / "hubert").string();
    const char* home = std::getenv("HOME");
    return (fs::path(home && *home ? home : ".") / ".local" / "share" / "parley" / "hubert").string();
}

std::string defaultWeightsDir() { return (fs::path(defaultWeightsRoot()) / "hubert-large-ll60k").string(); }

std::string downloadInstructions() {
    return std::string(
               "no HuBERT weights found. Download model.safetensors, config.json and "
               "preprocessor_config.json of ") +
           kDefaultHubertRepo + " from https://huggingface.co/" + kDefaultHubertRepo + "/tree/main into " +
           defaultWeightsDir() + "/ (or any facebook/hubert-* or wav2vec2 model into its own folder under " +
           defaultWeightsRoot() + "/), or pass the folder or file explicitly (--weights / --hubert DIR|FILE)";
}

std::string resolveWeights(const std::optional<std::string>& requested) {
    std::error_code ec;
    if (requested && !requested->empty()) {
        if (!fs::exists(*requested, ec))
            throw WeightsNotFound(*requested, "no such file or folder. " + downloadInstructions());
        return *requested;
    }
    const fs::path root(defaultWeightsRoot());
    if (holdsWeights(defaultWeightsDir())) return defaultWeightsDir();
    if (fs::is_directory(root, ec)) {
        std::vector<fs::path> candidates;
        for (const auto& entry : fs::directory_iterator(root, ec))
            if (holdsWeights(entry.path())) candidates.push_back(entry.path());
        std::sort(candidates.begin(), candidates.end());
        if (!candidates.empty()) return candidates.front().string();
    }
    throw WeightsNotFound(downloadInstructions());
}

}  // namespace parley::hubert
