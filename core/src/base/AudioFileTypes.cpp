#include "parley/base/AudioFileTypes.h"

#include <algorithm>
#include <cctype>

namespace parley {

const std::vector<std::string>& audioFileSuffixes() {
    static const std::vector<std::string> suffixes = {"wav", "flac", "ogg",  "oga", "opus",
                                                      "mp3", "aif",  "aiff", "au",  "caf"};
    return suffixes;
}

bool hasAudioFileSuffix(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (ext.size() < 2) return false;
    ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const auto& all = audioFileSuffixes();
    return std::find(all.begin(), all.end(), ext) != all.end();
}

}  // namespace parley
