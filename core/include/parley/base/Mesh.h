#pragma once
// A template mesh: the neutral face that models, masks and caches address by vertex index.
// Vertex order is exactly the file's order. Faces are polygons (offset-indexed) so quads and
// n-gons survive an OBJ round trip; texture coordinates are kept per face corner for export.
#include <cstdint>
#include <string>
#include <vector>

namespace parley {

struct Mesh {
    std::vector<float> positions;           // 3N: x0 y0 z0 x1 y1 z1 ...
    std::vector<std::uint32_t> faceStart;   // F+1 offsets into faceVertices
    std::vector<std::uint32_t> faceVertices;
    // Optional texture coordinates: uvs holds 2 floats per UV, faceUvs parallels faceVertices.
    std::vector<float> uvs;
    std::vector<std::uint32_t> faceUvs;

    std::size_t vertexCount() const { return positions.size() / 3; }
    std::size_t faceCount() const { return faceStart.empty() ? 0 : faceStart.size() - 1; }
    bool hasUvs() const { return !faceUvs.empty() && faceUvs.size() == faceVertices.size(); }

    void addFace(std::initializer_list<std::uint32_t> vertices) {
        if (faceStart.empty()) faceStart.push_back(0);
        faceVertices.insert(faceVertices.end(), vertices);
        faceStart.push_back(static_cast<std::uint32_t>(faceVertices.size()));
    }
};

}  // namespace parley
