#pragma once
// The style and gains options animate and stream share: --style CLIP[:W] (repeatable, mixed by
// weight) and --gains FILE.
#include <string>
#include <utility>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/model/Animator.h"

namespace parley::cli {

// CLIP or CLIP:WEIGHT (the weight is the part after the last ':' if it is a number).
std::pair<std::string, float> parseStyle(const std::string& spec);
// One gain per element: whitespace/comma separated numbers, or a JSON array of them.
std::vector<float> readGains(const std::string& path, std::size_t channels);
// The mix of the given style specs, or the checkpoint's neutral style when there are none.
model::StyleStats styleMix(const model::Animator& animator, const std::vector<std::string>& specs, const Mesh& templ);

}  // namespace parley::cli
