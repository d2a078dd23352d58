// The conv feature extractor and the feature projection (HF: Wav2Vec2FeatureEncoder,
// Wav2Vec2FeatureProjection). Submodule names are HF's so state dict keys map one to one.
#include <cmath>

#include "hubert/HubertLayers.h"
#include "parley/base/Error.h"

namespace parley::hubert {

torch::Tensor exactGelu(const torch::Tensor& x) {
    if (torch::GradMode::is_enabled() && x.requires_grad()) return 0.5 * x * (1.0 + torch::erf(x * M_SQRT1_2));
    return torch::gelu(x);
}

Activation activationByName(const std::string& name) {
    if (name == "gelu") return [](const torch::Tensor& x) { return exactGelu(x); };
    if (name == "gelu_new" || name == "gelu_pytorch_tanh" || name == "gelu_fast")
        return [](const torch::Tensor& x) {
            if (torch::GradMode::is_enabled() && x.requires_grad())  // see exactGelu
                return 0.5 * x * (1.0 + torch::tanh(std::sqrt(2.0 / M_PI) * (x + 0.044715 * x.pow(3))));
            return torch::gelu(x, "tanh");
        };
    if (name == "relu") return [](const torch::Tensor& x) { return torch::relu(x); };
    if (name == "silu" || name == "swish") return [](const torch::Tensor& x) { return torch::silu(x); };
    throw Error("unsupported activation '" + name + "' (supported: gelu, gelu_new, relu, silu)");
}

ConvLayerImpl::ConvLayerImpl(int inChannels, int outChannels, int kernel, int stride, bool bias, Norm norm,
                             const std::string& activation)
    : norm_(norm), activation_(activationByName(activation)) {
    conv = register_module(
        "conv", torch::nn::Conv1d(torch::nn::Conv1dOptions(inChannels, outChannels, kernel).stride(stride).bias(bias)));
    // HF calls both norms "layer_norm"; defaults (eps 1e-5, affine) as in HF and torchaudio.
    if (norm == Norm::Group)
        groupNorm =
            register_module("layer_norm", torch::nn::GroupNorm(torch::nn::GroupNormOptions(outChannels, outChannels)));
    else if (norm == Norm::Layer)
        layerNorm = register_module("layer_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({outChannels})));
}

torch::Tensor ConvLayerImpl::forward(const torch::Tensor& input) {
    TORCH_CHECK(input.dim() == 3, "conv layer expects [batch, channels, time], got ", input.sizes());
    const auto& weight = conv->weight;  // [C_out, C_in, K]
    const int64_t kernel = weight.size(2), stride = (*conv->options.stride())[0], length = input.size(2);
    TORCH_CHECK(length >= kernel, "input of ", length, " steps is shorter than the conv kernel (", kernel, ")");
    if (weight.size(1) != 1) {
        auto y = conv->forward(input);
        if (norm_ == Norm::Group) y = groupNorm->forward(toFloat32(y));
        else if (norm_ == Norm::Layer) y = layerNorm->forward(toFloat32(y).transpose(1, 2)).transpose(1, 2);
        return activation_(y);
    }
    // One input channel: frame t's window is the K contiguous samples from t*stride.
    const int64_t frames = (length - kernel) / stride + 1, outChannels = weight.size(0);
    const auto taps = weight.view({outChannels, kernel}).t();  // [K, C_out]
    auto x = input.contiguous();
    std::vector<torch::Tensor> outputs;
    for (int64_t b = 0; b < x.size(0); ++b) {
        // BLAS cannot take overlapping rows: this small copy is the whole im2col.
        auto windows = x[b][0].as_strided({frames, kernel}, {stride, 1}).contiguous();
        outputs.push_back(conv->bias.defined() ? torch::addmm(conv->bias, windows, taps) : torch::mm(windows, taps));
    }
    auto y = torch::stack(outputs);  // [B, T', C_out], time-major
    if (norm_ == Norm::Group) {
        // One group per channel: each channel normalised over time (GroupNorm(C, C) on [B, C, T]).
        y = toFloat32(y);
        auto var = y.var(1, /*unbiased=*/false, /*keepdim=*/true);
        auto mean = y.mean(1, true);
        y = (y - mean) * torch::rsqrt(var + groupNorm->options.eps()) * groupNorm->weight + groupNorm->bias;
    } else if (norm_ == Norm::Layer) {
        y = layerNorm->forward(toFloat32(y));
    }
    return activation_(y).transpose(1, 2);
}

ConvFeatureExtractorImpl::ConvFeatureExtractorImpl(const HubertConfig& config) {
    convLayers = register_module("conv_layers", torch::nn::ModuleList());
    int in = 1;
    for (std::size_t i = 0; i < config.convDim.size(); ++i) {
        ConvLayerImpl::Norm norm = ConvLayerImpl::Norm::None;
        if (config.featExtractNorm == FeatureExtractorNorm::Layer) norm = ConvLayerImpl::Norm::Layer;
        else if (i == 0) norm = ConvLayerImpl::Norm::Group;
        convLayers->push_back(ConvLayer(in, config.convDim[i], config.convKernel[i], config.convStride[i],
                                        config.convBias, norm, config.featExtractActivation));
        in = config.convDim[i];
    }
}

torch::Tensor ConvFeatureExtractorImpl::forward(const torch::Tensor& wave) {
    TORCH_CHECK(wave.dim() == 2, "HuBERT expects a [batch, samples] waveform, got ", wave.sizes());
    auto x = wave.unsqueeze(1);
    for (const auto& layer : *convLayers) x = layer->as<ConvLayer>()->forward(x);
    return x.transpose(1, 2).contiguous();  // [B, T, C] for the projection
}

FeatureProjectionImpl::FeatureProjectionImpl(const HubertConfig& config) {
    if (config.featProjLayerNorm)
        layerNorm = register_module(
            "layer_norm",
            torch::nn::LayerNorm(torch::nn::LayerNormOptions({config.convDim.back()}).eps(config.layerNormEps)));
    projection = register_module("projection", Dense(config.convDim.back(), config.hiddenSize));
    dropout = register_module("dropout", torch::nn::Dropout(config.featProjDropout));
}

torch::Tensor FeatureProjectionImpl::forward(const torch::Tensor& input) {
    auto x = layerNorm ? layerNorm->forward(toFloat32(input)) : input;
    return dropout->forward(projection->forward(x));
}

}  // namespace parley::hubert
