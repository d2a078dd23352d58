#pragma once
// CPU-side geometry for drawing: polygons triangulated (fans), the unique polygon edges for the
// wireframe (quads stay quads), area-weighted vertex normals recomputed per frame, bounds, and
// the per-vertex motion magnitude of a sequence (std of position over time, paper Fig. 4).
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"

namespace parley::widgets {

struct RenderTopology {
    std::size_t vertices = 0;
    std::vector<std::uint32_t> triangles;  // 3 per triangle
    std::vector<std::uint32_t> edges;      // 2 per unique polygon edge
    // Which side faces out, when that is certain: the mesh is closed and consistently wound
    // (every directed edge has exactly one opposite), so the back faces can never be seen and
    // the renderer may cull them — half the triangles, which matters on a software renderer.
    enum class Cull { None, Back, Front } cull = Cull::None;
};

RenderTopology buildRenderTopology(const parley::Mesh& mesh);

// Scales a summed normal to unit length; a zero sum (no area around the vertex) points along +z.
inline void normaliseOrUp(float* q) {
    const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (len > 0) {
        q[0] /= len;
        q[1] /= len;
        q[2] /= len;
    } else {
        q[2] = 1.f;
    }
}

// normals (3N) = normalised sum of the incident triangles' area-weighted normals.
void computeVertexNormals(const float* positions, std::size_t vertexCount, const std::vector<std::uint32_t>& triangles,
                          std::vector<float>& normals);

struct Bounds {
    glm::vec3 center{0.f};
    float radius = 0.f;
};
Bounds boundsOf(const float* positions, std::size_t vertexCount);

// sqrt(mean_t |x_t - mean(x)|^2) per vertex; empty for fewer than 2 frames.
std::vector<float> motionMagnitude(const parley::VertexSequence& sequence);

// Splits every polygon edge at its midpoint (each triangle into 4) — used to make dense test and
// benchmark meshes of realistic structure from a real template.
parley::Mesh subdivideMidpoint(const parley::Mesh& mesh);
// The same for the triangles (of buildRenderTopology) marked in `refine`, plus those with two
// split edges; a neighbour with one split edge is halved, so the mesh stays closed and
// consistently wound (a character's denser face on the template's head).
parley::Mesh subdivideMidpoint(const parley::Mesh& mesh, std::vector<char> refine);

}  // namespace parley::widgets
