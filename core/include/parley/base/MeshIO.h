#pragma once
// Meshes in and out: OBJ, PLY, OFF, STL. Vertex order is preserved exactly (models, masks and
// caches address vertices by index); faces (polygons, manifold or not) and OBJ texture
// coordinates are kept. PLY/OFF/STL are parsed by OpenMesh's readers (ASCII and binary), OBJ by a
// native reader so per-corner UVs and unreferenced vertices survive; PLY per-vertex s/t become
// per-corner UVs. STL has no shared vertices: identical positions are merged in first-seen order.
#include <string>

#include "parley/base/Mesh.h"

namespace parley {

Mesh readMesh(const std::string& path);
// Writes by extension (.obj, .ply, .off, .stl). Atomic.
void writeMesh(const std::string& path, const Mesh& mesh);

}  // namespace parley
