// Regional support maps for W (locality_strength): the shrinkage on a hand-made W, the config
// keys, and a short training run after which no element reaches past its far radius.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "TinyCorpus.h"
#include "TrainedModel.h"
#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/LocalityShrinkage.h"
#include "model/ModelConfig.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

namespace {

// Eleven vertices on the x axis at 0, 0.1, ..., 1.0: a diagonal of 1.
torch::Tensor line() {
    auto t = torch::zeros({11, 3});
    for (int v = 0; v < 11; ++v) t[v][0] = 0.1 * v;
    return t.reshape({-1});
}

}  // namespace

TEST(LocalityShrinkage, TheElementsOwnRegionIsKeptAndItsFarEndsCut) {
    const LocalityShrinkage shrink(line(), {0.25, 0.65});
    auto W = torch::zeros({1, 33});
    auto triples = W.view({1, 11, 3});
    triples[0][0] = torch::tensor({3.0, 0.0, 4.0});                               // the peak, length 5
    for (int v = 1; v < 11; ++v) triples[0][v] = torch::tensor({0.0, 0.6, 0.8});  // length 1
    const auto before = W.clone();
    const auto lambda = shrink.supportWeights(W);
    EXPECT_EQ(lambda[0][2].item<float>(), 0.f);             // 0.2 from the peak: inside near
    EXPECT_NEAR(lambda[0][4].item<float>(), 0.375f, 1e-5);  // 0.4: (0.4 - 0.25) / 0.4
    EXPECT_EQ(lambda[0][8].item<float>(), 1.f);             // past far
    shrink.apply(W, 0.5);
    const auto after = W.view({1, 11, 3});
    for (int v = 0; v <= 2; ++v) EXPECT_TRUE(torch::equal(after[0][v], before.view({1, 11, 3})[0][v])) << v;
    // 0.4 away: length 1 - 0.5 * 0.375, the direction kept.
    EXPECT_NEAR(after[0][4].norm().item<double>(), 1.0 - 0.1875, 1e-5);
    EXPECT_NEAR((after[0][4][1] / after[0][4][2]).item<double>(), 0.75, 1e-5);
    EXPECT_NEAR(after[0][8].norm().item<double>(), 0.5, 1e-5);
    shrink.apply(W, 1.0);
    EXPECT_EQ(after[0][8].norm().item<double>(), 0.0);  // to zero, never past it
    EXPECT_EQ(after[0][10].norm().item<double>(), 0.0);
}

TEST(LocalityShrinkage, ConfigKeysAreOffByDefaultAndChecked) {
    // The paper's form has none; the default preset (the shipped model's recipe) has them.
    for (const char* name : {"paper", "paper-hubert", "tiny"})
        EXPECT_EQ(ModelConfig::fromPreset(name).localityStrength, 0.0);
    EXPECT_EQ(ModelConfig::fromPreset("default").localityStrength, 1.0);
    const auto c =
        ModelConfig::fromJson({{"preset", "tiny"}, {"locality_strength", 2.0}, {"locality_radius", {0.1, 0.3}}});
    EXPECT_EQ(c.localityStrength, 2.0);
    EXPECT_EQ(ModelConfig::fromJson(c.toJson()).localityRadius[1], 0.3);
    EXPECT_THROW(ModelConfig::fromJson({{"preset", "tiny"}, {"locality_radius", {0.3, 0.1}}}), Error);
    EXPECT_THROW(ModelConfig::fromJson({{"preset", "tiny"}, {"locality_radius", {0.1, 0.2, 0.3}}}), Error);
    // A template whose vertices coincide has no regions: refused, not divided by zero.
    EXPECT_THROW(LocalityShrinkage(torch::zeros({30}), {0.1, 0.3}), Error);
    EXPECT_THROW(ModelConfig::fromJson({{"preset", "tiny"}, {"locality_strength", -1}}), Error);
    // A checkpoint's config from before the key existed was trained without it.
    auto old = ModelConfig::fromPreset("default").toJson();
    old.erase("locality_strength");
    EXPECT_EQ(ModelConfig::fromJson(old).localityStrength, 0.0);
}

TEST(LocalityShrinkage, AfterTrainingNoElementReachesPastItsFarRadius) {
    // A strength that pins every entry past the far radius within one step of the optimiser.
    const auto config = nlohmann::json{{"preset", "tiny"},
                                       {"locality_strength", 50.0},
                                       {"locality_radius", {0.1, 0.3}},
                                       {"locality_ramp", 0.0},
                                       {"epochs", 3}};
    const TrainOptions o = test::tinyRunWithConfig("locality", config.dump(), 3);
    const FaceModel m = loadModel(train(o, {}, {}));
    EXPECT_EQ(m->config().localityStrength, 50.0);
    // Every subject of the tiny corpus has the same grid, translated: the distances the trainer
    // measured on the mean normalised template are these, in fractions of the diagonal.
    const Dataset data = Dataset::open(o.dataDir);
    const auto& positions = data.templateOf(data.subjects().front()).positions;
    const LocalityShrinkage measure(torch::tensor(positions), {0.1, 0.3});
    const auto& W = m->embedding();
    const auto lambda = measure.supportWeights(W);
    const auto magnitude = W.reshape({W.size(0), -1, 3}).norm(2, -1);
    ASSERT_GT((lambda == 1).sum().item<int64_t>(), 0) << "the far radius must leave vertices outside";
    EXPECT_EQ(magnitude.masked_select(lambda == 1).abs().max().item<double>(), 0.0);
    // Inside its region every element still moves the mesh.
    EXPECT_GT((magnitude.sum(1) > 0).sum().item<int64_t>(), W.size(0) / 2);
}
