#include "model/VertexMap.h"

namespace parley::model {

VertexMap::VertexMap(const FaceModelImpl& model, const Normalisation& normalisation, const torch::Tensor& templN)
    : base_(normalisation.invert(templN.detach()).contiguous()),
      scaled_((model.embedding().detach() * float(model.config().alpha * normalisation.std)).contiguous()) {}

torch::Tensor VertexMap::rows(const torch::Tensor& zRows) const {
    torch::NoGradGuard guard;
    return torch::addmm(base_, zRows, scaled_).to(torch::kCPU).contiguous();
}

}  // namespace parley::model
