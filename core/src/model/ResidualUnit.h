#pragma once
// A 1D residual unit: conv3 -> BatchNorm -> PReLU -> conv3 -> BatchNorm, plus the shortcut
// (identity, or a strided 1x1 conv + BatchNorm when the shape changes); no activation after the
// add. Convs start Kaiming-normal (fan_out), as in the reference implementation.
#include <torch/torch.h>

namespace parley::model {

class ResidualUnitImpl : public torch::nn::Module {
public:
    ResidualUnitImpl(int inChannels, int outChannels, int stride = 1);
    torch::Tensor forward(const torch::Tensor& x);  // (B, Cin, T) -> (B, Cout, ceil(T/stride))

private:
    torch::nn::Conv1d conv1_{nullptr}, conv2_{nullptr}, shortcutConv_{nullptr};
    torch::nn::BatchNorm1d bn1_{nullptr}, bn2_{nullptr}, shortcutBn_{nullptr};
    torch::nn::PReLU act_{nullptr};
};
TORCH_MODULE(ResidualUnit);

// Kaiming-normal (fan_out) init, zero bias: one conv, or every Conv1d below `module`.
void initConv(torch::nn::Conv1dImpl& conv);
void initConvs(torch::nn::Module& module);

}  // namespace parley::model
