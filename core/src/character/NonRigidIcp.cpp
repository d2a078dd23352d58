#include "NonRigidIcp.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "SurfaceGeometry.h"
#include "parley/base/Error.h"

namespace parley::character {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// Closest points on the target for every weighted template vertex; weights are zero where the
// match is rejected.
std::size_t matchClosest(const std::vector<Eigen::Vector3d>& deformed,
                         const std::vector<std::uint32_t>& sourceTriangles, const std::vector<float>& fitWeight,
                         const IcpTarget& target, const IcpSettings& settings, std::vector<Eigen::Vector3d>& matches,
                         std::vector<double>& weights) {
    const auto normals = vertexNormals(deformed, sourceTriangles);
    const double cosLimit = std::cos(settings.normalAngleDegrees * 3.14159265358979323846 / 180.0);
    const auto& tri = *target.triangles;
    std::size_t accepted = 0;
    for (std::size_t i = 0; i < deformed.size(); ++i) {
        weights[i] = 0;
        if (fitWeight[i] <= 0) continue;
        const SurfacePoint hit = target.surface->closest(deformed[i], settings.maxDistance);
        if (!hit.found()) continue;
        // On the rim of an open target (a face mask, a neck cut) the closest point is where the
        // surface ends, not where this vertex belongs.
        bool onRim = true;
        for (int k = 0; k < 3; ++k)
            if (hit.barycentric[k] > 1e-9 && !(*target.boundary)[tri[3 * hit.triangle + k]]) onRim = false;
        if (onRim) continue;
        const Eigen::Vector3d n = triangleNormal(*target.points, tri, hit.triangle);
        if (normals[i].dot(n) < cosLimit) continue;
        matches[i] = hit.point;
        weights[i] = fitWeight[i];
        ++accepted;
    }
    return accepted;
}

}  // namespace

IcpResult nonRigidIcp(const std::vector<Eigen::Vector3d>& source, const std::vector<std::uint32_t>& sourceTriangles,
                      const std::vector<float>& fitWeight, const std::vector<IcpLandmark>& landmarks,
                      const IcpTarget& target, const IcpSettings& settings, const Progress& progress) {
    const std::size_t n = source.size();
    const auto edges = uniqueEdges(sourceTriangles);
    // Work in coordinates where the template's mean edge is 1 long, so the stiffness schedule means
    // the same for a template in metres and a character in centimetres.
    double meanEdge = 0;
    for (const auto& [a, b] : edges) meanEdge += (source[a] - source[b]).norm();
    meanEdge = edges.empty() ? 1.0 : meanEdge / double(edges.size());
    if (!(meanEdge > 0)) throw Error("the template's edges have zero length");
    const double unit = 1.0 / meanEdge;
    const Eigen::Vector3d centre =
        std::accumulate(source.begin(), source.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / double(n);
    auto toWork = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d((p - centre) * unit); };

    std::vector<Eigen::Vector4d> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] << toWork(source[i]), 1.0;
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(4 * Eigen::Index(n), 3);
    for (std::size_t i = 0; i < n; ++i) X.block<3, 3>(4 * Eigen::Index(i), 0).setIdentity();

    std::vector<Eigen::Vector3d> deformed(source), matches(n, Eigen::Vector3d::Zero());
    std::vector<double> weights(n, 0.0);
    const Eigen::Vector4d g2(1, 1, 1, settings.gamma * settings.gamma);
    const std::size_t weighted =
        std::size_t(std::count_if(fitWeight.begin(), fitWeight.end(), [](float w) { return w > 0; }));
    const std::size_t stages = settings.stiffness.size();
    IcpResult result;
    Eigen::SimplicialLLT<SparseMatrix> solver;
    for (std::size_t stage = 0; stage < stages; ++stage) {
        const double alpha = settings.stiffness[stage];
        const double beta = stage < settings.landmarkWeight.size() ? settings.landmarkWeight[stage] : 0.0;
        for (int iteration = 0; iteration < settings.iterationsPerStage; ++iteration) {
            progress.checkCancelled();
            const std::size_t accepted =
                matchClosest(deformed, sourceTriangles, fitWeight, target, settings, matches, weights);
            result.acceptedFraction = weighted ? double(accepted) / double(weighted) : 0.0;

            std::vector<Triplet> entries;
            entries.reserve(16 * n + 8 * edges.size());
            Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(4 * Eigen::Index(n), 3);
            const double a2 = alpha * alpha;
            for (const auto& [a, b] : edges)
                for (int k = 0; k < 4; ++k) {
                    const double s = a2 * g2[k];
                    entries.emplace_back(4 * a + k, 4 * a + k, s);
                    entries.emplace_back(4 * b + k, 4 * b + k, s);
                    entries.emplace_back(4 * a + k, 4 * b + k, -s);
                    entries.emplace_back(4 * b + k, 4 * a + k, -s);
                }
            auto addPoint = [&](std::size_t i, double w2, const Eigen::Vector3d& u) {
                const Eigen::Matrix4d vv = w2 * v[i] * v[i].transpose();
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 4; ++c) entries.emplace_back(4 * i + r, 4 * i + c, vv(r, c));
                rhs.block<4, 3>(4 * Eigen::Index(i), 0) += w2 * v[i] * u.transpose();
            };
            for (std::size_t i = 0; i < n; ++i) {
                if (weights[i] > 0) addPoint(i, weights[i] * weights[i], toWork(matches[i]));
                // A whisper of pull toward the current solution keeps parts without data or edges solvable.
                for (int k = 0; k < 4; ++k) entries.emplace_back(4 * i + k, 4 * i + k, 1e-8);
                rhs.block<4, 3>(4 * Eigen::Index(i), 0) += 1e-8 * X.block<4, 3>(4 * Eigen::Index(i), 0);
            }
            for (const auto& l : landmarks) addPoint(l.vertex, beta * beta, toWork(l.target));

            SparseMatrix A(4 * Eigen::Index(n), 4 * Eigen::Index(n));
            A.setFromTriplets(entries.begin(), entries.end());
            solver.compute(A);
            if (solver.info() != Eigen::Success)
                throw Error("non-rigid fit: the linear system could not be factorised");
            Eigen::MatrixXd next = solver.solve(rhs);
            if (!next.allFinite()) throw Error("non-rigid fit diverged (non-finite transforms)");
            const double change = (next - X).norm() / std::sqrt(double(n));
            X = std::move(next);
            for (std::size_t i = 0; i < n; ++i) {
                const Eigen::Vector3d w = X.block<4, 3>(4 * Eigen::Index(i), 0).transpose() * v[i];
                deformed[i] = w / unit + centre;
            }
            ++result.iterations;
            progress.report((double(stage) + double(iteration + 1) / settings.iterationsPerStage) / double(stages),
                            "non-rigid fit: stiffness " + std::to_string(alpha).substr(0, 5));
            if (change < 1e-4) break;
        }
    }
    result.matched.resize(n);
    for (std::size_t i = 0; i < n; ++i) result.matched[i] = weights[i] > 0;
    result.points = std::move(deformed);
    return result;
}

}  // namespace parley::character
