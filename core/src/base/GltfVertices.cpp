#include "GltfVertices.h"

#include <cmath>
#include <unordered_map>

#include "parley/base/Error.h"

namespace parley::gltf {

GltfVertices gltfVertices(const Mesh& mesh) {
    GltfVertices out;
    const std::size_t n = mesh.vertexCount();
    const bool uvs = mesh.hasUvs();
    std::vector<std::uint32_t> corner(mesh.faceVertices.size());
    if (uvs) {
        // (mesh vertex, uv index) -> glTF vertex. Corners that share a UV index share the vertex;
        // identical UV values under different indices are merged too, as OBJ files often repeat them.
        std::unordered_map<std::uint64_t, std::uint32_t> index;
        std::vector<std::vector<std::pair<float, float>>> seen(n);  // per mesh vertex: uv values so far
        std::vector<std::vector<std::uint32_t>> seenIndex(n);
        for (std::size_t k = 0; k < mesh.faceVertices.size(); ++k) {
            const std::uint32_t v = mesh.faceVertices[k], u = mesh.faceUvs[k];
            if (v >= n || std::size_t(u) * 2 + 1 >= mesh.uvs.size())
                throw Error("glTF export: face corner " + std::to_string(k) + " indexes past the vertices or UVs");
            const std::uint64_t key = (std::uint64_t(v) << 32) | u;
            auto it = index.find(key);
            if (it == index.end()) {
                const float s = mesh.uvs[2 * u], t = mesh.uvs[2 * u + 1];
                std::uint32_t g = std::uint32_t(-1);
                for (std::size_t i = 0; i < seen[v].size(); ++i)
                    if (seen[v][i].first == s && seen[v][i].second == t) g = seenIndex[v][i];
                if (g == std::uint32_t(-1)) {
                    g = std::uint32_t(out.source.size());
                    out.source.push_back(v);
                    out.uvs.push_back(s);
                    out.uvs.push_back(1.f - t);  // OBJ's origin is bottom-left, glTF's top-left
                    seen[v].push_back({s, t});
                    seenIndex[v].push_back(g);
                }
                it = index.emplace(key, g).first;
            }
            corner[k] = it->second;
        }
        // Vertices no face uses still exist in the model (and move); keep them, without a UV seam.
        std::vector<bool> used(n, false);
        for (std::uint32_t v : out.source) used[v] = true;
        for (std::uint32_t v = 0; v < n; ++v)
            if (!used[v]) {
                out.source.push_back(v);
                out.uvs.push_back(0.f);
                out.uvs.push_back(1.f);
            }
    } else {
        out.source.resize(n);
        for (std::uint32_t v = 0; v < n; ++v) out.source[v] = v;
        for (std::size_t k = 0; k < mesh.faceVertices.size(); ++k) {
            if (mesh.faceVertices[k] >= n)
                throw Error("glTF export: face corner " + std::to_string(k) + " indexes past the vertices");
            corner[k] = mesh.faceVertices[k];
        }
    }
    // Normals per mesh vertex, so both sides of a UV seam shade alike.
    std::vector<double> normal(3 * n, 0.0);
    const float* p = mesh.positions.data();
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t b = mesh.faceStart[f], e = mesh.faceStart[f + 1];
        for (std::uint32_t k = b + 1; k + 1 < e; ++k) {
            out.triangles.insert(out.triangles.end(), {corner[b], corner[k], corner[k + 1]});
            const std::uint32_t i = mesh.faceVertices[b], j = mesh.faceVertices[k], l = mesh.faceVertices[k + 1];
            const double u[3] = {p[3 * j] - p[3 * i], p[3 * j + 1] - p[3 * i + 1], p[3 * j + 2] - p[3 * i + 2]};
            const double w[3] = {p[3 * l] - p[3 * i], p[3 * l + 1] - p[3 * i + 1], p[3 * l + 2] - p[3 * i + 2]};
            const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            for (std::uint32_t v : {i, j, l})
                for (int a = 0; a < 3; ++a) normal[3 * v + a] += c[a];  // |c| = 2 x area: area weighting
        }
    }
    out.normals.resize(3 * out.source.size());
    for (std::size_t g = 0; g < out.source.size(); ++g) {
        const double* nv = &normal[3 * out.source[g]];
        const double len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
        // glTF requires unit normals; an isolated vertex gets +z.
        for (int a = 0; a < 3; ++a) out.normals[3 * g + a] = len > 0 ? float(nv[a] / len) : (a == 2 ? 1.f : 0.f);
    }
    return out;
}

}  // namespace parley::gltf
