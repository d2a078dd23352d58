#include "model/Loss.h"

namespace parley::model {

namespace {

// beta * sum |W|, the contact term and the total, on top of a reconstruction term.
Loss withL1(FaceModelImpl& model, torch::Tensor reconstruction, torch::Tensor contact) {
    Loss l;
    l.reconstruction = std::move(reconstruction);
    const double beta = model.config().beta;
    // With beta 0 the term is left out of the graph entirely: no gradient flows from it. With a
    // proximal L1 (l1_proximal) the trainer shrinks W itself; the term is only reported.
    l.l1 = beta > 0 ? beta * model.l1() : torch::zeros({});
    if (model.config().l1Proximal > 0) l.l1 = l.l1.detach();
    l.total = beta > 0 ? l.reconstruction + l.l1 : l.reconstruction;
    l.contact = contact.defined() ? contact : torch::zeros({});
    if (contact.defined()) l.total = l.total + contact;
    return l;
}

bool hasContact(const LipContact* contact, const torch::Tensor& mask) {
    return contact && contact->weight() > 0 && mask.defined();
}

}  // namespace

Loss trainingLoss(FaceModelImpl& model, const torch::Tensor& prediction, const torch::Tensor& target,
                  const LipContact* contact, const torch::Tensor& mask) {
    const auto term = hasContact(contact, mask)
                          ? contact->term(contact->offsets(prediction) - contact->offsets(target), mask)
                          : torch::Tensor();
    return withL1(model, (prediction - target).pow(2).sum(-1).mean(), term);
}

Loss trainingLossOfMotion(FaceModelImpl& model, const torch::Tensor& zPred, const torch::Tensor& templates,
                          const torch::Tensor& target, const LipContact* contact, const torch::Tensor& mask) {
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
    // The template's pair offsets cancel: the error is alpha W^T z's offsets minus D's.
    const auto term = hasContact(contact, mask)
                          ? contact->term(contact->offsetsOfMotion(W, z, alpha) - contact->offsets(D), mask)
                          : torch::Tensor();
    return withL1(model, (alpha * alpha * quadratic - 2 * alpha * cross + constant) / frames, term);
}

}  // namespace parley::model
