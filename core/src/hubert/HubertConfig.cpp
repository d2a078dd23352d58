// config.json -> HubertConfig. Defaults are Hugging Face's (HubertConfig / Wav2Vec2Config), so a
// config that omits a key means what it means to transformers.
#include "parley/hubert/HubertConfig.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "parley/base/Error.h"

namespace parley::hubert {
namespace {

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path, "cannot open");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, std::string("not valid JSON: ") + e.what());
    }
}

template <typename T>
void take(const nlohmann::json& j, const char* key, T& into, const std::string& path) {
    if (!j.contains(key) || j[key].is_null()) return;
    try {
        into = j[key].get<T>();
    } catch (const nlohmann::json::exception&) {
        throw Error(path, std::string("'") + key + "' has the wrong type (" + j[key].dump() + ")");
    }
}

}  // namespace

std::int64_t HubertConfig::framesFor(std::int64_t samples) const {
    std::int64_t n = samples;
    for (std::size_t i = 0; i < convKernel.size(); ++i) {
        if (n < convKernel[i]) return 0;
        n = (n - convKernel[i]) / convStride[i] + 1;
    }
    return n;
}

std::int64_t HubertConfig::hopSamples() const {
    std::int64_t hop = 1;
    for (int s : convStride) hop *= s;
    return hop;
}

std::int64_t HubertConfig::receptiveField() const {
    std::int64_t field = 1, jump = 1;
    for (std::size_t i = 0; i < convKernel.size(); ++i) {
        field += (convKernel[i] - 1) * jump;
        jump *= convStride[i];
    }
    return field;
}

void HubertConfig::validate(const std::string& source) const {
    auto fail = [&](const std::string& what) { throw Error(source, "unusable model configuration: " + what); };
    if (convDim.empty()) fail("conv_dim is empty");
    if (convDim.size() != convKernel.size() || convDim.size() != convStride.size())
        fail("conv_dim, conv_kernel and conv_stride differ in length");
    for (std::size_t i = 0; i < convDim.size(); ++i)
        if (convDim[i] <= 0 || convKernel[i] <= 0 || convStride[i] <= 0) fail("conv sizes must be positive");
    if (hiddenSize <= 0 || numHiddenLayers <= 0 || numAttentionHeads <= 0 || intermediateSize <= 0)
        fail("hidden_size, num_hidden_layers, num_attention_heads and intermediate_size must be positive");
    if (hiddenSize % numAttentionHeads != 0)
        fail("hidden_size " + std::to_string(hiddenSize) + " is not divisible by num_attention_heads " +
             std::to_string(numAttentionHeads));
    if (numConvPosEmbeddings <= 0 || numConvPosEmbeddingGroups <= 0 || hiddenSize % numConvPosEmbeddingGroups != 0)
        fail("num_conv_pos_embedding_groups must divide hidden_size");
    if (layerNormEps <= 0) fail("layer_norm_eps must be positive");
}

HubertConfig HubertConfig::base() { return HubertConfig{}; }

HubertConfig HubertConfig::large() {
    HubertConfig c;
    c.featExtractNorm = FeatureExtractorNorm::Layer;
    c.convBias = true;
    c.hiddenSize = 1024;
    c.numHiddenLayers = 24;
    c.numAttentionHeads = 16;
    c.intermediateSize = 4096;
    c.doStableLayerNorm = true;
    c.doNormalize = true;
    return c;
}

HubertConfig readHubertConfig(const std::string& path) {
    const auto j = readJson(path);
    if (!j.is_object()) throw Error(path, "config.json is not a JSON object");
    HubertConfig c;
    take(j, "model_type", c.modelType, path);
    take(j, "conv_dim", c.convDim, path);
    take(j, "conv_kernel", c.convKernel, path);
    take(j, "conv_stride", c.convStride, path);
    take(j, "conv_bias", c.convBias, path);
    std::string norm = "group";
    take(j, "feat_extract_norm", norm, path);
    if (norm == "group") c.featExtractNorm = FeatureExtractorNorm::Group;
    else if (norm == "layer") c.featExtractNorm = FeatureExtractorNorm::Layer;
    else throw Error(path, "unsupported feat_extract_norm '" + norm + "' (expected \"group\" or \"layer\")");
    take(j, "feat_extract_activation", c.featExtractActivation, path);
    take(j, "feat_proj_layer_norm", c.featProjLayerNorm, path);
    take(j, "hidden_size", c.hiddenSize, path);
    take(j, "num_hidden_layers", c.numHiddenLayers, path);
    take(j, "num_attention_heads", c.numAttentionHeads, path);
    take(j, "intermediate_size", c.intermediateSize, path);
    take(j, "hidden_act", c.hiddenAct, path);
    take(j, "do_stable_layer_norm", c.doStableLayerNorm, path);
    take(j, "num_conv_pos_embeddings", c.numConvPosEmbeddings, path);
    take(j, "num_conv_pos_embedding_groups", c.numConvPosEmbeddingGroups, path);
    take(j, "layer_norm_eps", c.layerNormEps, path);
    take(j, "hidden_dropout", c.hiddenDropout, path);
    take(j, "attention_dropout", c.attentionDropout, path);
    take(j, "activation_dropout", c.activationDropout, path);
    take(j, "feat_proj_dropout", c.featProjDropout, path);
    // Architectures this encoder does not implement must not load silently with wrong numbers.
    bool adapter = false;
    take(j, "add_adapter", adapter, path);
    if (adapter) throw Error(path, "add_adapter models (wav2vec2 with an adapter) are not supported");
    std::string posType;
    take(j, "position_embeddings_type", posType, path);
    if (!posType.empty()) throw Error(path, "position_embeddings_type '" + posType + "' (conformer) is not supported");
    c.validate(path);
    return c;
}

void readPreprocessorConfig(const std::string& path, HubertConfig& config) {
    const auto j = readJson(path);
    if (!j.is_object()) throw Error(path, "preprocessor_config.json is not a JSON object");
    config.doNormalize = false;
    take(j, "do_normalize", config.doNormalize, path);
    int rate = 16000;
    take(j, "sampling_rate", rate, path);
    if (rate != 16000) throw Error(path, "sampling_rate " + std::to_string(rate) + " is not 16000");
}

}  // namespace parley::hubert
