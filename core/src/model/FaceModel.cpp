#include "model/FaceModel.h"

#include <cmath>

#include "hubert/AutocastScope.h"
#include "model/FrameResampling.h"
#include "model/ResidualUnit.h"
#include "model/distributed/SyncBatchNorm.h"

namespace parley::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

FaceModelImpl::FaceModelImpl(const ModelConfig& config, int64_t vertexCount, const std::string& hubertWeights)
    : config_(config), vertexCount_(vertexCount) {
    config_.validate();
    const int C = config.channels;
    // W maps a 3N frame to C features; std 1/sqrt(3N) keeps embeddings of unit-scale frames O(1).
    W_ = register_parameter("W", torch::randn({C, 3 * vertexCount}) / std::sqrt(double(3 * vertexCount)));
    audio_ = register_module("audio", makeAudioEncoder(config, hubertWeights));
    projection_ = register_module("projection", nn::Conv1d(nn::Conv1dOptions(audio_->featureChannels(), C, 1)));
    projectionBn_ = register_module("projection_bn", nn::BatchNorm1d(C));
    style_ = register_module("style", StyleEncoder(config));
    decoder_ = register_module("decoder", nn::Sequential());
    for (int i = 0; i < config.decoderBlocks; ++i) decoder_->push_back(ResidualUnit(C, C));
}

torch::Tensor FaceModelImpl::project(const torch::Tensor& features50, int64_t frames) {
    auto z = projectEncoderFrames(features50);
    return resampleFrames(z, 0, frames, encoderFramesPerMeshFrame(), 0, z.size(2));
}

torch::Tensor FaceModelImpl::projectEncoderFrames(const torch::Tensor& features50) {
    return batchNorm(*projectionBn_, projection_(features50));
}

torch::Tensor FaceModelImpl::encodeAudio(const torch::Tensor& inputs, int64_t frames) {
    return project(audio_->forward(inputs), frames);
}

std::pair<torch::Tensor, torch::Tensor> FaceModelImpl::style(const torch::Tensor& clips,
                                                             const torch::Tensor& templates) {
    // Paper Eq. 1: remove the clip's own mean face so only motion remains (option: the template).
    // W is linear, so the reference is removed after embedding, in C channels: (clip - ref) W^T
    // = clip W^T - ref W^T without a (B, T', 3N) difference (or a 3N-wide mean) of the clips.
    auto embedded = torch::matmul(clips, W_.t());  // (B, T', C)
    auto reference = config_.styleMean == StyleMean::Clip ? embedded.mean(1, /*keepdim=*/true)
                                                          : torch::matmul(templates, W_.t()).unsqueeze(1);
    return style_((embedded - reference).transpose(1, 2));
}

std::pair<torch::Tensor, torch::Tensor> FaceModelImpl::identityStyle(int64_t batch) const {
    return {torch::ones({batch, config_.channels}, W_.options().requires_grad(false)),
            torch::zeros({batch, config_.channels}, W_.options().requires_grad(false))};
}

torch::Tensor FaceModelImpl::fuse(const torch::Tensor& zAudio, const TimeStats& stats, const torch::Tensor& sigma,
                                  const torch::Tensor& mu, const torch::Tensor& templates) {
    auto fused = applyModulation(zAudio, stats, sigma, mu, config_.modulation);
    auto templEmbedding = torch::matmul(templates, (config_.templateGrad ? W_ : W_.detach()).t());  // (B, C)
    return fused + templEmbedding.unsqueeze(2);
}

torch::Tensor FaceModelImpl::decode(const torch::Tensor& fused) { return decoder_->forward(fused); }

torch::Tensor FaceModelImpl::toVertices(const torch::Tensor& zPred, const torch::Tensor& templates) {
    return templates.unsqueeze(1) + config_.alpha * torch::matmul(zPred.transpose(1, 2), W_);
}

torch::Tensor FaceModelImpl::forward(const torch::Tensor& inputs, int64_t frames, const torch::Tensor& styleClips,
                                     const torch::Tensor& templates) {
    return toVertices(forwardMotion(inputs, frames, styleClips, templates), templates);
}

torch::Tensor FaceModelImpl::forwardMotion(const torch::Tensor& inputs, int64_t frames, const torch::Tensor& styleClips,
                                           const torch::Tensor& templates) {
    torch::Tensor features50, zPred;
    {
        hubert::AutocastScope reduced(reduced_);
        features50 = audio_->forward(inputs);
    }
    auto zAudio = project(features50.to(torch::kFloat32), frames);
    auto [sigma, mu] = config_.composite ? style(styleClips, templates) : identityStyle(inputs.size(0));
    auto fused = fuse(zAudio, timeStats(zAudio, config_.adainEps), sigma, mu, templates);
    {
        hubert::AutocastScope reduced(reduced_);
        zPred = decode(fused);
    }
    return zPred.to(torch::kFloat32);
}

}  // namespace parley::model
