#include "model/HubertAudioEncoder.h"

#include <optional>

#include "hubert/HubertModel.h"
#include "parley/base/Error.h"
#include "parley/hubert/WeightsLocation.h"

namespace parley::model {

namespace {

// HuBERT on raw 16 kHz samples: its conv front end has a 400-sample window and a 320-sample hop,
// so output frame j covers samples [320 j, 320 j + 400).
class HubertAudioEncoderImpl : public AudioEncoderImpl {
public:
    HubertAudioEncoderImpl(const ModelConfig& config, const std::string& weights) {
        const std::optional<std::string> requested = weights.empty() ? std::nullopt : std::optional(weights);
        hubert::LoadedHubert loaded = hubert::loadHubert(hubert::resolveWeights(requested));
        hubert_ = register_module("hubert", loaded.module);
        doNormalize_ = loaded.doNormalize;
        channels_ = loaded.config.hiddenSize;
        layers_ = loaded.config.numHiddenLayers;
        weightedSum_ = config.hubertWeightedSum;
        layer_ = hubert::resolveLayer(config.hubertLayer, layers_);
        if (weightedSum_) layerWeights_ = register_parameter("layer_weights", torch::zeros({layers_}));
    }

    torch::Tensor prepare(const torch::Tensor& samples) const override {
        auto wave = samples.dim() == 1 ? samples.unsqueeze(0) : samples;
        return doNormalize_ ? hubert::normalizeWaveform(wave) : wave.clone();
    }
    double inputRate() const override { return 16000.0; }
    int inputPerOutput() const override { return 320; }
    int inputExtra() const override { return 80; }
    int featureChannels() const override { return channels_; }
    int contextFrames() const override { return 50; }  // 1 s each side: attention sees the whole window

    torch::Tensor forward(const torch::Tensor& inputs) override {
        auto wave = inputs.select(1, 0);  // (B, S)
        auto outputs = hubert_->forward(wave, weightedSum_ ? 0 : layer_);
        torch::Tensor features;
        if (weightedSum_) {
            // A learned softmax-weighted sum of every layer's output.
            auto w = torch::softmax(layerWeights_, 0);
            features = outputs[0] * w[0];
            for (int i = 1; i < layers_; ++i) features = features + outputs[std::size_t(i)] * w[i];
        } else {
            features = outputs[std::size_t(layer_ - 1)];
        }
        return features.transpose(1, 2);  // (B, hidden, T50)
    }

    void setFrozen(bool frozen) override { hubert_->setTrainable(!frozen); }

private:
    hubert::HubertModel hubert_{nullptr};
    torch::Tensor layerWeights_;
    bool doNormalize_ = false, weightedSum_ = false;
    int channels_ = 0, layers_ = 0, layer_ = 0;
};

}  // namespace

std::shared_ptr<AudioEncoderImpl> makeHubertAudioEncoder(const ModelConfig& config, const std::string& weights) {
    return std::make_shared<HubertAudioEncoderImpl>(config, weights);
}

}  // namespace parley::model
