#pragma once
// The mesh as glTF wants it: triangles only, and one texture coordinate per vertex, so a vertex
// whose face corners carry different UVs (a seam) becomes one glTF vertex per distinct UV. Every
// glTF vertex remembers the mesh vertex it came from, through which morph targets, normals and
// the animation are mapped; without UVs the vertices are the mesh's own, in order.
#include <cstdint>
#include <vector>

#include "parley/base/Mesh.h"

namespace parley::gltf {

struct GltfVertices {
    std::vector<std::uint32_t> source;     // per glTF vertex: the mesh vertex
    std::vector<float> uvs;                // per glTF vertex, 2 floats, glTF's top-left origin; empty without UVs
    std::vector<std::uint32_t> triangles;  // fan-triangulated faces, glTF vertex indices
    std::vector<float> normals;            // per glTF vertex, area-weighted over the mesh vertex's faces
};

GltfVertices gltfVertices(const Mesh& mesh);

}  // namespace parley::gltf
