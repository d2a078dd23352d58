#pragma once
// The audio encoders behind one interface, chosen by ModelConfig::encoder. An encoder turns
// prepared input frames (log-mel frames, or raw samples for HuBERT) into 50 Hz features; the
// model then projects them to C channels and resamples them to the mesh frame rate.
// prepare() holds the parameter-free part so training can cache it per clip.
#include <memory>

#include <torch/torch.h>

#include "model/ModelConfig.h"

namespace parley::model {

class AudioEncoderImpl : public torch::nn::Module {
public:
    ~AudioEncoderImpl() override = default;
    // 16 kHz mono samples (S) -> (D, F) input frames; no learned parameters involved.
    virtual torch::Tensor prepare(const torch::Tensor& samples) const = 0;
    // prepare() with the vocal tract warp of training-time augmentation (VTLP, see
    // MelSpectrogram). Encoders without a filterbank (HuBERT reads raw samples) ignore it.
    virtual torch::Tensor prepareWarped(const torch::Tensor& samples, double warp) const {
        (void)warp;
        return prepare(samples);
    }
    virtual double inputRate() const = 0;         // input frames per second (50 for mel, 16000 raw)
    virtual int inputPerOutput() const = 0;       // input frames per 50 Hz output frame
    virtual int inputExtra() const { return 0; }  // extra input frames the last output frame needs
    virtual int featureChannels() const = 0;      // channels of the 50 Hz features
    virtual int contextFrames() const = 0;        // output frames of context each side for windowing
    // (B, D, F) -> (B, featureChannels, F / inputPerOutput) at 50 Hz.
    virtual torch::Tensor forward(const torch::Tensor& inputs) = 0;
    // Pretrained encoders are frozen for the first epochs; from-scratch ones ignore this.
    virtual void setFrozen(bool frozen) { (void)frozen; }
};

std::shared_ptr<AudioEncoderImpl> makeAudioEncoder(const ModelConfig& config, const std::string& hubertWeights);

}  // namespace parley::model
