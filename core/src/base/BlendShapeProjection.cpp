// Least squares onto the blend shapes through the normal equations: the C x C Gram matrix is
// factored once and every frame is one solve, so long clips cost little beyond reading them.
#include "parley/base/BlendShapeProjection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"

namespace parley {

BlendShapeProjection projectOntoBlendShapes(const VertexSequence& sequence, const std::vector<float>& rest,
                                            const BlendShapes& shapes, const Progress& progress) {
    if (sequence.vertices != shapes.vertices)
        throw Error("projection onto blend shapes: the sequence has " + std::to_string(sequence.vertices) +
                    " vertices, the blend shapes " + std::to_string(shapes.vertices));
    if (rest.size() != shapes.vertices * 3) throw Error("projection onto blend shapes: rest has the wrong size");
    const Eigen::Index C = Eigen::Index(shapes.count()), D = Eigen::Index(rest.size());
    const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> targetsF(
        shapes.targets.data(), C, D);
    const Eigen::MatrixXd targets = targetsF.cast<double>();
    Eigen::MatrixXd gram = targets * targets.transpose();
    // A tiny ridge keeps elements that W never trained (all but zero) from making the system
    // singular; it shifts well-conditioned solutions by ~1e-10 relative.
    const double ridge = 1e-10 * std::max(gram.trace() / std::max<Eigen::Index>(C, 1), 1e-30);
    gram.diagonal().array() += ridge;
    const Eigen::LDLT<Eigen::MatrixXd> solver(gram);

    BlendShapeProjection out;
    out.weights.names = shapes.names;
    out.weights.frames = sequence.frames;
    out.weights.fps = sequence.fps;
    out.weights.values.assign(sequence.frames * shapes.count(), 0.f);
    const Eigen::Map<const Eigen::VectorXf> restV(rest.data(), D);
    double residualSq = 0, motionSq = 0;
    for (std::size_t t = 0; t < sequence.frames; ++t) {
        if (t % 64 == 0) progress.checkCancelled();
        const Eigen::VectorXd delta = (Eigen::Map<const Eigen::VectorXf>(sequence.frame(t), D) - restV).cast<double>();
        const Eigen::VectorXd z = solver.solve(targets * delta);
        const Eigen::VectorXd residual = delta - targets.transpose() * z;
        for (Eigen::Index c = 0; c < C; ++c) out.weights.values[t * shapes.count() + std::size_t(c)] = float(z[c]);
        for (Eigen::Index v = 0; v < D / 3; ++v) {
            const double r2 = residual.segment<3>(3 * v).squaredNorm();
            residualSq += r2;
            motionSq += delta.segment<3>(3 * v).squaredNorm();
            out.residualMax = std::max(out.residualMax, std::sqrt(r2));
        }
        progress.report(double(t + 1) / double(sequence.frames), "projecting onto the blend shapes");
    }
    const double n = double(std::max<std::size_t>(1, sequence.frames * shapes.vertices));
    out.residualRms = std::sqrt(residualSq / n);
    out.motionRms = std::sqrt(motionSq / n);
    return out;
}

}  // namespace parley
