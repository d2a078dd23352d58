#include "engine/RegionalGains.h"

namespace parley::widgets {

std::vector<float> regionShares(const QVector<int>& region, const std::vector<float>& magnitudes, std::size_t channels,
                                std::size_t vertices) {
    std::vector<float> shares(channels, 0.f);
    if (magnitudes.size() < channels * vertices) return shares;
    std::vector<char> inside(vertices, 0);
    for (int v : region)
        if (v >= 0 && std::size_t(v) < vertices) inside[v] = 1;
    for (std::size_t c = 0; c < channels; ++c) {
        const float* row = magnitudes.data() + c * vertices;
        double total = 0, in = 0;
        for (std::size_t v = 0; v < vertices; ++v) {
            total += row[v];
            if (inside[v]) in += row[v];
        }
        shares[c] = total > 0 ? float(in / total) : 0.f;
    }
    return shares;
}

std::vector<float> elementGainsFor(const QVector<RegionAdjustment>& regions, const std::vector<float>& magnitudes,
                                   std::size_t channels, std::size_t vertices) {
    std::vector<float> gains(channels, 1.f);
    for (const RegionAdjustment& r : regions) {
        for (int c : r.elements)
            if (c >= 0 && std::size_t(c) < channels) gains[c] *= float(r.gain);
        if (!r.vertices.isEmpty()) {
            const std::vector<float> share = regionShares(r.vertices, magnitudes, channels, vertices);
            for (std::size_t c = 0; c < channels; ++c) gains[c] *= float(1.0 + (r.gain - 1.0) * share[c]);
        }
    }
    return gains;
}

}  // namespace parley::widgets
