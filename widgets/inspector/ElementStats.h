#pragma once
// Per-element figures of W (the regional nature): how concentrated each element's per-vertex
// magnitude is, and where on the face it sits. The sparsity figure is the smallest fraction of
// vertices that together hold `massFraction` (90%) of the element's mass — small means local
// (parley::elementLocality, the same figure `parley-cli info MODEL` prints).
#include <glm/glm.hpp>
#include <vector>

namespace parley::widgets {

struct ElementStat {
    int element = 0;
    float concentration = 1.f;  // fraction of vertices holding massFraction of the mass, (0, 1]
    float peak = 0.f;           // the largest per-vertex magnitude
    float mass = 0.f;           // sum of magnitudes
    glm::vec3 centroid{0.f};    // magnitude-weighted mean position (needs positions)
};

enum class ElementOrder { Locality, Position, Index };

// `magnitudes` row-major C x N; `positions` (3N) may be null (centroids stay 0).
std::vector<ElementStat> elementStatistics(const std::vector<float>& magnitudes, std::size_t channels,
                                           std::size_t vertices, const float* positions = nullptr,
                                           double massFraction = 0.9);
// Element indices in display order: most local first, top-to-bottom of the face, or by index.
std::vector<int> orderElements(const std::vector<ElementStat>& stats, ElementOrder order);

}  // namespace parley::widgets
