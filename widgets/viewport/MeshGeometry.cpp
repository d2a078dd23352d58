#include "viewport/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace parley::widgets {

namespace {

// Back or Front when the triangles close up consistently (each directed edge once, its
// opposite once) around a non-zero volume: its sign says whether they wind counter-clockwise
// seen from outside. None for open or inconsistently wound meshes (FLAME's open neck and eyes).
RenderTopology::Cull facingSide(const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles) {
    std::vector<std::uint64_t> directed;
    directed.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); i += 3)
        for (int k = 0; k < 3; ++k)
            directed.push_back((std::uint64_t(triangles[i + k]) << 32) | triangles[i + (k + 1) % 3]);
    std::sort(directed.begin(), directed.end());
    if (directed.empty() || std::adjacent_find(directed.begin(), directed.end()) != directed.end())
        return RenderTopology::Cull::None;
    for (std::uint64_t e : directed)
        if (!std::binary_search(directed.begin(), directed.end(), (e << 32) | (e >> 32)))
            return RenderTopology::Cull::None;
    double volume = 0;
    for (std::size_t i = 0; i < triangles.size(); i += 3) {
        const float* a = &positions[3 * triangles[i]];
        const float* b = &positions[3 * triangles[i + 1]];
        const float* c = &positions[3 * triangles[i + 2]];
        volume += double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) +
                  double(a[1]) * (double(b[2]) * c[0] - double(b[0]) * c[2]) +
                  double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0]);
    }
    if (std::abs(volume) < 1e-12) return RenderTopology::Cull::None;
    return volume > 0 ? RenderTopology::Cull::Back : RenderTopology::Cull::Front;
}

}  // namespace

RenderTopology buildRenderTopology(const parley::Mesh& mesh) {
    RenderTopology t;
    t.vertices = mesh.vertexCount();
    std::vector<std::uint64_t> keys;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t begin = mesh.faceStart[f], end = mesh.faceStart[f + 1];
        if (end - begin < 3) continue;
        for (std::uint32_t k = begin + 1; k + 1 < end; ++k) {
            t.triangles.push_back(mesh.faceVertices[begin]);
            t.triangles.push_back(mesh.faceVertices[k]);
            t.triangles.push_back(mesh.faceVertices[k + 1]);
        }
        for (std::uint32_t k = begin; k < end; ++k) {
            std::uint32_t a = mesh.faceVertices[k], b = mesh.faceVertices[k + 1 < end ? k + 1 : begin];
            if (a > b) std::swap(a, b);
            keys.push_back((std::uint64_t(a) << 32) | b);
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    t.edges.reserve(keys.size() * 2);
    for (std::uint64_t k : keys) {
        t.edges.push_back(std::uint32_t(k >> 32));
        t.edges.push_back(std::uint32_t(k & 0xffffffffu));
    }
    t.cull = facingSide(mesh.positions, t.triangles);
    return t;
}

void computeVertexNormals(const float* p, std::size_t n, const std::vector<std::uint32_t>& tris,
                          std::vector<float>& normals) {
    normals.assign(n * 3, 0.f);
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3) {
        const std::uint32_t a = tris[i], b = tris[i + 1], c = tris[i + 2];
        const float ux = p[b * 3] - p[a * 3], uy = p[b * 3 + 1] - p[a * 3 + 1], uz = p[b * 3 + 2] - p[a * 3 + 2];
        const float vx = p[c * 3] - p[a * 3], vy = p[c * 3 + 1] - p[a * 3 + 1], vz = p[c * 3 + 2] - p[a * 3 + 2];
        // The cross product's length is twice the area: larger triangles weigh more.
        const float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        for (std::uint32_t v : {a, b, c}) {
            normals[v * 3] += nx;
            normals[v * 3 + 1] += ny;
            normals[v * 3 + 2] += nz;
        }
    }
    for (std::size_t v = 0; v < n; ++v) {
        float* q = normals.data() + v * 3;
        normaliseOrUp(q);
    }
}

Bounds boundsOf(const float* p, std::size_t n) {
    Bounds b;
    if (n == 0) return b;
    glm::vec3 lo(p[0], p[1], p[2]), hi = lo;
    for (std::size_t v = 1; v < n; ++v) {
        const glm::vec3 q(p[v * 3], p[v * 3 + 1], p[v * 3 + 2]);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    b.center = (lo + hi) * 0.5f;
    b.radius = glm::length(hi - lo) * 0.5f;
    return b;
}

std::vector<float> motionMagnitude(const parley::VertexSequence& s) {
    if (s.frames < 2 || s.vertices == 0) return {};
    std::vector<double> mean(s.vertices * 3, 0.0), sq(s.vertices, 0.0);
    for (std::size_t t = 0; t < s.frames; ++t) {
        const float* f = s.frame(t);
        for (std::size_t i = 0; i < s.vertices * 3; ++i) mean[i] += f[i];
    }
    for (double& m : mean) m /= double(s.frames);
    for (std::size_t t = 0; t < s.frames; ++t) {
        const float* f = s.frame(t);
        for (std::size_t v = 0; v < s.vertices; ++v) {
            const double dx = f[v * 3] - mean[v * 3], dy = f[v * 3 + 1] - mean[v * 3 + 1],
                         dz = f[v * 3 + 2] - mean[v * 3 + 2];
            sq[v] += dx * dx + dy * dy + dz * dz;
        }
    }
    std::vector<float> out(s.vertices);
    for (std::size_t v = 0; v < s.vertices; ++v) out[v] = float(std::sqrt(sq[v] / double(s.frames)));
    return out;
}

parley::Mesh subdivideMidpoint(const parley::Mesh& mesh) {
    return subdivideMidpoint(mesh, std::vector<char>(buildRenderTopology(mesh).triangles.size() / 3, 1));
}

parley::Mesh subdivideMidpoint(const parley::Mesh& mesh, std::vector<char> refine) {
    const RenderTopology topo = buildRenderTopology(mesh);
    const std::vector<std::uint32_t>& tri = topo.triangles;
    const std::size_t faces = tri.size() / 3;
    refine.resize(faces, 0);
    auto edgeKey = [](std::uint32_t a, std::uint32_t b) {
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    };
    // Close the refined set: a triangle with two or three split edges is refined too.
    std::unordered_set<std::uint64_t> split;
    for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t f = 0; f < faces; ++f)
            if (refine[f])
                for (int k = 0; k < 3; ++k) split.insert(edgeKey(tri[f * 3 + k], tri[f * 3 + (k + 1) % 3]));
        for (std::size_t f = 0; f < faces; ++f) {
            if (refine[f]) continue;
            int count = 0;
            for (int k = 0; k < 3; ++k) count += int(split.count(edgeKey(tri[f * 3 + k], tri[f * 3 + (k + 1) % 3])));
            if (count >= 2) refine[f] = grew = true;
        }
    }
    parley::Mesh out;
    out.positions = mesh.positions;
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = edgeKey(a, b);
        auto it = midpoints.find(key);
        if (it != midpoints.end()) return it->second;
        const std::uint32_t index = std::uint32_t(out.positions.size() / 3);
        for (int k = 0; k < 3; ++k)
            out.positions.push_back(0.5f * (mesh.positions[a * 3 + k] + mesh.positions[b * 3 + k]));
        midpoints.emplace(key, index);
        return index;
    };
    for (std::size_t f = 0; f < faces; ++f) {
        const std::uint32_t a = tri[f * 3], b = tri[f * 3 + 1], c = tri[f * 3 + 2];
        if (refine[f]) {
            const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
            out.addFace({a, ab, ca});
            out.addFace({ab, b, bc});
            out.addFace({ca, bc, c});
            out.addFace({ab, bc, ca});
            continue;
        }
        const std::uint32_t v[3] = {a, b, c};
        int k = 0;
        while (k < 3 && !split.count(edgeKey(v[k], v[(k + 1) % 3]))) ++k;
        if (k == 3) {
            out.addFace({a, b, c});
            continue;
        }
        // Halve across the split edge (v[k], v[k+1]), keeping the winding.
        const std::uint32_t p = v[k], q = v[(k + 1) % 3], r = v[(k + 2) % 3], m = mid(p, q);
        out.addFace({p, m, r});
        out.addFace({m, q, r});
    }
    return out;
}

}  // namespace parley::widgets
