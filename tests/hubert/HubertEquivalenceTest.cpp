// Numerical equivalence with torchaudio: the fixtures hold two random-weight models made with
// torchaudio 0.13 (post-norm/group-norm and pre-norm/layer-norm), saved in HF, torchaudio and
// fairseq naming, and torchaudio's extract_features output for every layer.
#include <gtest/gtest.h>

#include "HubertFixtures.h"
#include "hubert/HubertModel.h"
#include "parley/hubert/FeatureExtractor.h"

using namespace parley::hubert;
using parley::test::fixtureInput;
using parley::test::hubertData;
using parley::test::loadNpyTensor;
using parley::test::maxAbsDiff;

namespace {

constexpr double kTolerance = 1e-4;

struct Case {
    const char* name;      // fixture prefix of the expected outputs
    const char* weights;   // what loadHubert gets
    bool expectNormalize;  // what preprocessor_config.json says
    bool expectPreNorm;
};

class Equivalence : public ::testing::TestWithParam<Case> {};

TEST_P(Equivalence, EveryLayerMatchesTorchaudio) {
    const auto& c = GetParam();
    auto loaded = loadHubert(hubertData(c.weights));
    EXPECT_EQ(loaded.doNormalize, c.expectNormalize);
    EXPECT_EQ(loaded.config.doStableLayerNorm, c.expectPreNorm);
    ASSERT_EQ(loaded.module->numLayers(), 3);

    torch::NoGradGuard noGrad;
    auto wave = fixtureInput().unsqueeze(0);
    if (loaded.doNormalize) wave = normalizeWaveform(wave);
    const auto conv = loaded.module->convFeatures(wave)[0];
    EXPECT_LT(maxAbsDiff(conv, loadNpyTensor(hubertData(std::string(c.name) + "_conv.npy"))), kTolerance);

    const auto layers = loaded.module->forward(wave);
    ASSERT_EQ(layers.size(), 3u);
    for (int k = 1; k <= 3; ++k) {
        const auto expected = loadNpyTensor(hubertData(std::string(c.name) + "_layer" + std::to_string(k) + ".npy"));
        ASSERT_EQ(layers[k - 1].size(0), 1);
        EXPECT_EQ(layers[k - 1].size(1), loaded.config.framesFor(wave.size(1)));
        EXPECT_LT(maxAbsDiff(layers[k - 1][0], expected), kTolerance) << c.weights << " layer " << k;
    }
    // maxLayers stops early with the same values.
    const auto two = loaded.module->forward(wave, 2);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_LT(maxAbsDiff(two[1], layers[1]), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Equivalence,
                         ::testing::Values(Case{"base_like", "base_like", false, false},
                                           Case{"large_like", "large_like", true, true},
                                           Case{"large_like", "large_like/model.safetensors", true, true},
                                           Case{"base_like", "base_like_torchaudio/model.pt", false, false},
                                           Case{"large_like", "large_like_fairseq/checkpoint.pt", true, true}),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(FeatureExtractorFacade, NormalisesWhereThePreprocessorSaysAndPicksTheLayer) {
    const auto input = fixtureInput();
    const std::vector<float> mono(input.data_ptr<float>(), input.data_ptr<float>() + input.numel());
    for (const char* name : {"base_like", "large_like"}) {
        auto fx = FeatureExtractor::load(hubertData(name));
        for (int layer : {1, -1}) {
            const auto f = fx.extract(mono, layer);
            const int k = layer < 0 ? 3 : layer;
            const auto expected = loadNpyTensor(hubertData(std::string(name) + "_layer" + std::to_string(k) + ".npy"));
            ASSERT_EQ(f.frames, std::size_t(expected.size(0)));
            ASSERT_EQ(f.channels, std::size_t(expected.size(1)));
            const auto got = torch::from_blob(const_cast<float*>(f.data.data()),
                                              {int64_t(f.frames), int64_t(f.channels)}, torch::kFloat32);
            EXPECT_LT(maxAbsDiff(got, expected), kTolerance) << name << " layer " << layer;
        }
        EXPECT_DOUBLE_EQ(fx.extract(mono).frameRate, 50.0);
        EXPECT_THROW(fx.extract(mono, 4), parley::Error);
        EXPECT_THROW(fx.extract(mono, 0), parley::Error);
        EXPECT_THROW(fx.extract(std::vector<float>(399, 0.1f)), parley::Error);
    }
}

TEST(FeatureExtractorFacade, UnnormalisedInputDiffersForANormalisingCheckpoint) {
    // Guards the do_normalize path: feeding the raw waveform must NOT match large_like's outputs.
    auto loaded = loadHubert(hubertData("large_like"));
    torch::NoGradGuard noGrad;
    const auto raw = loaded.module->forward(fixtureInput().unsqueeze(0)).back()[0];
    EXPECT_GT(maxAbsDiff(raw, loadNpyTensor(hubertData("large_like_layer3.npy"))), 1e-2);
}

TEST(HubertModel, PaddedBatchRowsMatchTheirUnpaddedRuns) {
    // large_like's extractor has no statistics over time (layer norm per frame), so with the
    // padding masked out of the positional conv and attention, a zero-padded row must give
    // exactly what the row gives alone.
    auto loaded = loadHubert(hubertData("large_like"));
    torch::NoGradGuard noGrad;
    const auto wave = fixtureInput();
    const int64_t shortLength = 12000;
    auto batch = torch::zeros({2, wave.size(0)});
    batch[0] = wave;
    batch[1].narrow(0, 0, shortLength).copy_(wave.narrow(0, 0, shortLength));
    const auto lengths = torch::tensor({wave.size(0), shortLength}, torch::kLong);
    const auto out = loaded.module->forward(batch, 0, lengths).back();
    const auto full = loaded.module->forward(wave.unsqueeze(0)).back();
    EXPECT_LT(maxAbsDiff(out[0], full[0]), 1e-5);
    const int64_t frames = loaded.config.framesFor(shortLength);
    const auto alone = loaded.module->forward(wave.narrow(0, 0, shortLength).unsqueeze(0)).back()[0];
    ASSERT_EQ(alone.size(0), frames);
    EXPECT_LT(maxAbsDiff(out[1].narrow(0, 0, frames), alone), 1e-5);
    // Without the lengths the padding leaks into the short row.
    const auto unmasked = loaded.module->forward(batch).back();
    EXPECT_GT(maxAbsDiff(unmasked[1].narrow(0, 0, frames), alone), 1e-3);
}

}  // namespace
