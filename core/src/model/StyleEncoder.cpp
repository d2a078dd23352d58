#include "model/StyleEncoder.h"

#include "model/ResidualUnit.h"
#include "parley/base/Error.h"

namespace parley::model {

StyleEncoderImpl::StyleEncoderImpl(const ModelConfig& config)
    : channels_(config.channels), diffStd_(config.styleDiffStd) {
    // Units 0 and 2 (or 0 and 1 with only two units) halve the time axis: /4 in all.
    const int blocks = std::max(2, config.styleBlocks);
    const int second = blocks >= 3 ? 2 : 1;
    units_ = register_module("units", torch::nn::Sequential());
    int in = config.channels;
    for (int i = 0; i < blocks; ++i) {
        units_->push_back(ResidualUnit(in, config.styleChannels, i == 0 || i == second ? 2 : 1));
        in = config.styleChannels;
    }
    const int statsDim = config.styleChannels * (diffStd_ ? 3 : 2);
    head_ = register_module("head", torch::nn::Linear(statsDim, 2 * config.channels));
    // Start as the identity modulation (sigma 1, mu 0) with a small data-dependent part.
    torch::NoGradGuard guard;
    head_->weight.mul_(0.1);
    head_->bias.zero_();
    head_->bias.narrow(0, 0, config.channels).fill_(1.0);
}

std::pair<torch::Tensor, torch::Tensor> StyleEncoderImpl::forward(const torch::Tensor& embedded) {
    if (embedded.size(2) / 4 < 2)
        throw Error("style reference clip too short: " + std::to_string(embedded.size(2)) + " frames, need at least " +
                    std::to_string(kMinFrames) + " (two frames after the style encoder's 4x downsampling)");
    auto z = units_->forward(embedded);  // (B, C_face, T'/4)
    auto mean = z.mean(2);
    auto stdev = torch::sqrt(z.var(2, /*unbiased=*/false) + 1e-5);
    std::vector<torch::Tensor> stats{mean, stdev};
    if (diffStd_) {
        auto d = z.narrow(2, 1, z.size(2) - 1) - z.narrow(2, 0, z.size(2) - 1);
        stats.push_back(torch::sqrt(d.var(2, false) + 1e-5));
    }
    auto out = head_(torch::cat(stats, 1));
    return {out.narrow(1, 0, channels_), out.narrow(1, channels_, channels_)};
}

}  // namespace parley::model
