// PLY, OFF and STL encoders. Written directly rather than through an OpenMesh mesh so that
// vertex order and every face (manifold or not) reach the file unchanged.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "base/MeshFormats.h"

namespace parley::meshio {
namespace {

template <typename T>
void appendRaw(std::string& out, T value) {  // little-endian hosts only (x86-64, arm64)
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

void appendFloat(std::string& out, float v) {
    char buf[32];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ptr);
}

std::uint32_t largestFace(const Mesh& mesh) {
    std::uint32_t largest = 0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f)
        largest = std::max(largest, mesh.faceStart[f + 1] - mesh.faceStart[f]);
    return largest;
}

}  // namespace

std::string encodePly(const Mesh& mesh) {
    const bool wideCounts = largestFace(mesh) > 255;
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by Parley\n";
    out += "element vertex " + std::to_string(mesh.vertexCount()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    out += "element face " + std::to_string(mesh.faceCount()) + "\n";
    out += wideCounts ? "property list uint int vertex_indices\n" : "property list uchar int vertex_indices\n";
    out += "end_header\n";
    out.reserve(out.size() + mesh.positions.size() * 4 + mesh.faceVertices.size() * 4 + mesh.faceCount() * 4);
    for (float v : mesh.positions) appendRaw(out, v);
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t n = mesh.faceStart[f + 1] - mesh.faceStart[f];
        if (wideCounts) appendRaw(out, n);
        else appendRaw(out, static_cast<std::uint8_t>(n));
        for (std::uint32_t i = mesh.faceStart[f]; i < mesh.faceStart[f + 1]; ++i)
            appendRaw(out, static_cast<std::int32_t>(mesh.faceVertices[i]));
    }
    return out;
}

std::string encodeOff(const Mesh& mesh) {
    std::string out = "OFF\n" + std::to_string(mesh.vertexCount()) + " " + std::to_string(mesh.faceCount()) + " 0\n";
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        for (int c = 0; c < 3; ++c) {
            if (c) out += ' ';
            appendFloat(out, mesh.positions[3 * i + c]);
        }
        out += '\n';
    }
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        out += std::to_string(mesh.faceStart[f + 1] - mesh.faceStart[f]);
        for (std::uint32_t i = mesh.faceStart[f]; i < mesh.faceStart[f + 1]; ++i)
            out += ' ' + std::to_string(mesh.faceVertices[i]);
        out += '\n';
    }
    return out;
}

std::string encodeStl(const Mesh& mesh) {
    std::uint32_t triangles = 0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) triangles += mesh.faceStart[f + 1] - mesh.faceStart[f] - 2;
    std::string out(80, '\0');
    const char title[] = "binary STL written by Parley";
    std::memcpy(out.data(), title, sizeof title - 1);
    appendRaw(out, triangles);
    out.reserve(out.size() + std::size_t(triangles) * 50);
    const float* p = mesh.positions.data();
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t first = mesh.faceStart[f];
        for (std::uint32_t k = first + 1; k + 1 < mesh.faceStart[f + 1]; ++k) {
            const std::uint32_t idx[3] = {mesh.faceVertices[first], mesh.faceVertices[k], mesh.faceVertices[k + 1]};
            const float* a = p + 3 * idx[0];
            const float* b = p + 3 * idx[1];
            const float* c = p + 3 * idx[2];
            const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (float& x : n) x = len > 0.f ? x / len : 0.f;
            for (float x : n) appendRaw(out, x);
            for (const std::uint32_t i : idx)
                for (int d = 0; d < 3; ++d) appendRaw(out, p[3 * i + d]);
            appendRaw(out, std::uint16_t{0});
        }
    }
    return out;
}

}  // namespace parley::meshio
