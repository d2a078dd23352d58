#pragma once
// The "mel" encoder: log-mel frames, a learned per-bin normalisation (BatchNorm), a conv stem
// and 1D residual units at 50 Hz. Small enough to train from scratch on a CPU.
#include "model/AudioEncoder.h"
#include "model/MelSpectrogram.h"
#include "model/ResidualUnit.h"

namespace parley::model {

class MelAudioEncoderImpl : public AudioEncoderImpl {
public:
    explicit MelAudioEncoderImpl(const ModelConfig& config);
    torch::Tensor prepare(const torch::Tensor& samples) const override;
    torch::Tensor prepareWarped(const torch::Tensor& samples, double warp) const override;
    double inputRate() const override { return 50.0; }
    int inputPerOutput() const override { return 1; }
    int featureChannels() const override { return channels_; }
    int contextFrames() const override { return 4 + 2 * blocks_; }
    torch::Tensor forward(const torch::Tensor& inputs) override;
    // For the live stream: the spectrogram, and how many 50 Hz frames each side one output frame
    // depends on (the stem's and every unit's two 3-tap convs; the input norm is per frame).
    const MelSpectrogram& spectrogram() const { return mel_; }
    bool normalisesUtterances() const { return utteranceNorm_; }
    int receptiveFrames() const { return 1 + 2 * blocks_; }

private:
    MelSpectrogram mel_;
    bool utteranceNorm_;  // config mel_normalisation "utterance"
    int channels_, blocks_;
    torch::nn::BatchNorm1d inputNorm_{nullptr};
    torch::nn::Conv1d stem_{nullptr};
    torch::nn::BatchNorm1d stemBn_{nullptr};
    torch::nn::PReLU stemAct_{nullptr};
    torch::nn::Sequential units_{nullptr};
};

}  // namespace parley::model
