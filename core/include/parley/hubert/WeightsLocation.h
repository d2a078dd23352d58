#pragma once
// Where HuBERT weights live. Nothing is downloaded: users fetch the Hugging Face files themselves,
// and when none are found the error says exactly which files to download and where to put them.
#include <optional>
#include <string>
#include <vector>

namespace parley::hubert {

// The checkpoint the paper uses.
constexpr const char* kDefaultHubertRepo = "facebook/hubert-large-ll60k";

// $PARLEY_HUBERT_DIR, else $XDG_DATA_HOME/parley/hubert, else ~/.local/share/parley/hubert.
std::string defaultWeightsRoot();
// defaultWeightsRoot()/hubert-large-ll60k: where the instructions tell users to put the files.
std::string defaultWeightsDir();

// A usable weights path: `requested` when given (must exist), else the first folder under
// defaultWeightsRoot() holding model.safetensors (or a .pt/.pth state dict) and config.json,
// hubert-large-ll60k first. Throws parley::Error with download instructions when none is found.
std::string resolveWeights(const std::optional<std::string>& requested);

// The instruction text: which files to download from which Hugging Face repo, and where to.
std::string downloadInstructions();

}  // namespace parley::hubert
