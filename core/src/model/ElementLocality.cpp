#include "parley/model/ElementLocality.h"

#include <algorithm>
#include <functional>

namespace parley {

ElementLocality elementLocality(const std::vector<float>& m, std::size_t channels, std::size_t vertices,
                                const VertexIndices* inside, double massFraction) {
    ElementLocality out;
    if (channels == 0 || vertices == 0 || m.size() < channels * vertices) return out;
    std::vector<float> sorted(vertices);
    for (std::size_t c = 0; c < channels; ++c) {
        const float* row = m.data() + c * vertices;
        std::copy(row, row + vertices, sorted.begin());
        std::sort(sorted.begin(), sorted.end(), std::greater<float>());
        double mass = 0;
        for (float x : sorted) mass += x;
        out.mass.push_back(mass);
        out.totalMass += mass;
        if (mass <= 0) {
            out.concentration.push_back(1.f);
            ++out.unused;
            continue;
        }
        double acc = 0;
        std::size_t k = 0;
        while (k < vertices && acc < massFraction * mass) acc += sorted[k++];
        out.concentration.push_back(float(k) / float(vertices));
    }
    std::vector<float> c;
    for (std::size_t e = 0; e < channels; ++e)
        if (out.mass[e] > 0) c.push_back(out.concentration[e]);
    if (c.empty()) return out;
    std::sort(c.begin(), c.end());
    out.median = c.size() % 2 ? c[c.size() / 2] : 0.5 * (double(c[c.size() / 2 - 1]) + c[c.size() / 2]);
    out.mean = 0;
    for (float x : c) out.mean += x / double(c.size());
    if (inside && out.totalMass > 0) {
        std::vector<char> in(vertices, 0);
        for (auto v : *inside)
            if (v < vertices) in[v] = 1;
        double outside = 0;
        for (std::size_t e = 0; e < channels; ++e)
            for (std::size_t v = 0; v < vertices; ++v)
                if (!in[v]) outside += m[e * vertices + v];
        out.outsideShare = outside / out.totalMass;
    }
    return out;
}

}  // namespace parley
