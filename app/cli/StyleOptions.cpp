#include "StyleOptions.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"
#include "parley/base/SequenceIO.h"

namespace parley::cli {

// CLIP or CLIP:WEIGHT (the weight is the part after the last ':' if it is a number).
std::pair<std::string, float> parseStyle(const std::string& spec) {
    const auto colon = spec.rfind(':');
    if (colon != std::string::npos && colon + 1 < spec.size()) {
        const std::string w = spec.substr(colon + 1);
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (end && *end == '\0') {
            if (v < 0) throw Error("--style " + spec + ": the weight must be >= 0");
            return {spec.substr(0, colon), float(v)};
        }
    }
    return {spec, 1.f};
}

// One gain per element: whitespace/comma separated numbers, or a JSON array of them.
std::vector<float> readGains(const std::string& path, std::size_t channels) {
    std::ifstream in(path);
    if (!in) throw Error(path, "cannot open gains file");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    for (char& c : s)
        if (c == ',' || c == '[' || c == ']') c = ' ';
    std::istringstream values(s);
    std::vector<float> gains;
    std::string token;
    while (values >> token) {
        char* end = nullptr;
        const float v = std::strtof(token.c_str(), &end);
        if (!end || *end != '\0') throw Error(path, "not a number: '" + token + "'");
        gains.push_back(v);
    }
    requireFinite(path, gains.data(), gains.size(), "gains");
    if (gains.size() != channels)
        throw Error(path, "has " + std::to_string(gains.size()) + " gains, the model has " + std::to_string(channels) +
                              " elements");
    return gains;
}

model::StyleStats styleMix(const model::Animator& animator, const std::vector<std::string>& specs, const Mesh& templ) {
    if (specs.empty()) return animator.neutralStyle();
    std::vector<model::WeightedStyle> mix;
    for (const auto& spec : specs) {
        auto [path, weight] = parseStyle(spec);
        const auto clip = readSequence(path, animator.info().fps, animator.info().vertexCount);
        mix.push_back({animator.styleOf(clip, templ), weight});
    }
    return model::Animator::mix(mix);
}

}  // namespace parley::cli
