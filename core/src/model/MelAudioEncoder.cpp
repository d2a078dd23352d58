#include "model/MelAudioEncoder.h"

#include "model/distributed/SyncBatchNorm.h"

namespace parley::model {

namespace nn = torch::nn;

MelAudioEncoderImpl::MelAudioEncoderImpl(const ModelConfig& config)
    : mel_(config.melBins), utteranceNorm_(config.melNormalisation == "utterance"), channels_(config.melChannels),
      blocks_(config.melBlocks) {
    inputNorm_ = register_module("input_norm", nn::BatchNorm1d(config.melBins));
    stem_ = register_module("stem", nn::Conv1d(nn::Conv1dOptions(config.melBins, channels_, 3).padding(1).bias(false)));
    stemBn_ = register_module("stem_bn", nn::BatchNorm1d(channels_));
    stemAct_ = register_module("stem_act", nn::PReLU());
    units_ = register_module("units", nn::Sequential());
    for (int i = 0; i < blocks_; ++i) units_->push_back(ResidualUnit(channels_, channels_));
    initConv(*stem_);
}

torch::Tensor MelAudioEncoderImpl::prepare(const torch::Tensor& samples) const { return prepareWarped(samples, 1.0); }

torch::Tensor MelAudioEncoderImpl::prepareWarped(const torch::Tensor& samples, double warp) const {
    torch::NoGradGuard guard;
    // A filterbank per warp: cheap (bins x 201 weights) next to the spectrogram it is used on.
    auto x = (warp == 1.0 ? mel_(samples) : MelSpectrogram(mel_.bins(), 16000, warp)(samples)).squeeze(0);
    return utteranceNorm_ ? utteranceNormalised(x) : x;
}

torch::Tensor MelAudioEncoderImpl::forward(const torch::Tensor& inputs) {
    auto x = stemAct_(batchNorm(*stemBn_, stem_(batchNorm(*inputNorm_, inputs))));
    return blocks_ > 0 ? units_->forward(x) : x;
}

}  // namespace parley::model
