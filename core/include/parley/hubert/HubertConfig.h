#pragma once
// The architecture of a HuBERT / wav2vec 2.0 encoder, read from a Hugging Face config.json.
// Torch-free, so the CLI and the GUI can inspect a checkpoint without compiling torch headers.
#include <cstdint>
#include <string>
#include <vector>

namespace parley::hubert {

enum class FeatureExtractorNorm {
    Group,  // "group": GroupNorm (one group per channel) after the first conv only (base models)
    Layer,  // "layer": LayerNorm over channels after every conv (large models)
};

struct HubertConfig {
    // Conv feature extractor: one entry per conv layer.
    std::vector<int> convDim{512, 512, 512, 512, 512, 512, 512};
    std::vector<int> convKernel{10, 3, 3, 3, 3, 2, 2};
    std::vector<int> convStride{5, 2, 2, 2, 2, 2, 2};
    bool convBias = false;
    FeatureExtractorNorm featExtractNorm = FeatureExtractorNorm::Group;
    std::string featExtractActivation = "gelu";
    bool featProjLayerNorm = true;  // HF's feat_proj_layer_norm (always on in torchaudio/wav2vec 2.0)

    // Transformer encoder.
    int hiddenSize = 768;
    int numHiddenLayers = 12;
    int numAttentionHeads = 12;
    int intermediateSize = 3072;
    std::string hiddenAct = "gelu";
    bool doStableLayerNorm = false;  // true: pre-norm layers (large); false: post-norm (base)
    int numConvPosEmbeddings = 128;  // positional conv kernel
    int numConvPosEmbeddingGroups = 16;
    double layerNormEps = 1e-5;

    // Dropout probabilities, active only in train() mode (fine-tuning). HF's layerdrop is not
    // implemented: fine-tuning always runs every layer.
    double hiddenDropout = 0.1;
    double attentionDropout = 0.1;
    double activationDropout = 0.1;
    double featProjDropout = 0.1;

    // HF's preprocessor_config.json do_normalize: zero-mean unit-variance input waveform.
    bool doNormalize = false;

    std::string modelType = "hubert";  // "hubert", "wav2vec2", ... as config.json says

    // Samples -> frames through the conv stack (0 when the input is shorter than its receptive field).
    std::int64_t framesFor(std::int64_t samples) const;
    // Input samples one output frame spans (400 for the standard stack) and the hop (320).
    std::int64_t receptiveField() const;
    std::int64_t hopSamples() const;

    // Throws parley::Error naming the problem if the numbers cannot describe a model.
    void validate(const std::string& source) const;

    // The published shapes, for benchmarks and tests (weights are not included).
    static HubertConfig base();
    static HubertConfig large();
};

// Parses a Hugging Face config.json. Missing keys take HF's defaults for the model type; a key of
// the wrong type or an unsupported value (e.g. feat_extract_norm "batch") throws naming the file.
HubertConfig readHubertConfig(const std::string& configJsonPath);
// Reads do_normalize from preprocessor_config.json into config.doNormalize (false when absent).
void readPreprocessorConfig(const std::string& preprocessorJsonPath, HubertConfig& config);

}  // namespace parley::hubert
