#pragma once
// Where HuBERT weights live. Nothing is downloaded: users fetch the Hugging Face files themselves,
// and when none are found the error says exactly which files to download and where to put them.
#include <optional>
#include <string>

#include "parley/base/Error.h"
#include <vector>

namespace parley::hubert {

// The checkpoint the paper uses.
constexpr const char* kDefaultHubertRepo = "facebook/hubert-large-ll60k";

// $PARLEY_HUBERT_DIR, else $XDG_DATA_HOME/parley/hubert, else ~/.local/share/parley/hubert.
std::string defaultWeightsRoot();
// defaultWeightsRoot()/hubert-large-ll60k: where the instructions tell users to put the files.
std::string defaultWeightsDir();

// No HuBERT weights where they were looked for. A type of its own, so the GUI can offer the
// download instructions (and the Preferences) by catching it instead of matching message text.
class WeightsNotFound : public Error {
public:
    using Error::Error;
};

// A usable weights path: `requested` when given (must exist), else the first folder under
// defaultWeightsRoot() holding model.safetensors (or a .pt/.pth state dict) and config.json,
// hubert-large-ll60k first. Throws WeightsNotFound, with the download instructions, when none is.
std::string resolveWeights(const std::optional<std::string>& requested);

// The instruction text: which files to download from which Hugging Face repo, and where to.
std::string downloadInstructions();

}  // namespace parley::hubert
