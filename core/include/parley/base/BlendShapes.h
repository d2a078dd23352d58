#pragma once
// A linear blend-shape model of a fixed topology: frame(t) = rest + sum_c weight[t][c] * target[c].
// Parley's output is exactly this (template + alpha * W^T z(t)), so the targets are the rows of
// alpha * W and the weights the decoded motion features; exports hand that structure on (glTF
// morph targets, a weights table) instead of a per-frame vertex cache.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "parley/base/RegionMask.h"
#include "parley/base/VertexSequence.h"

namespace parley {

struct BlendShapes {
    std::vector<std::string> names;  // one per target, e.g. "e34_lips"
    std::size_t vertices = 0;
    std::vector<float> targets;  // count() x 3N per-vertex displacements, row-major

    std::size_t count() const { return names.size(); }
    const float* target(std::size_t c) const { return targets.data() + c * vertices * 3; }
    float* target(std::size_t c) { return targets.data() + c * vertices * 3; }
};

// The per-frame weights of the targets (the weights table of the exports).
struct BlendShapeWeights {
    std::vector<std::string> names;  // one per column, in the targets' order
    std::size_t frames = 0;
    double fps = 30.0;
    std::vector<float> values;  // frames x names.size(), row-major

    std::size_t count() const { return names.size(); }
    const float* frame(std::size_t t) const { return values.data() + t * names.size(); }
};

// rest (3N floats) + weights x targets for every frame. Throws parley::Error when the counts of
// targets and weight columns differ.
VertexSequence evaluateBlendShapes(const std::vector<float>& rest, const BlendShapes& shapes,
                                   const BlendShapeWeights& weights);

// Names "e<index>_<region>": the smallest of `masks` (name -> vertex indices) that holds at least
// half of the element's displacement magnitude, "e<index>" when none does. The index stays first
// so edited tables map back to elements whatever the region names. One name per target of
// `shapes.targets` (its names may still be empty).
std::vector<std::string> elementNames(const BlendShapes& shapes, const std::map<std::string, VertexIndices>& masks);

}  // namespace parley
