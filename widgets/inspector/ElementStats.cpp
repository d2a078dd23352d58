#include "inspector/ElementStats.h"

#include <algorithm>
#include <numeric>

#include "parley/model/ElementLocality.h"

namespace parley::widgets {

std::vector<ElementStat> elementStatistics(const std::vector<float>& m, std::size_t channels, std::size_t vertices,
                                           const float* positions, double massFraction) {
    std::vector<ElementStat> out;
    if (vertices == 0 || m.size() < channels * vertices) return out;
    const ElementLocality locality = elementLocality(m, channels, vertices, nullptr, massFraction);
    for (std::size_t c = 0; c < channels; ++c) {
        const float* row = m.data() + c * vertices;
        ElementStat s;
        s.element = int(c);
        s.concentration = locality.concentration[c];
        double total = 0;
        glm::dvec3 centroid(0.0);
        for (std::size_t v = 0; v < vertices; ++v) {
            total += row[v];
            s.peak = std::max(s.peak, row[v]);
            if (positions)
                centroid += double(row[v]) * glm::dvec3(positions[v * 3], positions[v * 3 + 1], positions[v * 3 + 2]);
        }
        s.mass = float(total);
        if (total > 0) s.centroid = glm::vec3(centroid / total);
        out.push_back(s);
    }
    return out;
}

std::vector<int> orderElements(const std::vector<ElementStat>& stats, ElementOrder order) {
    std::vector<int> idx(stats.size());
    std::iota(idx.begin(), idx.end(), 0);
    if (order == ElementOrder::Locality)
        std::stable_sort(idx.begin(), idx.end(),
                         [&](int a, int b) { return stats[a].concentration < stats[b].concentration; });
    else if (order == ElementOrder::Position)
        std::stable_sort(idx.begin(), idx.end(),
                         [&](int a, int b) { return stats[a].centroid.y > stats[b].centroid.y; });
    for (int& i : idx) i = stats[i].element;
    return idx;
}

}  // namespace parley::widgets
