#pragma once
// The blend-shape half of `parley-cli convert`: a weights table (edited outside Parley) turned
// back into vertex caches or glTF through a model's W, and any vertex sequence projected onto W
// by least squares to export it as blend shapes (with the residual it leaves reported).
#include <string>

#include "Arguments.h"

namespace parley::cli {

// True when `in` or `out` is a weights table or glTF, i.e. when the conversion needs a model.
bool isBlendShapeConversion(const std::string& in, const std::string& out);
int runBlendShapeConvert(const std::string& in, const std::string& out, Arguments& args);

}  // namespace parley::cli
