#include "base/DatasetFiles.h"

#include <algorithm>
#include <cctype>

#include "parley/base/AudioFileTypes.h"

namespace parley::datasets {
namespace {

std::string lowerExtension(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

bool isAudioFile(const std::filesystem::path& p) { return hasAudioFileSuffix(p); }

bool isMeshFile(const std::filesystem::path& p) {
    const std::string ext = lowerExtension(p);
    return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

std::vector<std::filesystem::path> sortedEntries(const std::filesystem::path& folder, bool directories) {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code typeError;
        if (directories ? entry.is_directory(typeError) : entry.is_regular_file(typeError)) out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace parley::datasets
