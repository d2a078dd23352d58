#include "SurfaceGeometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

namespace parley::character {

std::vector<Eigen::Vector3d> toPoints(const std::vector<float>& positions) {
    std::vector<Eigen::Vector3d> points(positions.size() / 3);
    for (std::size_t i = 0; i < points.size(); ++i)
        points[i] = {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
    return points;
}

std::vector<float> toFloats(const std::vector<Eigen::Vector3d>& points) {
    std::vector<float> out(points.size() * 3);
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k) out[3 * i + k] = float(points[i][k]);
    return out;
}

Eigen::Vector3d triangleNormal(const std::vector<Eigen::Vector3d>& p, const std::vector<std::uint32_t>& tri,
                               std::uint32_t t) {
    const Eigen::Vector3d n = (p[tri[3 * t + 1]] - p[tri[3 * t]]).cross(p[tri[3 * t + 2]] - p[tri[3 * t]]);
    const double len = n.norm();
    return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

std::vector<Eigen::Vector3d> vertexNormals(const std::vector<Eigen::Vector3d>& p,
                                           const std::vector<std::uint32_t>& tri) {
    std::vector<Eigen::Vector3d> n(p.size(), Eigen::Vector3d::Zero());
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const Eigen::Vector3d a = (p[tri[t + 1]] - p[tri[t]]).cross(p[tri[t + 2]] - p[tri[t]]);
        for (int k = 0; k < 3; ++k) n[tri[t + k]] += a;
    }
    for (auto& v : n) {
        const double len = v.norm();
        if (len > 0) v /= len;
    }
    return n;
}

namespace {

// Every triangle's three edges as (low, high) pairs, sorted, an edge once per triangle using it.
std::vector<std::pair<std::uint32_t, std::uint32_t>> sortedEdgeUses(const std::vector<std::uint32_t>& tri) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(tri.size());
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tri[t + k], b = tri[t + (k + 1) % 3];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    return edges;
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> uniqueEdges(const std::vector<std::uint32_t>& tri) {
    auto edges = sortedEdgeUses(tri);
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    edges.erase(std::remove_if(edges.begin(), edges.end(), [](const auto& e) { return e.first == e.second; }),
                edges.end());
    return edges;
}

std::vector<bool> boundaryVertices(std::size_t vertexCount, const std::vector<std::uint32_t>& tri) {
    const auto edges = sortedEdgeUses(tri);
    std::vector<bool> boundary(vertexCount, false);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if (j - i == 1) boundary[edges[i].first] = boundary[edges[i].second] = true;
        i = j;
    }
    return boundary;
}

std::vector<std::uint32_t> connectedComponents(std::size_t vertexCount, const std::vector<std::uint32_t>& tri,
                                               std::size_t* componentCount) {
    std::vector<std::uint32_t> parent(vertexCount);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
        for (int k = 1; k < 3; ++k) {
            const std::uint32_t a = find(tri[t]), b = find(tri[t + k]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    std::map<std::uint32_t, std::size_t> sizes;
    for (std::uint32_t v = 0; v < vertexCount; ++v) ++sizes[find(v)];
    std::vector<std::pair<std::size_t, std::uint32_t>> bySize;
    bySize.reserve(sizes.size());
    for (const auto& [root, size] : sizes) bySize.emplace_back(size, root);
    std::stable_sort(bySize.begin(), bySize.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::map<std::uint32_t, std::uint32_t> label;
    for (std::size_t i = 0; i < bySize.size(); ++i) label[bySize[i].second] = std::uint32_t(i);
    std::vector<std::uint32_t> component(vertexCount);
    for (std::uint32_t v = 0; v < vertexCount; ++v) component[v] = label[find(v)];
    if (componentCount) *componentCount = bySize.size();
    return component;
}

double boundingDiagonal(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint32_t>& subset) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    auto add = [&](const Eigen::Vector3d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    if (subset.empty())
        for (const auto& p : points) add(p);
    else
        for (auto i : subset) add(points[i]);
    return lo.allFinite() ? (hi - lo).norm() : 0.0;
}

}  // namespace parley::character
