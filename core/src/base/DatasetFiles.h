#pragma once
// File-name helpers shared by the dataset loader: which extensions are audio or meshes, and
// sorted folder listings (directory order is arbitrary; datasets must load deterministically).
#include <filesystem>
#include <string>
#include <vector>

namespace parley::datasets {

bool isAudioFile(const std::filesystem::path& p);
bool isMeshFile(const std::filesystem::path& p);
std::vector<std::filesystem::path> sortedEntries(const std::filesystem::path& folder, bool directories);

}  // namespace parley::datasets
