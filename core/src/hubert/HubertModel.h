#pragma once
// INTERNAL HEADER (includes torch). Only core/src/* (the model area's `hubert` audio encoder, the
// FeatureExtractor facade) and tests/hubert may include it. Never include it from widgets/, the
// GUI or the CLI: they use the torch-free parley/hubert/FeatureExtractor.h.
//
// HuBERT / wav2vec 2.0 encoder (base and large shapes, and anything a config.json describes):
//   wave [B, S] (16 kHz mono float) -> conv feature extractor (50 Hz) -> feature projection
//   -> positional conv embedding -> transformer layers -> one [B, T, hidden] tensor per layer.
// Outputs match torchaudio's Wav2Vec2Model.extract_features: layer k (1-based) is the output of
// transformer layer k; for pre-norm models the encoder's final layer norm is NOT applied.
// Gradients flow through everything (the paper fine-tunes HuBERT after a frozen warm-up).
#include <torch/torch.h>

#include <string>
#include <vector>

#include "hubert/HubertLayers.h"
#include "parley/base/Progress.h"
#include "parley/hubert/HubertConfig.h"
#include "parley/hubert/Precision.h"

namespace parley::hubert {

class HubertModelImpl : public torch::nn::Module {
public:
    explicit HubertModelImpl(const HubertConfig& config);

    // wave [B, S] float32, already normalised if config().doNormalize (see normalizeWaveform).
    // Returns one [B, T, hiddenSize] tensor per transformer layer; maxLayers > 0 stops after that
    // many layers (cheaper when only an early layer is wanted). T = config().framesFor(S).
    // sampleLengths (optional, int64 [B]): valid samples per row, for zero-padded batches; padded
    // frames are masked out of attention (their outputs are meaningless).
    std::vector<torch::Tensor> forward(const torch::Tensor& wave, int maxLayers = 0,
                                       const torch::Tensor& sampleLengths = {});

    // The conv feature extractor alone: [B, S] -> [B, T, convDim.back()].
    torch::Tensor convFeatures(const torch::Tensor& wave);
    // The final layer norm of a pre-norm model (identity for post-norm ones, whose layer norm
    // sits before the layers): turns the last layer's output into HF's last_hidden_state.
    torch::Tensor finalNorm(const torch::Tensor& lastLayerOutput);

    const HubertConfig& config() const { return config_; }
    int hiddenSize() const { return config_.hiddenSize; }
    int numLayers() const { return config_.numHiddenLayers; }
    // Sets requires_grad on every parameter: false for the paper's frozen warm-up, true after it.
    void setTrainable(bool trainable);

private:
    HubertConfig config_;
    ConvFeatureExtractor featureExtractor{nullptr};
    FeatureProjection featureProjection{nullptr};
    TransformerEncoder encoder{nullptr};
};
TORCH_MODULE(HubertModel);

struct LoadedHubert {
    HubertModel module{nullptr};  // in eval() mode, parameters requiring grad
    HubertConfig config;          // the architecture, as read from config.json (or inferred)
    bool doNormalize = false;     // preprocessor_config.json's do_normalize
    std::string weightsFile;      // the file the tensors came from
};

// Loads pretrained weights. `path` is one of
//  - a Hugging Face folder: model.safetensors + config.json [+ preprocessor_config.json];
//  - a .safetensors file (config.json, preprocessor_config.json read from its folder);
//  - a torchaudio / fairseq-style state dict saved with torch.save (.pt/.pth/.bin), with a
//    config.json beside it, or else the architecture inferred from the tensor shapes.
// Key names with or without a "hubert."/"wav2vec2." prefix, HF / torchaudio / fairseq naming, and
// both weight-norm namings (weight_g/weight_v, parametrizations.weight.original0/1) are accepted.
// Throws parley::Error naming the file and, for a missing or mis-shaped tensor, the tensor.
LoadedHubert loadHubert(const std::string& path);

// Zero mean, unit variance per row ([S] or [B, S]) as HF's Wav2Vec2FeatureExtractor does it.
torch::Tensor normalizeWaveform(const torch::Tensor& wave);

// 1-based layer index (negative counts from the end: -1 = last) -> 1-based index; throws
// parley::Error when out of range.
int resolveLayer(int layer, int numLayers);

// Long audio: the transformer is quadratic in length, so audio longer than one window is run in
// overlapping windows whose outputs are cross-faded (linear ramps over each overlap), which also
// down-weights the context-starved window edges.
struct WindowOptions {
    double windowSeconds = 20.0;
    double overlapSeconds = 2.0;
    Precision precision = Precision::Float32;
};

// wave [S] (normalised if the checkpoint wants it) -> for each requested layer (1-based, -1 =
// last) a [T, hidden] float32 tensor, T = config.framesFor(S). Runs without grad, in the module's
// current train/eval mode (call eval() first). Calls progress.checkCancelled() per window.
std::vector<torch::Tensor> extractLayersWindowed(HubertModel& model, const torch::Tensor& wave,
                                                 const std::vector<int>& layers, const WindowOptions& options = {},
                                                 const Progress& progress = {});

// Sets torch's intra-op threads from the hardware (once per process; PARLEY_THREADS overrides).
void configureTorchThreads();

}  // namespace parley::hubert
