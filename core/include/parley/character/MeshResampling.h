#pragma once
// Other topologies of the same surface, for benchmarks and tests of retargeting (and for users
// who want a lighter or denser character): 1-to-4 midpoint subdivision, and quadric decimation
// (OpenMesh's decimater). Each result says which input vertices every output vertex comes from,
// so the motion of the input can be sampled exactly at the output's vertices.
#include <cstdint>
#include <utility>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"

namespace parley::character {

struct ResampledMesh {
    Mesh mesh;
    // Per output vertex: (input vertex, weight) pairs whose weighted sum is its position.
    std::vector<std::vector<std::pair<std::uint32_t, float>>> source;
};

// Every triangle (polygons are fan-triangulated) split in four at its edge midpoints.
ResampledMesh subdivideMidpoints(const Mesh& input);
struct DecimationOptions {
    // Open borders and seams (where vertices are split, as at UV seams) keep every vertex, so the
    // result has no cracks the input lacks; faces OpenMesh refuses (non-manifold ones) keep their
    // vertices and are put back, so it has no new holes either. Off: both are decimated/dropped.
    bool keepBorders = false;
    // Refuse collapses that would tilt a triangle by more than 45 degrees (or flip it) or make it a sliver
    // (thinner than 1:5; long thin triangles shade in streaks), as a mesh for display needs.
    bool wellShaped = false;
};

// Edge collapses that keep surviving vertices where they were, down to about `vertices`
// vertices (fewer collapses where the options forbid them). Output vertices are in the input's
// order. Non-manifold faces of the input are dropped unless options.keepBorders. Throws
// parley::Cancelled when `progress` is cancelled (polled every few thousand collapses).
ResampledMesh decimateMesh(const Mesh& input, std::size_t vertices, const DecimationOptions& options = {},
                           const Progress& progress = {});

}  // namespace parley::character
