#pragma once
// The metric regions of a dataset from the masks found beside it (lips, upper face, face).
#include "parley/base/Dataset.h"
#include "parley/base/Metrics.h"

namespace parley::model {

// Missing lip/upper masks fall back to all vertices (noted in `warning`, if given).
RegionSet regionsOf(const Dataset& data, std::string* warning = nullptr);

}  // namespace parley::model
