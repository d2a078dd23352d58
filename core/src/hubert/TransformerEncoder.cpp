// Positional conv embedding and the transformer stack (HF: Wav2Vec2Encoder and
// Wav2Vec2EncoderStableLayerNorm; torchaudio: Transformer). Names are HF's.
#include <cmath>

#include "hubert/HubertLayers.h"

namespace parley::hubert {

WeightNormConv1dImpl::WeightNormConv1dImpl(int channels, int kernel, int groups) : kernel_(kernel), groups_(groups) {
    // Same initialisation as a fresh torch Conv1d followed by weight_norm (g = ||v||).
    auto v = torch::empty({channels, channels / groups, kernel});
    torch::nn::init::kaiming_uniform_(v, std::sqrt(5.0));
    weight_v = register_parameter("weight_v", v);
    weight_g = register_parameter("weight_g", v.detach().pow(2).sum(torch::IntArrayRef{0, 1}, true).sqrt());
    const double bound = 1.0 / std::sqrt(double(channels / groups) * kernel);
    bias = register_parameter("bias", torch::empty({channels}).uniform_(-bound, bound));
}

torch::Tensor WeightNormConv1dImpl::effectiveWeight() const {
    // torch._weight_norm(v, g, dim=2): norm over every axis except the kernel axis.
    return weight_v * (weight_g / weight_v.pow(2).sum(torch::IntArrayRef{0, 1}, true).sqrt());
}

torch::Tensor WeightNormConv1dImpl::forward(const torch::Tensor& x) {
    return torch::conv1d(x, effectiveWeight(), bias, /*stride=*/1, /*padding=*/kernel_ / 2, /*dilation=*/1, groups_);
}

PositionalConvEmbeddingImpl::PositionalConvEmbeddingImpl(const HubertConfig& config) {
    conv = register_module(
        "conv", WeightNormConv1d(config.hiddenSize, config.numConvPosEmbeddings, config.numConvPosEmbeddingGroups));
    evenKernel_ = config.numConvPosEmbeddings % 2 == 0;
}

torch::Tensor PositionalConvEmbeddingImpl::forward(const torch::Tensor& x) {
    auto y = conv->forward(x.transpose(1, 2));
    // Padding K/2 on both sides yields one extra frame for even K; drop it (HF's SamePad).
    if (evenKernel_) y = y.narrow(2, 0, y.size(2) - 1);
    return exactGelu(y).transpose(1, 2);
}

SelfAttentionImpl::SelfAttentionImpl(int embedDim, int numHeads, double dropout)
    : numHeads_(numHeads), headDim_(embedDim / numHeads), dropout_(dropout) {
    qProj = register_module("q_proj", Dense(embedDim, embedDim));
    kProj = register_module("k_proj", Dense(embedDim, embedDim));
    vProj = register_module("v_proj", Dense(embedDim, embedDim));
    outProj = register_module("out_proj", Dense(embedDim, embedDim));
}

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& keyPaddingMask) {
    const auto batch = x.size(0), length = x.size(1);
    auto heads = [&](const torch::Tensor& t) { return t.view({batch, length, numHeads_, headDim_}).transpose(1, 2); };
    const double scaling = 1.0 / std::sqrt(double(headDim_));
    auto q = heads(qProj->forward(x) * scaling);
    auto k = heads(kProj->forward(x));
    auto v = heads(vProj->forward(x));
    auto weights = torch::matmul(q, k.transpose(2, 3));  // [B, H, T, T]
    if (keyPaddingMask.defined())
        weights =
            weights.masked_fill(keyPaddingMask.view({batch, 1, 1, length}), -std::numeric_limits<float>::infinity());
    weights = torch::softmax(weights, -1);
    weights = torch::dropout(weights, dropout_, is_training());
    auto out = torch::matmul(weights, v).transpose(1, 2).reshape({batch, length, numHeads_ * headDim_});
    return outProj->forward(out);
}

FeedForwardImpl::FeedForwardImpl(const HubertConfig& config)
    : activationDropout_(config.activationDropout), activation_(activationByName(config.hiddenAct)) {
    intermediateDense = register_module("intermediate_dense", Dense(config.hiddenSize, config.intermediateSize));
    outputDense = register_module("output_dense", Dense(config.intermediateSize, config.hiddenSize));
    dropout = register_module("output_dropout", torch::nn::Dropout(config.hiddenDropout));
}

torch::Tensor FeedForwardImpl::forward(const torch::Tensor& x) {
    auto h = torch::dropout(activation_(intermediateDense->forward(x)), activationDropout_, is_training());
    return dropout->forward(outputDense->forward(h));
}

EncoderLayerImpl::EncoderLayerImpl(const HubertConfig& config) : preNorm_(config.doStableLayerNorm) {
    attention = register_module("attention",
                                SelfAttention(config.hiddenSize, config.numAttentionHeads, config.attentionDropout));
    dropout = register_module("dropout", torch::nn::Dropout(config.hiddenDropout));
    const auto norm = torch::nn::LayerNormOptions({config.hiddenSize}).eps(config.layerNormEps);
    layerNorm = register_module("layer_norm", torch::nn::LayerNorm(norm));
    feedForward = register_module("feed_forward", FeedForward(config));
    finalLayerNorm = register_module("final_layer_norm", torch::nn::LayerNorm(norm));
}

torch::Tensor EncoderLayerImpl::forward(const torch::Tensor& input, const torch::Tensor& keyPaddingMask) {
    if (preNorm_) {
        auto x = input + dropout->forward(attention->forward(layerNorm->forward(toFloat32(input)), keyPaddingMask));
        return x + feedForward->forward(finalLayerNorm->forward(toFloat32(x)));
    }
    auto x = layerNorm->forward(toFloat32(input) + dropout->forward(attention->forward(input, keyPaddingMask)));
    return finalLayerNorm->forward(toFloat32(x + feedForward->forward(x)));
}

TransformerEncoderImpl::TransformerEncoderImpl(const HubertConfig& config) : preNorm_(config.doStableLayerNorm) {
    posConvEmbed = register_module("pos_conv_embed", PositionalConvEmbedding(config));
    layerNorm = register_module(
        "layer_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({config.hiddenSize}).eps(config.layerNormEps)));
    dropout = register_module("dropout", torch::nn::Dropout(config.hiddenDropout));
    layers = register_module("layers", torch::nn::ModuleList());
    for (int i = 0; i < config.numHiddenLayers; ++i) layers->push_back(EncoderLayer(config));
}

std::vector<torch::Tensor> TransformerEncoderImpl::forward(const torch::Tensor& input, int maxLayers,
                                                           const torch::Tensor& keyPaddingMask) {
    auto x = input;
    if (keyPaddingMask.defined()) x = x.masked_fill(keyPaddingMask.unsqueeze(-1), 0.0);
    x = x + posConvEmbed->forward(x);
    if (!preNorm_) x = layerNorm->forward(toFloat32(x));  // post-norm models normalise before the stack
    x = dropout->forward(x);
    const int count = maxLayers > 0 ? std::min<int>(maxLayers, int(layers->size())) : int(layers->size());
    std::vector<torch::Tensor> outputs;
    outputs.reserve(count);
    for (int i = 0; i < count; ++i) {
        x = layers[i]->as<EncoderLayer>()->forward(x, keyPaddingMask);
        outputs.push_back(x);
    }
    return outputs;
}

torch::Tensor TransformerEncoderImpl::finalNorm(const torch::Tensor& lastLayerOutput) {
    return preNorm_ ? layerNorm->forward(toFloat32(lastLayerOutput)) : lastLayerOutput;
}

}  // namespace parley::hubert
