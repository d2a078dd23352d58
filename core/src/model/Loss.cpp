#include "model/Loss.h"

namespace parley::model {

namespace {

// beta * sum |W| and the total, on top of a reconstruction term.
Loss withL1(FaceModelImpl& model, torch::Tensor reconstruction) {
    Loss l;
    l.reconstruction = std::move(reconstruction);
    const double beta = model.config().beta;
    // With beta 0 the term is left out of the graph entirely: no gradient flows from it. With a
    // proximal L1 (l1_proximal) the trainer shrinks W itself; the term is only reported.
    l.l1 = beta > 0 ? beta * model.l1() : torch::zeros({});
    if (model.config().l1Proximal > 0) l.l1 = l.l1.detach();
    l.total = beta > 0 ? l.reconstruction + l.l1 : l.reconstruction;
    return l;
}

}  // namespace

Loss trainingLoss(FaceModelImpl& model, const torch::Tensor& prediction, const torch::Tensor& target) {
    return withL1(model, (prediction - target).pow(2).sum(-1).mean());
}

Loss trainingLossOfMotion(FaceModelImpl& model, const torch::Tensor& zPred, const torch::Tensor& templates,
                          const torch::Tensor& target) {
    const double alpha = model.config().alpha;
    const auto& W = model.embedding();     // (C, 3N)
    const auto z = zPred.transpose(1, 2);  // (B, T, C)
    const auto frames = double(z.size(0) * z.size(1));
    const torch::Tensor D = (target - templates.unsqueeze(1)).detach();  // (B, T, 3N), no gradient
    const auto WD = torch::matmul(D, W.t());                             // (B, T, C)
    const auto gram = torch::matmul(W, W.t());                           // (C, C)
    const auto quadratic = (torch::matmul(z, gram) * z).sum();
    const auto cross = (z * WD).sum();
    const auto constant = torch::dot(D.reshape({-1}), D.reshape({-1}));  // no temporary of D's size
    return withL1(model, (alpha * alpha * quadratic - 2 * alpha * cross + constant) / frames);
}

}  // namespace parley::model
