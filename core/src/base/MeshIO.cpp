#include "parley/base/MeshIO.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "base/MeshFormats.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"

namespace parley {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

const char* kReadable = "use .obj, .ply, .off, .stl, .fbx, .gltf, .glb, .dae or .3ds";
const char* kWritable = "use .obj, .ply, .off or .stl";

bool isSceneFormat(const std::string& ext) {
    return ext == ".fbx" || ext == ".gltf" || ext == ".glb" || ext == ".dae" || ext == ".3ds";
}

// Groups and materials are all-or-nothing: one index per face into the names, or none at all.
void checkFaceNames(const std::string& path, std::size_t faces, const std::vector<std::uint32_t>& perFace,
                    const std::vector<std::string>& names, const char* what) {
    if (perFace.empty()) return;
    if (perFace.size() != faces)
        throw Error(path, std::string(what) + " indices do not match the faces (" + std::to_string(perFace.size()) +
                              " for " + std::to_string(faces) + " faces)");
    for (std::size_t f = 0; f < faces; ++f)
        if (perFace[f] >= names.size())
            throw Error(path, "face " + std::to_string(f) + " refers to " + what + " " + std::to_string(perFace[f]) +
                                  " but the mesh has " + std::to_string(names.size()));
}

}  // namespace

namespace meshio {

void validateMesh(const std::string& path, const Mesh& mesh) {
    if (mesh.positions.size() % 3 != 0) throw Error(path, "vertex data is not a multiple of 3 floats");
    const std::size_t n = mesh.vertexCount();
    if (!mesh.faceStart.empty() && (mesh.faceStart.front() != 0 || mesh.faceStart.back() != mesh.faceVertices.size()))
        throw Error(path, "face offsets do not match the face index list");
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        if (mesh.faceStart[f + 1] < mesh.faceStart[f] + 3)
            throw Error(path, "face " + std::to_string(f) + " has fewer than 3 corners");
        for (std::uint32_t i = mesh.faceStart[f]; i < mesh.faceStart[f + 1]; ++i)
            if (mesh.faceVertices[i] >= n)
                throw Error(path, "face " + std::to_string(f) + " refers to vertex " +
                                      std::to_string(mesh.faceVertices[i]) + " but the mesh has " + std::to_string(n) +
                                      " vertices");
    }
    if (!mesh.faceUvs.empty()) {
        if (mesh.faceUvs.size() != mesh.faceVertices.size())
            throw Error(path, "texture coordinate indices do not match the face corners");
        const std::size_t uvCount = mesh.uvs.size() / 2;
        for (std::uint32_t uv : mesh.faceUvs)
            if (uv >= uvCount)
                throw Error(path, "a face refers to texture coordinate " + std::to_string(uv) + " but the mesh has " +
                                      std::to_string(uvCount));
    }
    checkFaceNames(path, mesh.faceCount(), mesh.faceGroup, mesh.groupNames, "group");
    checkFaceNames(path, mesh.faceCount(), mesh.faceMaterial, mesh.materialNames, "material");
}

}  // namespace meshio

Mesh readMesh(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder, not a mesh file");
    const std::string ext = lowerExtension(path);
    Mesh mesh;
    if (ext == ".obj") mesh = meshio::readObj(path);
    else if (ext == ".ply" || ext == ".off" || ext == ".stl") mesh = meshio::readWithOpenMesh(path);
    else if (isSceneFormat(ext)) mesh = meshio::readWithAssimp(path);
    else throw Error(path, "unsupported mesh format '" + ext + "' (" + kReadable + ")");
    if (mesh.vertexCount() == 0) throw Error(path, "mesh has no vertices");
    // An Inf or NaN coordinate ("v 1 inf 0" parses) would put NaN into every animated frame.
    requireFinite(path, mesh.positions.data(), mesh.positions.size(), "vertex positions");
    meshio::validateMesh(path, mesh);
    return mesh;
}

void writeMesh(const std::string& path, const Mesh& mesh) {
    const std::string ext = lowerExtension(path);
    meshio::validateMesh(path, mesh);
    std::string bytes;
    if (ext == ".obj") bytes = meshio::encodeObj(mesh);
    else if (ext == ".ply") bytes = meshio::encodePly(mesh);
    else if (ext == ".off") bytes = meshio::encodeOff(mesh);
    else if (ext == ".stl") bytes = meshio::encodeStl(mesh);
    else throw Error(path, "cannot write mesh format '" + ext + "' (" + kWritable + ")");
    writeFileAtomically(path, bytes);
}

}  // namespace parley
