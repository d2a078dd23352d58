#pragma once
// INTERNAL HEADER (includes torch). HuBERT's linear layer: torch's Linear (same parameters,
// names and initialisation, so checkpoints map onto it unchanged), which inside an Int8Scope
// runs as libtorch's dynamically quantised int8 GEMM on oneDNN: the weight quantised once per
// tensor, symmetric, and packed again whenever it changes; the activations quantised per call.
// The linear layers hold nearly all of HuBERT-large's multiply-adds.
#include <torch/torch.h>

namespace parley::hubert {

class DenseImpl : public torch::nn::LinearImpl {
public:
    DenseImpl(int64_t in, int64_t out) : torch::nn::LinearImpl(torch::nn::LinearOptions(in, out)) {}
    torch::Tensor forward(const torch::Tensor& x);

private:
    c10::IValue packed_;          // the int8 weight in oneDNN's layout
    int64_t packedVersion_ = -1;  // weight's version counter when it was packed
};
TORCH_MODULE(Dense);

// Whether this libtorch can run Dense in int8 (its oneDNN quantised engine).
bool int8Available();

}  // namespace parley::hubert
