#pragma once
// Optimal-step non-rigid ICP (Amberg, Romdhani, Vetter, CVPR 2007). Every template vertex gets an
// affine transform X_i (4x3); one sparse linear solve per iteration minimises
//   alpha^2 sum_edges |(X_i - X_j) G|^2 + sum_i w_i^2 |X_i^T v_i - u_i|^2 + beta^2 sum_l |X_l^T v_l - u_l|^2
// with u_i the closest target point (w_i = 0 when rejected: too far, on the target's boundary, or
// normals more than a threshold apart), G = diag(1, 1, 1, gamma), and alpha (stiffness) and beta
// (landmarks) falling stage by stage, so the template first moves as a whole and then settles into
// the details. Solved by Eigen's sparse Cholesky on the normal equations.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "TriangleBvh.h"
#include "parley/base/Progress.h"

namespace parley::character {

struct IcpTarget {
    const std::vector<Eigen::Vector3d>* points = nullptr;
    const std::vector<std::uint32_t>* triangles = nullptr;
    const TriangleBvh* surface = nullptr;         // over the triangles the template may snap to
    const std::vector<bool>* boundary = nullptr;  // per target vertex
};

struct IcpSettings {
    std::vector<double> stiffness, landmarkWeight;
    int iterationsPerStage = 3;
    double gamma = 1;
    double normalAngleDegrees = 60;
    double maxDistance = 0;  // target units
};

struct IcpLandmark {
    std::uint32_t vertex;
    Eigen::Vector3d target;
};

struct IcpResult {
    std::vector<Eigen::Vector3d> points;  // the deformed template
    int iterations = 0;
    double acceptedFraction = 0;  // of the weighted vertices, in the last iteration
    std::vector<bool> matched;    // per vertex: found the target in the last iteration
};

// `source` is the template already similarity-aligned into the target's frame.
IcpResult nonRigidIcp(const std::vector<Eigen::Vector3d>& source, const std::vector<std::uint32_t>& sourceTriangles,
                      const std::vector<float>& fitWeight, const std::vector<IcpLandmark>& landmarks,
                      const IcpTarget& target, const IcpSettings& settings, const Progress& progress = {});

}  // namespace parley::character
