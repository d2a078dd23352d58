#pragma once
// How local the elements of W are (the regional nature, paper Fig. 7). An element's
// concentration is the smallest fraction of the vertices that together hold `massFraction`
// (90%) of its per-vertex magnitude |W_c,v| = sqrt(x^2 + y^2 + z^2): small means local. The W
// inspector and `parley-cli info MODEL` both report these figures, from this one function.
#include <cstddef>
#include <vector>

#include "parley/base/RegionMask.h"

namespace parley {

struct ElementLocality {
    std::vector<float> concentration;  // per element, (0, 1]; 1 for an element with no mass
    std::vector<double> mass;          // per element, the sum of its per-vertex magnitudes
    double totalMass = 0;              // over all elements
    std::size_t unused = 0;            // elements that are exactly zero (drive nothing)
    double median = 1.0;               // over the used elements
    double mean = 1.0;
    // Share of W's total magnitude on vertices outside `inside` (the face mask); -1 without a mask.
    double outsideShare = -1.0;
};

// `magnitudes` row-major C x N (Animator::elementMagnitudes()); `inside` optional.
ElementLocality elementLocality(const std::vector<float>& magnitudes, std::size_t channels, std::size_t vertices,
                                const VertexIndices* inside = nullptr, double massFraction = 0.9);

}  // namespace parley
