#include "TriangleBvh.h"

#include <algorithm>
#include <numeric>

namespace parley::character {

Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, Eigen::Vector3d& bary) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return bary = {1, 0, 0}, a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return bary = {0, 1, 0}, b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return bary = {1 - v, v, 0}, a + v * ab;
    }
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return bary = {0, 0, 1}, c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return bary = {1 - w, 0, w}, a + w * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return bary = {0, 1 - w, w}, b + w * (c - b);
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0)) return bary = {1, 0, 0}, a;  // degenerate triangle
    const double v = vb / denom, w = vc / denom;
    bary = {1 - v - w, v, w};
    return a + v * ab + w * ac;
}

TriangleBvh::TriangleBvh(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint32_t>& triangles,
                         const std::vector<bool>& include)
    : points_(points), triangles_(triangles) {
    const std::size_t count = triangles.size() / 3;
    std::vector<Eigen::Vector3d> centroids(count);
    for (std::uint32_t t = 0; t < count; ++t) {
        if (!include.empty() && !include[t]) continue;
        order_.push_back(t);
        centroids[t] = (points[triangles[3 * t]] + points[triangles[3 * t + 1]] + points[triangles[3 * t + 2]]) / 3.0;
    }
    if (order_.empty()) return;
    nodes_.reserve(2 * order_.size() / 4 + 2);
    build(0, std::uint32_t(order_.size()), centroids);
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count, std::vector<Eigen::Vector3d>& centroids) {
    const std::uint32_t index = std::uint32_t(nodes_.size());
    nodes_.push_back({});
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Eigen::Vector3d clo = lo, chi = hi;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t t = order_[i];
        for (int k = 0; k < 3; ++k) {
            lo = lo.cwiseMin(points_[triangles_[3 * t + k]]);
            hi = hi.cwiseMax(points_[triangles_[3 * t + k]]);
        }
        clo = clo.cwiseMin(centroids[t]);
        chi = chi.cwiseMax(centroids[t]);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    if (count <= 4) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const auto begin = order_.begin() + first, mid = begin + count / 2, end = begin + count;
    std::nth_element(begin, mid, end,
                     [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const std::uint32_t left = build(first, count / 2, centroids);
    const std::uint32_t right = build(first + count / 2, count - count / 2, centroids);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

namespace {

double boxDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    return d.squaredNorm();
}

}  // namespace

SurfacePoint TriangleBvh::closest(const Eigen::Vector3d& p, double maxDistance, const Filter& accept) const {
    SurfacePoint best;
    if (nodes_.empty()) return best;
    double best2 = maxDistance < std::numeric_limits<double>::infinity() ? maxDistance * maxDistance
                                                                         : std::numeric_limits<double>::infinity();
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (boxDistance2(p, node.lo, node.hi) > best2) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const std::uint32_t t = order_[i];
                if (accept && !accept(t)) continue;
                Eigen::Vector3d bary;
                const Eigen::Vector3d q =
                    closestOnTriangle(p, points_[triangles_[3 * t]], points_[triangles_[3 * t + 1]],
                                      points_[triangles_[3 * t + 2]], bary);
                const double d2 = (q - p).squaredNorm();
                if (d2 <= best2) {
                    best2 = d2;
                    best.triangle = t;
                    best.barycentric = bary;
                    best.point = q;
                    best.distance = std::sqrt(d2);
                }
            }
            continue;
        }
        // Nearer child last so it is searched first.
        const Node& l = nodes_[node.left];
        const Node& r = nodes_[node.right];
        const bool leftNearer = boxDistance2(p, l.lo, l.hi) <= boxDistance2(p, r.lo, r.hi);
        if (top + 2 > 128) continue;  // depth is ~log2(n): never reached for any real mesh
        stack[top++] = leftNearer ? node.right : node.left;
        stack[top++] = leftNearer ? node.left : node.right;
    }
    return best;
}

}  // namespace parley::character
