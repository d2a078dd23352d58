// loadHubert: finds the files of a checkpoint, reads its architecture (config.json, or the tensor
// shapes of a bare state dict), and copies every tensor into a HubertModel by name and shape.
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "TorchCheckpoint.h"
#include "hubert/HubertModel.h"
#include "parley/base/Error.h"
#include "parley/hubert/SafeTensors.h"
#include "parley/hubert/WeightNames.h"

namespace fs = std::filesystem;

namespace parley::hubert {
namespace {

// One checkpoint tensor, read on demand (real checkpoints are 1.2 GB; read each once).
struct SourceTensor {
    std::string key;  // as the file names it
    std::vector<int64_t> shape;
    std::function<torch::Tensor()> read;  // float32, contiguous
};
using TensorIndex = std::map<std::string, SourceTensor>;  // canonical name -> tensor

std::string shapeText(const std::vector<int64_t>& shape) {
    std::ostringstream s;
    s << '[';
    for (std::size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
    s << ']';
    return s.str();
}

void addTensor(TensorIndex& index, SourceTensor tensor) {
    auto name = canonicalWeightName(tensor.key);
    index.emplace(std::move(name), std::move(tensor));  // first one wins on duplicates
}

TensorIndex indexSafeTensors(const std::string& file) {
    auto reader = std::make_shared<SafeTensorsFile>(file);
    TensorIndex index;
    for (const auto& [name, info] : reader->tensors()) {
        addTensor(index, {name, info.shape, [reader, name = name, shape = info.shape] {
                              auto values = reader->readFloat(name);
                              return torch::from_blob(values.data(), shape, torch::kFloat32).clone();
                          }});
    }
    return index;
}

// torch.save() output holding a dict of tensors (see TorchCheckpoint.h).
TensorIndex indexTorchStateDict(const std::string& file) {
    TensorIndex index;
    for (auto& [key, tensor] : readTorchStateDict(file)) {
        std::vector<int64_t> shape(tensor.sizes().begin(), tensor.sizes().end());
        addTensor(index, {key, shape, [tensor = tensor] { return tensor.to(torch::kFloat32).contiguous(); }});
    }
    return index;
}

int countIndexed(const TensorIndex& index, const std::regex& pattern) {
    std::set<int> seen;
    std::smatch m;
    for (const auto& entry : index)
        if (std::regex_match(entry.first, m, pattern)) seen.insert(std::stoi(m[1].str()));
    return seen.empty() ? 0 : *seen.rbegin() + 1;
}

const SourceTensor& need(const TensorIndex& index, const std::string& name, const std::string& file) {
    auto it = index.find(name);
    if (it == index.end()) throw Error(file, "missing tensor '" + name + "'");
    return it->second;
}

// A bare state dict has no config.json: read the architecture off the shapes. Strides and head
// count are not stored; the standard HuBERT / wav2vec 2.0 values are assumed (5,2,2,2,2,2,2 and
// 64-channel heads), and pre-norm is assumed exactly when the extractor uses layer norm (true of
// every published base / large checkpoint). A config.json beside the file overrides all of this.
HubertConfig inferConfig(const TensorIndex& index, const std::string& file) {
    HubertConfig c;
    const int convLayers = countIndexed(index, std::regex(R"(^feature_extractor\.conv_layers\.(\d+)\.conv\.weight$)"));
    if (convLayers == 0) throw Error(file, "missing tensor 'feature_extractor.conv_layers.0.conv.weight'");
    c.convDim.clear();
    c.convKernel.clear();
    for (int i = 0; i < convLayers; ++i) {
        const auto& w = need(index, "feature_extractor.conv_layers." + std::to_string(i) + ".conv.weight", file);
        c.convDim.push_back(int(w.shape.at(0)));
        c.convKernel.push_back(int(w.shape.at(2)));
    }
    if (c.convKernel != std::vector<int>{10, 3, 3, 3, 3, 2, 2})
        throw Error(file, "non-standard conv feature extractor: put the model's config.json beside the file");
    c.convStride = {5, 2, 2, 2, 2, 2, 2};
    c.convBias = index.count("feature_extractor.conv_layers.0.conv.bias") != 0;
    c.featExtractNorm = index.count("feature_extractor.conv_layers.1.layer_norm.weight") ? FeatureExtractorNorm::Layer
                                                                                         : FeatureExtractorNorm::Group;
    c.featProjLayerNorm = index.count("feature_projection.layer_norm.weight") != 0;
    c.hiddenSize = int(need(index, "feature_projection.projection.weight", file).shape.at(0));
    c.numHiddenLayers = countIndexed(index, std::regex(R"(^encoder\.layers\.(\d+)\.attention\.q_proj\.weight$)"));
    c.numAttentionHeads = std::max(1, c.hiddenSize / 64);
    c.intermediateSize = int(need(index, "encoder.layers.0.feed_forward.intermediate_dense.weight", file).shape.at(0));
    const auto& v = need(index, "encoder.pos_conv_embed.conv.weight_v", file);
    c.numConvPosEmbeddings = int(v.shape.at(2));
    c.numConvPosEmbeddingGroups = int(c.hiddenSize / std::max<int64_t>(1, v.shape.at(1)));
    c.doStableLayerNorm = c.featExtractNorm == FeatureExtractorNorm::Layer;
    c.doNormalize = false;  // only a preprocessor_config.json beside the file turns it on
    c.modelType = "inferred";
    c.validate(file);
    return c;
}

void copyWeights(HubertModel& model, const TensorIndex& index, const std::string& file, const HubertConfig& config) {
    // More layers in the file than config.json describes means the two do not belong together.
    const int fileLayers = countIndexed(index, std::regex(R"(^encoder\.layers\.(\d+)\..*$)"));
    if (fileLayers > config.numHiddenLayers)
        throw Error(file, "holds " + std::to_string(fileLayers) + " transformer layers but config.json says " +
                              std::to_string(config.numHiddenLayers));
    torch::NoGradGuard noGrad;
    for (auto& item : model->named_parameters()) {
        const auto& name = item.key();
        auto& param = item.value();
        auto it = index.find(name);
        std::vector<int64_t> expected(param.sizes().begin(), param.sizes().end());
        if (it == index.end())
            throw Error(file, "missing tensor '" + name + "' (expected shape " + shapeText(expected) + ")");
        if (it->second.shape != expected)
            throw Error(file, "tensor '" + it->second.key + "' has shape " + shapeText(it->second.shape) +
                                  " but the configuration needs " + shapeText(expected));
        param.copy_(it->second.read());
    }
}

bool hasExtension(const fs::path& p, std::initializer_list<const char*> extensions) {
    for (const char* e : extensions)
        if (p.extension() == e) return true;
    return false;
}

}  // namespace

LoadedHubert loadHubert(const std::string& path) {
    const fs::path given(path);
    if (!fs::exists(given)) throw Error(path, "no such file or folder");
    fs::path folder = fs::is_directory(given) ? given : given.parent_path();
    fs::path weights = given;
    if (fs::is_directory(given)) {
        weights.clear();
        for (const char* candidate : {"model.safetensors", "pytorch_model.bin", "model.pt", "model.pth"})
            if (fs::exists(given / candidate)) {
                weights = given / candidate;
                break;
            }
        if (weights.empty())
            throw Error(path,
                        "no model.safetensors in this folder (download model.safetensors and config.json "
                        "from the model's Hugging Face page into it)");
    }
    const bool safetensors = hasExtension(weights, {".safetensors"});
    const TensorIndex index = safetensors ? indexSafeTensors(weights.string()) : indexTorchStateDict(weights.string());

    LoadedHubert loaded;
    loaded.weightsFile = weights.string();
    const fs::path configPath = folder / "config.json";
    if (fs::exists(configPath)) {
        loaded.config = readHubertConfig(configPath.string());
    } else if (safetensors) {
        throw Error(configPath.string(), "missing: a safetensors checkpoint needs its config.json beside it");
    } else {
        loaded.config = inferConfig(index, weights.string());
    }
    const fs::path preprocessor = folder / "preprocessor_config.json";
    if (fs::exists(preprocessor)) readPreprocessorConfig(preprocessor.string(), loaded.config);
    loaded.doNormalize = loaded.config.doNormalize;

    loaded.module = HubertModel(loaded.config);
    copyWeights(loaded.module, index, weights.string(), loaded.config);
    loaded.module->eval();
    return loaded;
}

}  // namespace parley::hubert
