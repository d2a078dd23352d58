#pragma once
// Regional support maps for W (ModelConfig::localityStrength): a proximal step that cuts each
// element's far ends and leaves its own region alone. An element's region is centred on its
// peak vertex, found afresh at every step, so an element may move while it finds its role.
#include <array>

#include <torch/torch.h>

namespace parley::model {

class LocalityShrinkage {
public:
    // `templateFrame` (3N): the mean training template; `radius`: [near, far] as fractions of its
    // bounding-box diagonal.
    LocalityShrinkage(const torch::Tensor& templateFrame, const std::array<double, 2>& radius);

    // lambda (C, N) for W (C, 3N): 0 within `near` of each element's peak vertex, 1 beyond `far`.
    torch::Tensor supportWeights(const torch::Tensor& W) const;
    // W <- each (element, vertex) xyz triple shrunk in length by amount * lambda, to zero at most.
    void apply(const torch::Tensor& W, double amount) const;

private:
    torch::Tensor weightsFor(const torch::Tensor& magnitude) const;  // (C, N) magnitudes -> lambda
    torch::Tensor positions_;                                        // (N, 3)
    double near_, far_;                                              // absolute distances
};

}  // namespace parley::model
