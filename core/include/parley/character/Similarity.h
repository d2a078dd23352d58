#pragma once
// A similarity transform x -> s R x + t, and its least-squares fit to point pairs (Umeyama), used
// to bring a character in any units, position and orientation onto the template.
#include <Eigen/Core>
#include <vector>

namespace parley::character {

struct Similarity {
    double scale = 1;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
    // Directions and displacements: no translation.
    Eigen::Vector3d applyLinear(const Eigen::Vector3d& v) const { return scale * (rotation * v); }
    Similarity inverse() const;
};

// Least-squares s, R, t with dst ~ s R src + t. Throws parley::Error for fewer than three pairs
// or points that are (nearly) collinear.
Similarity fitSimilarity(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst);

}  // namespace parley::character
