#include "parley/hubert/WeightNames.h"

#include <regex>
#include <utility>

namespace parley::hubert {
namespace {

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string replacePrefix(const std::string& s, const std::string& from, const std::string& to) {
    return startsWith(s, from) ? to + s.substr(from.size()) : s;
}

}  // namespace

std::string canonicalWeightName(const std::string& checkpointKey) {
    std::string key = checkpointKey;
    for (bool stripped = true; stripped;) {
        stripped = false;
        for (const char* prefix : {"module.", "hubert.", "wav2vec2.", "w2v_encoder.w2v_model.", "w2v_model."}) {
            if (startsWith(key, prefix)) {
                key = key.substr(std::string(prefix).size());
                stripped = true;
            }
        }
    }
    // torch.nn.utils.parametrizations.weight_norm (HF since transformers 4.3x).
    static const std::pair<std::string, std::string> kParam[] = {{".parametrizations.weight.original0", ".weight_g"},
                                                                 {".parametrizations.weight.original1", ".weight_v"}};
    for (const auto& [from, to] : kParam) {
        auto at = key.find(from);
        if (at != std::string::npos && at + from.size() == key.size()) key = key.substr(0, at) + to;
    }
    // torchaudio.
    key = replacePrefix(key, "encoder.feature_projection.", "feature_projection.");
    key = replacePrefix(key, "encoder.transformer.", "encoder.");
    // fairseq.
    key = replacePrefix(key, "post_extract_proj.", "feature_projection.projection.");
    if (key == "layer_norm.weight" || key == "layer_norm.bias") key = "feature_projection." + key;
    key = replacePrefix(key, "encoder.pos_conv.0.", "encoder.pos_conv_embed.conv.");
    static const std::regex kFairseqRules[] = {
        std::regex(R"(^feature_extractor\.conv_layers\.(\d+)\.0\.(weight|bias)$)"),
        std::regex(R"(^feature_extractor\.conv_layers\.(\d+)\.2\.(?:1\.)?(weight|bias)$)"),
        std::regex(R"(^encoder\.layers\.(\d+)\.self_attn\.(.*)$)"),
        std::regex(R"(^encoder\.layers\.(\d+)\.self_attn_layer_norm\.(.*)$)"),
        std::regex(R"(^encoder\.layers\.(\d+)\.fc1\.(.*)$)"),
        std::regex(R"(^encoder\.layers\.(\d+)\.fc2\.(.*)$)"),
    };
    static const char* kFairseqTargets[] = {
        "feature_extractor.conv_layers.$1.conv.$2",
        "feature_extractor.conv_layers.$1.layer_norm.$2",
        "encoder.layers.$1.attention.$2",
        "encoder.layers.$1.layer_norm.$2",
        "encoder.layers.$1.feed_forward.intermediate_dense.$2",
        "encoder.layers.$1.feed_forward.output_dense.$2",
    };
    for (std::size_t i = 0; i < std::size(kFairseqRules); ++i) {
        if (std::regex_match(key, kFairseqRules[i]))
            return std::regex_replace(key, kFairseqRules[i], kFairseqTargets[i]);
    }
    return key;
}

}  // namespace parley::hubert
