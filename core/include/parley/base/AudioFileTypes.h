#pragma once
// The one list of audio file suffixes Parley offers and recognises (file dialogs, drops, dataset
// folders, the sample folder): the containers Debian's libsndfile 1.2 decodes.
#include <filesystem>
#include <string>
#include <vector>

namespace parley {

// Lower case, without the dot: "wav", "flac", ...
const std::vector<std::string>& audioFileSuffixes();

// By suffix, case-insensitively. The contents are checked when the file is read.
bool hasAudioFileSuffix(const std::filesystem::path& path);

}  // namespace parley
