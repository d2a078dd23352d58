#pragma once
// Where parley-cli finds its bundled resources (the default model, sample audio): the
// PARLEY_RESOURCE_DIR environment variable, the source tree it was built from, the installed
// share directory, and folders beside the executable — in that order.
#include <string>
#include <vector>

namespace parley::cli {

std::vector<std::string> resourceSearchDirs();
// The bundled default checkpoint; throws parley::Error listing the folders searched.
std::string defaultModelPath();

}  // namespace parley::cli
