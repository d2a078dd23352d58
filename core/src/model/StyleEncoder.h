#pragma once
// The style encoder (the composite nature): W-embedded, mean-removed reference frames ->
// 1D residual units that downsample time by 4 -> statistics over time (mean, std; optionally
// the std of the first difference) -> one linear layer -> sigma_pred, mu_pred (C each).
#include <torch/torch.h>

#include "model/ModelConfig.h"

namespace parley::model {

class StyleEncoderImpl : public torch::nn::Module {
public:
    StyleEncoderImpl(const ModelConfig& config);
    // embedded: (B, C, T') frames already embedded with W. Returns {sigma_pred, mu_pred}, (B, C).
    // Throws parley::Error when T' / 4 < 2 (the std over time needs two frames).
    std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& embedded);
    static constexpr int kMinFrames = 8;

private:
    int channels_;
    bool diffStd_;
    torch::nn::Sequential units_{nullptr};
    torch::nn::Linear head_{nullptr};
};
TORCH_MODULE(StyleEncoder);

}  // namespace parley::model
