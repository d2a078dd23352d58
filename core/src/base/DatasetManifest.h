#pragma once
// The optional JSON manifest beside a dataset: parley-corpus.json (written by `parley-cli synth`)
// or parley-dataset.json (a user's own capture). See Dataset.h for the fields read.
#include <optional>
#include <string>

#include "base/DatasetSplitRules.h"

namespace parley::datasets {

struct DatasetManifest {
    std::optional<double> fps;
    std::optional<SplitSpec> splits;
};

// Throws naming the file if it is not JSON or a known field has the wrong type.
DatasetManifest readManifest(const std::string& path);

}  // namespace parley::datasets
