#pragma once
// The paper's network: tied embedding W (C x 3N, no bias), the audio encoder with its 1x1
// projection + BatchNorm and linear resampling to the mesh rate, the style encoder, the
// adaptive modulation, the template embedding and the non-autoregressive residual decoder.
// Everything works in normalised vertex units (see Normalisation).
#include <torch/torch.h>

#include "model/AudioEncoder.h"
#include "model/ModelConfig.h"
#include "model/Modulation.h"
#include "model/StyleEncoder.h"

namespace parley::model {

class FaceModelImpl : public torch::nn::Module {
public:
    FaceModelImpl(const ModelConfig& config, int64_t vertexCount, const std::string& hubertWeights = {});

    const ModelConfig& config() const { return config_; }
    int64_t vertexCount() const { return vertexCount_; }
    AudioEncoderImpl& audioEncoder() { return *audio_; }
    const AudioEncoderImpl& audioEncoder() const { return *audio_; }
    const torch::Tensor& embedding() const { return W_; }  // (C, 3N)

    // 50 Hz encoder output (B, F, T50) -> projected (B, C, frames), linearly resampled.
    torch::Tensor project(const torch::Tensor& features50, int64_t frames);
    // Its two halves, for the live stream: the 1x1 projection + BatchNorm at 50 Hz, and the
    // fixed rate ratio the resampling to mesh frames uses (FrameResampling.h).
    torch::Tensor projectEncoderFrames(const torch::Tensor& features50);
    double encoderFramesPerMeshFrame() const { return 50.0 / fps_; }
    void setFps(double fps) { fps_ = fps; }
    const torch::nn::BatchNorm1d& projectionNorm() const { return projectionBn_; }
    // Prepared input frames (B, D, F) -> (B, C, frames).
    torch::Tensor encodeAudio(const torch::Tensor& inputs, int64_t frames);
    // Reference clips (B, T', 3N) and templates (B, 3N) -> {sigma_pred, mu_pred} (B, C).
    std::pair<torch::Tensor, torch::Tensor> style(const torch::Tensor& clips, const torch::Tensor& templates);
    // The ablation and the identity: sigma 1, mu 0.
    std::pair<torch::Tensor, torch::Tensor> identityStyle(int64_t batch) const;
    // Z_audio (B, C, T) -> Z_fuse + W x template (B, C, T); `stats` = Z_audio's time statistics.
    torch::Tensor fuse(const torch::Tensor& zAudio, const TimeStats& stats, const torch::Tensor& sigma,
                       const torch::Tensor& mu, const torch::Tensor& templates);
    torch::Tensor decode(const torch::Tensor& fused);  // (B, C, T) -> Z_pred (B, C, T)
    // template + alpha * W^T Z_pred: (B, C, T) -> (B, T, 3N)
    torch::Tensor toVertices(const torch::Tensor& zPred, const torch::Tensor& templates);
    // The whole pass: inputs (B, D, F), frames, style clips (B, T', 3N), templates (B, 3N).
    torch::Tensor forward(const torch::Tensor& inputs, int64_t frames, const torch::Tensor& styleClips,
                          const torch::Tensor& templates);
    // forward() up to Z_pred (B, C, T), fp32: what trainingLossOfMotion reads instead of vertices.
    torch::Tensor forwardMotion(const torch::Tensor& inputs, int64_t frames, const torch::Tensor& styleClips,
                                const torch::Tensor& templates);
    torch::Tensor l1() const { return W_.abs().sum(); }
    // Reduced precision for forward(): the audio encoder's and the decoder's convolutions in bf16
    // under CPU autocast (their gradients follow), while the projection, the style branch, the
    // modulation, W's vertex map and the loss stay fp32 and every weight stays an fp32 master.
    // bf16 keeps fp32's exponent range, so no loss scaling is needed.
    void setReducedPrecision(bool enabled) { reduced_ = enabled; }
    bool reducedPrecision() const { return reduced_; }
    int decoderContext() const { return 2 * config_.decoderBlocks + 2; }

private:
    ModelConfig config_;
    int64_t vertexCount_;
    double fps_ = 30.0;
    bool reduced_ = false;
    torch::Tensor W_;
    std::shared_ptr<AudioEncoderImpl> audio_;
    torch::nn::Conv1d projection_{nullptr};
    torch::nn::BatchNorm1d projectionBn_{nullptr};
    StyleEncoder style_{nullptr};
    torch::nn::Sequential decoder_{nullptr};
};
TORCH_MODULE(FaceModel);

}  // namespace parley::model
