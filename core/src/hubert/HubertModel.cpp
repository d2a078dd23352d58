#include "hubert/HubertModel.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "parley/base/Error.h"
#include "parley/base/HeapTuning.h"

namespace parley::hubert {

HubertModelImpl::HubertModelImpl(const HubertConfig& config) : config_(config) {
    config_.validate("HuBERT configuration");
    featureExtractor = register_module("feature_extractor", ConvFeatureExtractor(config_));
    featureProjection = register_module("feature_projection", FeatureProjection(config_));
    encoder = register_module("encoder", TransformerEncoder(config_));
}

torch::Tensor HubertModelImpl::convFeatures(const torch::Tensor& wave) { return featureExtractor->forward(wave); }

std::vector<torch::Tensor> HubertModelImpl::forward(const torch::Tensor& wave, int maxLayers,
                                                    const torch::Tensor& sampleLengths) {
    TORCH_CHECK(wave.dim() == 2, "HuBERT expects a [batch, samples] waveform, got ", wave.sizes());
    TORCH_CHECK(config_.framesFor(wave.size(1)) > 0, "HuBERT needs at least ", config_.receptiveField(),
                " samples (one frame), got ", wave.size(1));
    auto features = featureProjection->forward(featureExtractor->forward(wave));
    torch::Tensor padding;
    if (sampleLengths.defined()) {
        auto lengths = sampleLengths.to(torch::kLong).cpu();
        auto frames = torch::empty_like(lengths);
        for (int64_t b = 0; b < lengths.size(0); ++b) frames[b] = config_.framesFor(lengths[b].item<int64_t>());
        padding = torch::arange(features.size(1), torch::kLong).unsqueeze(0) >= frames.unsqueeze(1);
        padding = padding.to(features.device());
    }
    return encoder->forward(features, maxLayers, padding);
}

torch::Tensor HubertModelImpl::finalNorm(const torch::Tensor& lastLayerOutput) {
    return encoder->finalNorm(lastLayerOutput);
}

void HubertModelImpl::setTrainable(bool trainable) {
    for (auto& p : parameters()) p.set_requires_grad(trainable);
}

torch::Tensor normalizeWaveform(const torch::Tensor& wave) {
    // HF: (x - mean) / sqrt(var + 1e-7), population variance.
    auto mean = wave.mean(-1, true);
    auto var = wave.var(-1, /*unbiased=*/false, /*keepdim=*/true);
    return (wave - mean) / torch::sqrt(var + 1e-7);
}

int resolveLayer(int layer, int numLayers) {
    const int resolved = layer < 0 ? numLayers + 1 + layer : layer;
    if (layer == 0 || resolved < 1 || resolved > numLayers)
        throw Error("layer " + std::to_string(layer) + " is out of range: the model has " + std::to_string(numLayers) +
                    " transformer layers (use 1.." + std::to_string(numLayers) + ", or -1 for the last)");
    return resolved;
}

void configureTorchThreads() {
    static std::once_flag once;
    std::call_once(once, [] {
        keepTensorBlocksOnHeap();
        int threads = int(std::thread::hardware_concurrency());
        if (const char* env = std::getenv("PARLEY_THREADS")) threads = std::max(1, std::atoi(env));
        if (threads > 0) torch::set_num_threads(threads);
    });
}

}  // namespace parley::hubert
