#pragma once
// Closest-point queries on a triangle soup: a bounding-volume hierarchy over triangles, split at
// the median of the longest axis, searched nearest box first. Fitting asks it for every template
// vertex each iteration and binding for every target vertex, so it is built once per surface.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace parley::character {

struct SurfacePoint {
    std::uint32_t triangle = 0;
    Eigen::Vector3d barycentric{1, 0, 0};
    Eigen::Vector3d point{0, 0, 0};
    double distance = std::numeric_limits<double>::infinity();
    bool found() const { return distance < std::numeric_limits<double>::infinity(); }
};

class TriangleBvh {
public:
    // Only triangles for which `include` is true (all when empty) take part.
    TriangleBvh(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint32_t>& triangles,
                const std::vector<bool>& include = {});

    using Filter = std::function<bool(std::uint32_t triangle)>;
    // The closest point within maxDistance among accepted triangles (all when no filter).
    SurfacePoint closest(const Eigen::Vector3d& p, double maxDistance = std::numeric_limits<double>::infinity(),
                         const Filter& accept = {}) const;
    bool empty() const { return order_.empty(); }

private:
    struct Node {
        Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
        std::uint32_t first = 0, count = 0;  // leaf: triangles order_[first, first+count)
        std::uint32_t left = 0, right = 0;   // inner: children
    };
    const std::vector<Eigen::Vector3d>& points_;
    const std::vector<std::uint32_t>& triangles_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;

    std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Eigen::Vector3d>& centroids);
};

// The closest point to p on triangle abc, with its barycentric coordinates (Ericson's regions).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, Eigen::Vector3d& barycentric);

}  // namespace parley::character
