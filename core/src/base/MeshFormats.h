#pragma once
// The per-format halves of MeshIO. OBJ is read and written natively (per-corner UVs, polygons and
// unreferenced vertices survive exactly); PLY, OFF and STL are parsed by OpenMesh's readers
// through an importer that records vertices and faces verbatim, without OpenMesh's topology
// checks (which drop or duplicate non-manifold faces). Writers emit the bytes themselves.
#include <string>

#include "parley/base/Mesh.h"

namespace parley::meshio {

Mesh readObj(const std::string& path);
Mesh readWithOpenMesh(const std::string& path);  // .ply .off .stl

std::string encodeObj(const Mesh& mesh);
std::string encodePly(const Mesh& mesh);   // binary little-endian
std::string encodeOff(const Mesh& mesh);   // ASCII
std::string encodeStl(const Mesh& mesh);   // binary, polygons fan-triangulated

// Throws naming `path` unless every face index addresses a vertex and every face has >= 3 corners.
void validateMesh(const std::string& path, const Mesh& mesh);

}  // namespace parley::meshio
