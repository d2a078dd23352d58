#pragma once
// The procedural head's lip gap per frame (upper to lower lip midline, metres): what the corpus
// tests check closures and openings with.
#include <cmath>
#include <vector>

#include "parley/base/VertexSequence.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::test {

inline std::vector<double> lipGaps(const VertexSequence& seq, const synth::HeadModel& head) {
    std::vector<double> gap(seq.frames);
    const std::size_t u = head.upperLipMid(), l = head.lowerLipMid();
    for (std::size_t f = 0; f < seq.frames; ++f) {
        const float* p = seq.frame(f);
        gap[f] = std::sqrt(std::pow(p[3 * u] - p[3 * l], 2) + std::pow(p[3 * u + 1] - p[3 * l + 1], 2) +
                           std::pow(p[3 * u + 2] - p[3 * l + 2], 2));
    }
    return gap;
}

}  // namespace parley::test
