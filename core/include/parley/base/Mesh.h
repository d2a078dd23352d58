#pragma once
// A template mesh: the neutral face that models, masks and caches address by vertex index.
// Vertex order is exactly the file's order. Faces are polygons (offset-indexed) so quads and
// n-gons survive an OBJ round trip; texture coordinates are kept per face corner for export.
#include <cstdint>
#include <string>
#include <vector>

namespace parley {

struct Mesh {
    std::vector<float> positions;          // 3N: x0 y0 z0 x1 y1 z1 ...
    std::vector<std::uint32_t> faceStart;  // F+1 offsets into faceVertices
    std::vector<std::uint32_t> faceVertices;
    // Optional texture coordinates: uvs holds 2 floats per UV, faceUvs parallels faceVertices.
    std::vector<float> uvs;
    std::vector<std::uint32_t> faceUvs;
    // Optional structure of a user's character, kept so its exports keep it: face groups (OBJ
    // `g`/`o`, an imported scene's node names) and materials (`usemtl`). faceGroup/faceMaterial are
    // empty or hold one index per face into groupNames/materialNames.
    std::vector<std::string> groupNames, materialNames;
    std::vector<std::uint32_t> faceGroup, faceMaterial;
    std::string materialLibrary;  // OBJ `mtllib`

    std::size_t vertexCount() const { return positions.size() / 3; }
    std::size_t faceCount() const { return faceStart.empty() ? 0 : faceStart.size() - 1; }
    bool hasUvs() const { return !faceUvs.empty() && faceUvs.size() == faceVertices.size(); }
    bool hasGroups() const { return !faceGroup.empty() && faceGroup.size() == faceCount(); }
    bool hasMaterials() const { return !faceMaterial.empty() && faceMaterial.size() == faceCount(); }

    void addFace(std::initializer_list<std::uint32_t> vertices) {
        if (faceStart.empty()) faceStart.push_back(0);
        faceVertices.insert(faceVertices.end(), vertices);
        faceStart.push_back(static_cast<std::uint32_t>(faceVertices.size()));
    }
};

}  // namespace parley
