#pragma once
// --device auto|cpu|cuda[:N]: checked before any work starts, the error naming the option.
#include <string>

#include "Arguments.h"

namespace parley::cli {

// The choice as given (the core resolves it per rank); throws parley::Error "--device cuda: ...".
std::string deviceOption(Arguments& args);

}  // namespace parley::cli
