#include "model/Loss.h"

namespace parley::model {

Loss trainingLoss(FaceModelImpl& model, const torch::Tensor& prediction, const torch::Tensor& target) {
    Loss l;
    l.reconstruction = (prediction - target).pow(2).sum(-1).mean();
    const double beta = model.config().beta;
    // With beta 0 the term is left out of the graph entirely: no gradient flows from it. With a
    // proximal L1 (l1_proximal) the trainer shrinks W itself; the term is only reported.
    l.l1 = beta > 0 ? beta * model.l1() : torch::zeros({});
    if (model.config().l1Proximal > 0) l.l1 = l.l1.detach();
    l.total = beta > 0 ? l.reconstruction + l.l1 : l.reconstruction;
    return l;
}

}  // namespace parley::model
