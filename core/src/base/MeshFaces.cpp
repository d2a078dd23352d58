#include "parley/base/MeshFaces.h"

#include <algorithm>

namespace parley {

bool hasDrawableFaces(const Mesh& mesh) {
    const auto& start = mesh.faceStart;
    const auto& corners = mesh.faceVertices;
    if (mesh.faceCount() == 0 || start.front() != 0 || start.back() != corners.size()) return false;
    for (std::size_t f = 1; f < start.size(); ++f)
        if (start[f] < start[f - 1] + 3) return false;
    const std::size_t n = mesh.vertexCount();
    if (std::any_of(corners.begin(), corners.end(), [n](std::uint32_t v) { return v >= n; })) return false;
    return std::any_of(corners.begin(), corners.end(), [](std::uint32_t v) { return v != 0; });
}

void clearFaces(Mesh& mesh) {
    mesh.faceStart.clear();
    mesh.faceVertices.clear();
    mesh.uvs.clear();
    mesh.faceUvs.clear();
    mesh.groupNames.clear();
    mesh.faceGroup.clear();
    mesh.materialNames.clear();
    mesh.faceMaterial.clear();
    mesh.materialLibrary.clear();
}

bool borrowFaces(Mesh& mesh, const Mesh& donor) {
    if (donor.vertexCount() != mesh.vertexCount()) return false;
    mesh.faceStart = donor.faceStart;
    mesh.faceVertices = donor.faceVertices;
    mesh.uvs = donor.uvs;
    mesh.faceUvs = donor.faceUvs;
    mesh.groupNames = donor.groupNames;
    mesh.faceGroup = donor.faceGroup;
    mesh.materialNames = donor.materialNames;
    mesh.faceMaterial = donor.faceMaterial;
    mesh.materialLibrary = donor.materialLibrary;
    return true;
}

}  // namespace parley
