// A checkpoint that does not fit must fail loudly, naming the tensor and the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "HubertFixtures.h"
#include "ScratchDir.h"
#include "hubert/HubertModel.h"
#include "parley/base/Error.h"
#include "parley/hubert/SafeTensors.h"
#include "parley/hubert/WeightNames.h"
#include "parley/hubert/WeightsLocation.h"

using namespace parley::hubert;
using parley::test::hubertData;
using parley::test::ScratchDir;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

std::string loadError(const std::string& path) {
    try {
        loadHubert(path);
    } catch (const parley::Error& e) {
        return e.what();
    }
    return "no error";
}

// Copies the base_like fixture into `dir`, passing every tensor through `edit` (return false to drop).
void copyFixture(const ScratchDir& dir, const std::function<bool(SafeTensorToWrite&)>& edit) {
    fs::copy_file(hubertData("base_like/config.json"), dir.file("config.json"));
    SafeTensorsFile source(hubertData("base_like/model.safetensors"));
    std::vector<SafeTensorToWrite> tensors;
    for (const auto& [name, info] : source.tensors()) {
        SafeTensorToWrite t{name, info.shape, source.readFloat(name)};
        if (edit(t)) tensors.push_back(std::move(t));
    }
    writeSafeTensors(dir.file("model.safetensors"), tensors);
}

TEST(HubertLoader, MissingTensorIsNamedWithTheFile) {
    ScratchDir dir("hubert");
    copyFixture(dir, [](SafeTensorToWrite& t) { return t.name != "encoder.layers.1.attention.k_proj.weight"; });
    const auto error = loadError(dir.path().string());
    EXPECT_THAT(error, HasSubstr("missing tensor 'encoder.layers.1.attention.k_proj.weight'"));
    EXPECT_THAT(error, HasSubstr(dir.file("model.safetensors")));
    EXPECT_THAT(error, HasSubstr("[32, 32]"));
}

TEST(HubertLoader, MisShapedTensorIsNamedWithBothShapes) {
    ScratchDir dir("hubert");
    copyFixture(dir, [](SafeTensorToWrite& t) {
        if (t.name == "encoder.layers.0.feed_forward.intermediate_dense.weight") {
            t.shape = {32, 64};  // transposed
        }
        return true;
    });
    const auto error = loadError(dir.path().string());
    EXPECT_THAT(error, HasSubstr("'encoder.layers.0.feed_forward.intermediate_dense.weight' has shape [32, 64]"));
    EXPECT_THAT(error, HasSubstr("needs [64, 32]"));
    EXPECT_THAT(error, HasSubstr("model.safetensors"));
}

void replaceInFile(const std::string& path, const std::string& from, const std::string& to) {
    auto text = parley::test::readBytes(path);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    parley::test::writeBytes(path, text);
}

TEST(HubertLoader, ConfigThatDisagreesWithTheWeightsFails) {
    ScratchDir dir("hubert");
    copyFixture(dir, [](SafeTensorToWrite&) { return true; });
    replaceInFile(dir.file("config.json"), "\"num_hidden_layers\": 3", "\"num_hidden_layers\": 2");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("holds 3 transformer layers but config.json says 2"));
    replaceInFile(dir.file("config.json"), "\"num_hidden_layers\": 2", "\"num_hidden_layers\": 4");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("missing tensor 'encoder.layers.3."));
    replaceInFile(dir.file("config.json"), "\"num_hidden_layers\": 4", "\"num_hidden_layers\": 3");
    replaceInFile(dir.file("config.json"), "\"feat_extract_norm\": \"group\"", "\"feat_extract_norm\": \"batch\"");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("unsupported feat_extract_norm 'batch'"));
    replaceInFile(dir.file("config.json"), "\"feat_extract_norm\": \"batch\"", "\"feat_extract_norm\": \"layer\"");
    EXPECT_THAT(loadError(dir.path().string()),
                HasSubstr("missing tensor 'feature_extractor.conv_layers.1.layer_norm"));
    replaceInFile(dir.file("config.json"), "\"feat_extract_norm\": \"layer\"", "\"feat_extract_norm\": \"group\"");
    replaceInFile(dir.file("config.json"), "\"num_attention_heads\": 4", "\"num_attention_heads\": 5");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("not divisible by num_attention_heads 5"));
    replaceInFile(dir.file("config.json"), "\"num_attention_heads\": 5", "\"num_attention_heads\": \"four\"");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("'num_attention_heads' has the wrong type"));
}

TEST(HubertLoader, MissingFilesSayWhatIsNeeded) {
    ScratchDir dir("hubert");
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("no model.safetensors in this folder"));
    EXPECT_THAT(loadError(dir.file("nothing-here")), HasSubstr("no such file or folder"));
    fs::copy_file(hubertData("base_like/model.safetensors"), dir.file("model.safetensors"));
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("config.json: missing"));
    parley::test::writeBytes(dir.file("junk.pt"), "this is not a torch file");
    const auto error = loadError(dir.file("junk.pt"));
    EXPECT_THAT(error, HasSubstr("junk.pt"));
    EXPECT_THAT(error, HasSubstr("not a zip-format torch.save file"));
}

TEST(HubertLoader, CorruptSafetensorsIsReportedThroughTheLoader) {
    ScratchDir dir("hubert");
    fs::copy_file(hubertData("base_like/config.json"), dir.file("config.json"));
    auto bytes = parley::test::readBytes(hubertData("base_like/model.safetensors"));
    parley::test::writeBytes(dir.file("model.safetensors"), bytes.substr(0, bytes.size() / 2));
    const auto error = loadError(dir.path().string());
    EXPECT_THAT(error, HasSubstr("truncated safetensors file"));
    EXPECT_THAT(error, HasSubstr("model.safetensors"));
    bytes[8] = '#';  // the JSON header's opening brace
    parley::test::writeBytes(dir.file("model.safetensors"), bytes);
    EXPECT_THAT(loadError(dir.path().string()), HasSubstr("corrupt safetensors header"));
}

TEST(WeightNames, MapsEveryKnownNamingToHuggingFace) {
    EXPECT_EQ(canonicalWeightName("hubert.encoder.layers.3.attention.q_proj.weight"),
              "encoder.layers.3.attention.q_proj.weight");
    EXPECT_EQ(canonicalWeightName("wav2vec2.feature_projection.layer_norm.bias"), "feature_projection.layer_norm.bias");
    EXPECT_EQ(canonicalWeightName("encoder.pos_conv_embed.conv.parametrizations.weight.original0"),
              "encoder.pos_conv_embed.conv.weight_g");
    EXPECT_EQ(canonicalWeightName("encoder.pos_conv_embed.conv.parametrizations.weight.original1"),
              "encoder.pos_conv_embed.conv.weight_v");
    // torchaudio
    EXPECT_EQ(canonicalWeightName("encoder.transformer.layers.0.feed_forward.output_dense.bias"),
              "encoder.layers.0.feed_forward.output_dense.bias");
    EXPECT_EQ(canonicalWeightName("encoder.feature_projection.projection.weight"),
              "feature_projection.projection.weight");
    // fairseq
    EXPECT_EQ(canonicalWeightName("feature_extractor.conv_layers.0.2.weight"),
              "feature_extractor.conv_layers.0.layer_norm.weight");
    EXPECT_EQ(canonicalWeightName("feature_extractor.conv_layers.4.2.1.bias"),
              "feature_extractor.conv_layers.4.layer_norm.bias");
    EXPECT_EQ(canonicalWeightName("feature_extractor.conv_layers.6.0.weight"),
              "feature_extractor.conv_layers.6.conv.weight");
    EXPECT_EQ(canonicalWeightName("encoder.pos_conv.0.weight_v"), "encoder.pos_conv_embed.conv.weight_v");
    EXPECT_EQ(canonicalWeightName("encoder.layers.11.self_attn_layer_norm.weight"),
              "encoder.layers.11.layer_norm.weight");
    EXPECT_EQ(canonicalWeightName("encoder.layers.2.fc1.weight"),
              "encoder.layers.2.feed_forward.intermediate_dense.weight");
    EXPECT_EQ(canonicalWeightName("post_extract_proj.bias"), "feature_projection.projection.bias");
    EXPECT_EQ(canonicalWeightName("layer_norm.weight"), "feature_projection.layer_norm.weight");
    EXPECT_EQ(canonicalWeightName("encoder.layer_norm.weight"), "encoder.layer_norm.weight");
}

TEST(WeightsLocation, NoWeightsMeansDownloadInstructions) {
    ScratchDir dir("hubert-home");
    ::setenv("PARLEY_HUBERT_DIR", dir.file("hubert").c_str(), 1);
    try {
        resolveWeights(std::nullopt);
        FAIL() << "expected an error";
    } catch (const WeightsNotFound& e) {  // its own type: the GUI offers the instructions on it
        const std::string what = e.what();
        EXPECT_THAT(what, HasSubstr("facebook/hubert-large-ll60k"));
        EXPECT_THAT(what, HasSubstr("model.safetensors"));
        EXPECT_THAT(what, HasSubstr("config.json"));
        EXPECT_THAT(what, HasSubstr(dir.file("hubert") + "/hubert-large-ll60k"));
    }
    // Put a checkpoint where the instructions say and it is found.
    fs::create_directories(dir.file("hubert/hubert-large-ll60k"));
    fs::copy_file(hubertData("base_like/config.json"), dir.file("hubert/hubert-large-ll60k/config.json"));
    fs::copy_file(hubertData("base_like/model.safetensors"), dir.file("hubert/hubert-large-ll60k/model.safetensors"));
    EXPECT_EQ(resolveWeights(std::nullopt), dir.file("hubert/hubert-large-ll60k"));
    EXPECT_EQ(resolveWeights(hubertData("large_like")), hubertData("large_like"));
    EXPECT_THROW(resolveWeights(dir.file("missing")), WeightsNotFound);
    ::unsetenv("PARLEY_HUBERT_DIR");
}

}  // namespace
