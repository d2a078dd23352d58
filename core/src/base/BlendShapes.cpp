// Evaluating blend shapes and naming the model's elements after the region they move.
#include "parley/base/BlendShapes.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"

namespace parley {

VertexSequence evaluateBlendShapes(const std::vector<float>& rest, const BlendShapes& shapes,
                                   const BlendShapeWeights& weights) {
    if (weights.count() != shapes.count())
        throw Error("blend shapes: " + std::to_string(weights.count()) + " weight columns for " +
                    std::to_string(shapes.count()) + " targets");
    if (rest.size() != shapes.vertices * 3 || shapes.targets.size() != shapes.count() * shapes.vertices * 3)
        throw Error("blend shapes: rest positions and targets disagree on the vertex count");
    VertexSequence out(weights.frames, shapes.vertices, weights.fps);
    const std::size_t D = rest.size();
    for (std::size_t t = 0; t < weights.frames; ++t) {
        float* dst = out.frame(t);
        std::copy(rest.begin(), rest.end(), dst);
        const float* w = weights.frame(t);
        for (std::size_t c = 0; c < shapes.count(); ++c) {
            if (w[c] == 0.f) continue;
            const float* d = shapes.target(c);
            for (std::size_t k = 0; k < D; ++k) dst[k] += w[c] * d[k];
        }
    }
    return out;
}

std::vector<std::string> elementNames(const BlendShapes& shapes, const std::map<std::string, VertexIndices>& masks) {
    // Smallest first: "lips" before "face", so an element is named for the most specific region
    // that still holds most of its motion.
    std::vector<const std::pair<const std::string, VertexIndices>*> bySize;
    for (const auto& m : masks) bySize.push_back(&m);
    std::stable_sort(bySize.begin(), bySize.end(), [](auto a, auto b) { return a->second.size() < b->second.size(); });
    std::vector<std::string> names;
    std::vector<double> magnitude(shapes.vertices);
    // From the targets, not the names: this is what gives the names.
    const std::size_t count = shapes.vertices ? shapes.targets.size() / (3 * shapes.vertices) : 0;
    for (std::size_t c = 0; c < count; ++c) {
        const float* d = shapes.target(c);
        double total = 0;
        for (std::size_t v = 0; v < shapes.vertices; ++v) {
            magnitude[v] = std::sqrt(double(d[3 * v]) * d[3 * v] + double(d[3 * v + 1]) * d[3 * v + 1] +
                                     double(d[3 * v + 2]) * d[3 * v + 2]);
            total += magnitude[v];
        }
        std::string name = "e" + std::to_string(c);
        for (const auto* mask : bySize) {
            double inside = 0;
            for (std::uint32_t v : mask->second)
                if (v < shapes.vertices) inside += magnitude[v];
            if (total > 0 && inside >= 0.5 * total) {
                name += "_" + mask->first;
                break;
            }
        }
        names.push_back(name);
    }
    return names;
}

}  // namespace parley
