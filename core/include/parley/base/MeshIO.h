#pragma once
// Meshes in and out: OBJ, PLY, OFF, STL; FBX, glTF (.gltf/.glb), Collada (.dae) and 3DS read
// only. Vertex order is preserved exactly (models, masks and caches address vertices by index);
// faces (polygons, manifold or not), OBJ texture coordinates, groups and materials are kept.
// PLY/OFF/STL are parsed by OpenMesh's readers (ASCII and binary) after their structure is checked
// against the file's size, OBJ by a native reader so per-corner UVs and unreferenced vertices
// survive; PLY per-vertex s/t become per-corner UVs. STL has no shared vertices: identical
// positions are merged in first-seen order. Scene formats go through assimp: all meshes merged
// into one, placed by their node transforms, one group per node, vertices with one position merged
// within each mesh (UV seams stay per-corner UVs).
#include <string>

#include "parley/base/Mesh.h"

namespace parley {

Mesh readMesh(const std::string& path);
// Writes by extension (.obj, .ply, .off, .stl). Atomic.
void writeMesh(const std::string& path, const Mesh& mesh);

}  // namespace parley
