#pragma once
// The per-format halves of MeshIO. OBJ is read and written natively (per-corner UVs, polygons and
// unreferenced vertices survive exactly); PLY, OFF and STL are parsed by OpenMesh's readers
// through an importer that records vertices and faces verbatim, without OpenMesh's topology
// checks (which drop or duplicate non-manifold faces); scene formats (FBX, glTF, Collada, 3DS)
// through assimp. Writers emit the bytes themselves.
#include <cstddef>
#include <string>
#include <string_view>

#include "parley/base/Mesh.h"

namespace parley::meshio {

Mesh readObj(const std::string& path);
Mesh readWithOpenMesh(const std::string& path);  // .ply .off .stl
// .fbx .gltf .glb .dae .3ds through assimp: every mesh of the scene merged into one, placed by its
// node's transform, one group per node.
Mesh readWithAssimp(const std::string& path);

// Checks run on a file's bytes before OpenMesh reads it. OpenMesh trusts a header's counts and
// keeps looping on a failed stream, so a 12-byte file claiming a billion faces would grow to
// gigabytes: every count (element, per-face corner list) is checked against the bytes that follow,
// negative counts and non-numeric ASCII data are errors. They return the counts the header
// declares, which the reader compares with what OpenMesh delivered (it stops quietly when short).
struct DeclaredCounts {
    std::size_t vertices = 0, faces = 0;
    bool known = false;  // false: a variant OpenMesh rejects by itself (nOFF, 4OFF, no header)
};
DeclaredCounts checkPlyStructure(const std::string& path, std::string_view bytes);
DeclaredCounts checkOffStructure(const std::string& path, std::string_view bytes);
// ASCII STL vertices must be three numbers; a binary STL must hold the triangles it declares.
void checkStlStructure(const std::string& path, std::string_view bytes);

std::string encodeObj(const Mesh& mesh);
// The pieces of an OBJ shared with the OBJ sequence writer: the `mtllib` line (if any), and the
// `vt` lines plus the faces with their `g`/`usemtl` changes.
void appendObjMaterialLibrary(std::string& out, const Mesh& mesh);
void appendObjTopology(std::string& out, const Mesh& mesh);
std::string encodePly(const Mesh& mesh);  // binary little-endian
std::string encodeOff(const Mesh& mesh);  // ASCII
std::string encodeStl(const Mesh& mesh);  // binary, polygons fan-triangulated

// Throws naming `path` unless every face index addresses a vertex, every face has >= 3 corners and
// every UV, group and material index is in range.
void validateMesh(const std::string& path, const Mesh& mesh);

}  // namespace parley::meshio
