#include "model/ResidualUnit.h"

#include "model/distributed/SyncBatchNorm.h"

namespace parley::model {

namespace nn = torch::nn;

ResidualUnitImpl::ResidualUnitImpl(int inChannels, int outChannels, int stride) {
    conv1_ = register_module(
        "conv1", nn::Conv1d(nn::Conv1dOptions(inChannels, outChannels, 3).stride(stride).padding(1).bias(false)));
    bn1_ = register_module("bn1", nn::BatchNorm1d(outChannels));
    act_ = register_module("act", nn::PReLU());
    conv2_ =
        register_module("conv2", nn::Conv1d(nn::Conv1dOptions(outChannels, outChannels, 3).padding(1).bias(false)));
    bn2_ = register_module("bn2", nn::BatchNorm1d(outChannels));
    if (inChannels != outChannels || stride != 1) {
        shortcutConv_ = register_module(
            "shortcut_conv", nn::Conv1d(nn::Conv1dOptions(inChannels, outChannels, 1).stride(stride).bias(false)));
        shortcutBn_ = register_module("shortcut_bn", nn::BatchNorm1d(outChannels));
    }
    initConvs(*this);
}

torch::Tensor ResidualUnitImpl::forward(const torch::Tensor& x) {
    auto y = batchNorm(*bn2_, conv2_(act_(batchNorm(*bn1_, conv1_(x)))));
    auto s = shortcutConv_ ? batchNorm(*shortcutBn_, shortcutConv_(x)) : x;
    return y + s;
}

void initConv(torch::nn::Conv1dImpl& conv) {
    torch::NoGradGuard guard;
    torch::nn::init::kaiming_normal_(conv.weight, 0.0, torch::kFanOut, torch::kReLU);
    if (conv.bias.defined()) conv.bias.zero_();
}

void initConvs(torch::nn::Module& module) {
    // Children only: a module under construction is not yet owned by a shared_ptr.
    for (auto& m : module.modules(/*include_self=*/false))
        if (auto* conv = m->as<torch::nn::Conv1d>()) initConv(*conv);
}

}  // namespace parley::model
