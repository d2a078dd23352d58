#include "parley/synth/RigFieldMagnitudes.h"

#include <cmath>

namespace parley::synth {

RigFieldMagnitudes rigFieldMagnitudes(const FaceRig& rig) {
    RigFieldMagnitudes out;
    const std::vector<float> neutral = rig.evaluate(RigControls{});
    out.vertices = neutral.size() / 3;
    for (const auto& [name, field] : RigControls::fields()) {
        RigControls c;
        c.*field = 1.0;
        const std::vector<float> posed = rig.evaluate(c);
        out.controls.emplace_back(name);
        for (std::size_t v = 0; v < out.vertices; ++v) {
            const double dx = posed[3 * v] - neutral[3 * v], dy = posed[3 * v + 1] - neutral[3 * v + 1],
                         dz = posed[3 * v + 2] - neutral[3 * v + 2];
            out.magnitudes.push_back(float(std::sqrt(dx * dx + dy * dy + dz * dz)));
        }
    }
    return out;
}

}  // namespace parley::synth
