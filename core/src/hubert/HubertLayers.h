#pragma once
// INTERNAL HEADER (includes torch): the building blocks of HubertModel. Only core/src/* and
// tests/hubert include it; the GUI and the CLI use the torch-free FeatureExtractor.h.
//
// Parameter names follow Hugging Face's HubertModel / Wav2Vec2Model state dict without prefix
// (feature_extractor.conv_layers.0.conv.weight, encoder.layers.3.attention.q_proj.bias, ...), so a
// checkpoint maps onto named_parameters() one to one.
#include <torch/torch.h>

#include <functional>
#include <string>

#include "hubert/Dense.h"
#include "parley/hubert/HubertConfig.h"

namespace parley::hubert {

using Activation = std::function<torch::Tensor(const torch::Tensor&)>;

// Norms run in fp32: under bf16 autocast their inputs arrive as bf16 and libtorch 1.13's CPU
// group/layer norm kernels reject mixed bf16 input with fp32 weights. fp32/fp64 pass unchanged.
inline torch::Tensor toFloat32(const torch::Tensor& x) {
    const auto t = x.scalar_type();
    return t == torch::kBFloat16 || t == torch::kHalf ? x.to(torch::kFloat32) : x;
}
// Exact (erf) GELU. With autograd recording it is built from elementary ops: the fused fp32 CPU
// gelu backward of Debian's libtorch 1.13 (oneDNN path) returns wrong gradients (checked against a
// float64 run), which would silently break fine-tuning. Without grad it is torch::gelu.
torch::Tensor exactGelu(const torch::Tensor& x);

// "gelu", "gelu_new"/"gelu_pytorch_tanh" (tanh form), "relu", "silu"/"swish"; throws otherwise.
Activation activationByName(const std::string& name);

// One conv of the feature extractor: conv1d, optional norm, activation, channel-major like
// torch: [B, C_in, S] -> [B, C, S']. The first layer (one input channel, K raw samples per
// frame) is one GEMM on the unfolded samples instead, returned as a channel-major view of a
// time-major result; torch's conv1d is slow for that shape, and fast for the 512-channel rest.
class ConvLayerImpl : public torch::nn::Module {
public:
    enum class Norm { None, Group, Layer };
    ConvLayerImpl(int inChannels, int outChannels, int kernel, int stride, bool bias, Norm norm,
                  const std::string& activation);
    torch::Tensor forward(const torch::Tensor& x);

private:
    Norm norm_;
    torch::nn::Conv1d conv{nullptr};
    torch::nn::GroupNorm groupNorm{nullptr};
    torch::nn::LayerNorm layerNorm{nullptr};
    Activation activation_;
};
TORCH_MODULE(ConvLayer);

// The 7-layer (by default) conv stack: [B, S] -> [B, T, convDim.back()].
class ConvFeatureExtractorImpl : public torch::nn::Module {
public:
    explicit ConvFeatureExtractorImpl(const HubertConfig& config);
    torch::Tensor forward(const torch::Tensor& wave);

private:
    torch::nn::ModuleList convLayers;
};
TORCH_MODULE(ConvFeatureExtractor);

// LayerNorm (optional) + Linear (+ dropout): conv channels -> hidden size.
class FeatureProjectionImpl : public torch::nn::Module {
public:
    explicit FeatureProjectionImpl(const HubertConfig& config);
    torch::Tensor forward(const torch::Tensor& x);

private:
    torch::nn::LayerNorm layerNorm{nullptr};
    Dense projection{nullptr};
    torch::nn::Dropout dropout{nullptr};
};
TORCH_MODULE(FeatureProjection);

// Conv1d whose weight is weight-normalised: weight = g * v / ||v||, the norm taken over everything
// but the kernel axis (PyTorch's weight_norm with dim=2). g and v are the trainable parameters, so
// fine-tuning keeps the reparametrisation, as the checkpoints store it.
class WeightNormConv1dImpl : public torch::nn::Module {
public:
    WeightNormConv1dImpl(int channels, int kernel, int groups);
    torch::Tensor forward(const torch::Tensor& x);  // [B, C, T] -> [B, C, T + 1 - K % 2]
    torch::Tensor effectiveWeight() const;

    torch::Tensor weight_g;  // [1, 1, K]
    torch::Tensor weight_v;  // [C, C / groups, K]
    torch::Tensor bias;      // [C]

private:
    int kernel_;
    int groups_;
};
TORCH_MODULE(WeightNormConv1d);

// The convolutional positional embedding: same-padded weight-normed conv, the extra last frame of
// an even kernel removed, GELU. [B, T, C] -> [B, T, C] (added to its input by the encoder).
class PositionalConvEmbeddingImpl : public torch::nn::Module {
public:
    explicit PositionalConvEmbeddingImpl(const HubertConfig& config);
    torch::Tensor forward(const torch::Tensor& x);

private:
    WeightNormConv1d conv{nullptr};
    bool evenKernel_ = false;
};
TORCH_MODULE(PositionalConvEmbedding);

// Multi-head self-attention (q/k/v/out projections with bias), scaled dot product.
class SelfAttentionImpl : public torch::nn::Module {
public:
    SelfAttentionImpl(int embedDim, int numHeads, double dropout);
    // x [B, T, C]; keyPaddingMask [B, T] bool (true = padded frame) or undefined.
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& keyPaddingMask = {});

private:
    int numHeads_;
    int headDim_;
    double dropout_;
    Dense qProj{nullptr}, kProj{nullptr}, vProj{nullptr}, outProj{nullptr};
};
TORCH_MODULE(SelfAttention);

// Linear -> activation -> dropout -> Linear -> dropout.
class FeedForwardImpl : public torch::nn::Module {
public:
    explicit FeedForwardImpl(const HubertConfig& config);
    torch::Tensor forward(const torch::Tensor& x);

private:
    Dense intermediateDense{nullptr};
    Dense outputDense{nullptr};
    torch::nn::Dropout dropout{nullptr};
    double activationDropout_;
    Activation activation_;
};
TORCH_MODULE(FeedForward);

// One transformer layer; post-norm (base: norm after the attention residual and after the FFN
// residual) or pre-norm (large / do_stable_layer_norm: norm before attention and before the FFN).
class EncoderLayerImpl : public torch::nn::Module {
public:
    explicit EncoderLayerImpl(const HubertConfig& config);
    torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& keyPaddingMask = {});

private:
    bool preNorm_;
    SelfAttention attention{nullptr};
    torch::nn::Dropout dropout{nullptr};
    torch::nn::LayerNorm layerNorm{nullptr};
    FeedForward feedForward{nullptr};
    torch::nn::LayerNorm finalLayerNorm{nullptr};
};
TORCH_MODULE(EncoderLayer);

// Positional embedding, the encoder's layer norm (before the layers for post-norm models, after
// them for pre-norm ones) and the layer stack.
class TransformerEncoderImpl : public torch::nn::Module {
public:
    explicit TransformerEncoderImpl(const HubertConfig& config);
    // [B, T, C] -> one [B, T, C] per layer, up to maxLayers (all when <= 0). As torchaudio's
    // extract_features: a pre-norm model's outputs do NOT get the final layer norm.
    std::vector<torch::Tensor> forward(const torch::Tensor& x, int maxLayers = 0,
                                       const torch::Tensor& keyPaddingMask = {});
    // The layer norm a pre-norm model applies after its last layer (HF's last_hidden_state).
    torch::Tensor finalNorm(const torch::Tensor& lastLayerOutput);
    int numLayers() const { return static_cast<int>(layers->size()); }

private:
    bool preNorm_;
    PositionalConvEmbedding posConvEmbed{nullptr};
    torch::nn::LayerNorm layerNorm{nullptr};
    torch::nn::Dropout dropout{nullptr};
    torch::nn::ModuleList layers;
};
TORCH_MODULE(TransformerEncoder);

}  // namespace parley::hubert
