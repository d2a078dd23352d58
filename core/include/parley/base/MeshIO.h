#pragma once
// Meshes in and out through OpenMesh: OBJ, PLY, OFF, STL. Vertex order is preserved exactly
// (models, masks and caches address vertices by index); faces and OBJ texture coordinates are
// kept. STL has no shared vertices: identical positions are merged in first-seen order.
#include <string>

#include "parley/base/Mesh.h"

namespace parley {

Mesh readMesh(const std::string& path);
// Writes by extension (.obj, .ply, .off, .stl). Atomic.
void writeMesh(const std::string& path, const Mesh& mesh);

}  // namespace parley
