#pragma once
// Other topologies of the same surface, for benchmarks and tests of retargeting (and for users
// who want a lighter or denser character): 1-to-4 midpoint subdivision, and quadric decimation
// (OpenMesh's decimater). Each result says which input vertices every output vertex comes from,
// so the motion of the input can be sampled exactly at the output's vertices.
#include <cstdint>
#include <utility>
#include <vector>

#include "parley/base/Mesh.h"

namespace parley::character {

struct ResampledMesh {
    Mesh mesh;
    // Per output vertex: (input vertex, weight) pairs whose weighted sum is its position.
    std::vector<std::vector<std::pair<std::uint32_t, float>>> source;
};

// Every triangle (polygons are fan-triangulated) split in four at its edge midpoints.
ResampledMesh subdivideMidpoints(const Mesh& input);
// Edge collapses that keep surviving vertices where they were, down to about `vertices`
// vertices. Non-manifold faces of the input are dropped.
ResampledMesh decimateMesh(const Mesh& input, std::size_t vertices);

}  // namespace parley::character
