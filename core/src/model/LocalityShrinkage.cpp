#include "model/LocalityShrinkage.h"

#include "parley/base/Error.h"

namespace parley::model {

LocalityShrinkage::LocalityShrinkage(const torch::Tensor& templateFrame, const std::array<double, 2>& radius) {
    positions_ = templateFrame.detach().to(torch::kFloat32).reshape({-1, 3}).contiguous();
    const double diagonal = (std::get<0>(positions_.max(0)) - std::get<0>(positions_.min(0))).norm().item<double>();
    // A template of one point has no regions to speak of (and would divide by zero below).
    if (!(diagonal > 0)) throw Error("locality_strength: the training template has no extent (its vertices coincide)");
    near_ = radius[0] * diagonal;
    far_ = radius[1] * diagonal;
}

torch::Tensor LocalityShrinkage::supportWeights(const torch::Tensor& W) const {
    torch::NoGradGuard guard;
    return weightsFor(W.detach().reshape({W.size(0), -1, 3}).norm(2, -1));
}

torch::Tensor LocalityShrinkage::weightsFor(const torch::Tensor& magnitude) const {
    const auto peaks = magnitude.argmax(1);  // (C)
    const auto positions = positions_.to(magnitude.device());
    const auto distance = torch::cdist(positions.index_select(0, peaks), positions);  // (C, N)
    return ((distance - near_) / (far_ - near_)).clamp(0.0, 1.0);
}

void LocalityShrinkage::apply(const torch::Tensor& W, double amount) const {
    if (amount <= 0) return;
    torch::NoGradGuard guard;
    auto triples = W.view({W.size(0), -1, 3});
    const auto magnitude = triples.norm(2, -1);
    const auto lambda = weightsFor(magnitude);
    // Group soft threshold: a triple keeps its direction and loses amount * lambda of its length.
    const auto scale = (1.0 - amount * lambda / magnitude.clamp_min(1e-20)).clamp_min(0.0);
    triples.mul_(scale.unsqueeze(-1));
}

}  // namespace parley::model
