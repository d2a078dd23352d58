// Long-audio windows and bf16 against the plain fp32 full-length run.
#include <gtest/gtest.h>

#include <ATen/autocast_mode.h>

#include <atomic>

#include "HubertFixtures.h"
#include "hubert/Dense.h"
#include "hubert/HubertModel.h"
#include "hubert/Int8Scope.h"

using namespace parley::hubert;
using parley::test::fixtureInput;
using parley::test::hubertData;
using parley::test::maxAbsDiff;

namespace {

TEST(WindowedExtraction, OneWindowEqualsTheFullRun) {
    auto model = loadHubert(hubertData("base_like")).module;
    const auto wave = fixtureInput();
    torch::NoGradGuard noGrad;
    const auto full = model->forward(wave.unsqueeze(0));
    const auto got = extractLayersWindowed(model, wave, {1, -1});
    ASSERT_EQ(got.size(), 2u);
    EXPECT_LT(maxAbsDiff(got[0], full[0][0]), 1e-6);
    EXPECT_LT(maxAbsDiff(got[1], full[2][0]), 1e-6);
}

TEST(WindowedExtraction, ManyWindowsKeepTheFrameCountAndStayClose) {
    // large_like: per-frame norms in the extractor, so windows differ from the full run only by
    // the missing attention context, which the cross-fade keeps small.
    auto model = loadHubert(hubertData("large_like")).module;
    const auto wave = normalizeWaveform(fixtureInput());
    torch::NoGradGuard noGrad;
    const auto full = model->forward(wave.unsqueeze(0)).back()[0];
    WindowOptions options;
    options.windowSeconds = 0.5;  // 25 frames, 62 in the clip
    options.overlapSeconds = 0.2;
    std::vector<double> fractions;
    parley::Progress progress([&](double f, const std::string&) { fractions.push_back(f); }, nullptr);
    const auto windowed = extractLayersWindowed(model, wave, {-1}, options, progress).front();
    ASSERT_EQ(windowed.sizes(), full.sizes());
    ASSERT_GE(fractions.size(), 3u);
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    const double scale = full.abs().mean().item<double>();
    const double err = (windowed - full).abs().mean().item<double>();
    EXPECT_LT(err, 0.2 * scale);
    // Windows must line up with clip frames: misaligning by one frame is far worse.
    const auto shifted = torch::roll(full, 1, 0);
    EXPECT_LT(err, 0.5 * (shifted - full).abs().mean().item<double>());
}

TEST(WindowedExtraction, CancelStopsBeforeWork) {
    auto model = loadHubert(hubertData("base_like")).module;
    std::atomic<bool> cancel{true};
    parley::Progress progress({}, &cancel);
    EXPECT_THROW(extractLayersWindowed(model, fixtureInput(), {-1}, {}, progress), parley::Cancelled);
}

// The first three layers of both fixtures in `precision` against fp32: different (the reduced
// path really ran), within `bound` of the largest fp32 value, fp32 tensors out, and the same model
// in fp32 again afterwards.
void expectCloseToFloat32(Precision precision, double bound) {
    const char* tag = precisionName(precision);
    for (const char* name : {"base_like", "large_like"}) {
        auto loaded = loadHubert(hubertData(name));
        auto wave = fixtureInput();
        if (loaded.doNormalize) wave = normalizeWaveform(wave);
        WindowOptions reduced;
        reduced.precision = precision;
        const auto a = extractLayersWindowed(loaded.module, wave, {1, 2, 3});
        const auto b = extractLayersWindowed(loaded.module, wave, {1, 2, 3}, reduced);
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(b[k].scalar_type(), torch::kFloat32);
            const double err = maxAbsDiff(a[k], b[k]);
            const double scale = a[k].abs().max().item<double>();
            EXPECT_GT(err, 0.0) << tag << " must actually run";
            EXPECT_LT(err, bound * scale) << tag << " " << name << " layer " << k + 1;
            std::printf("[ %s ] %s layer %zu: max |%s - fp32| = %.4g (max |fp32| = %.3g)\n", tag, name, k + 1, tag, err,
                        scale);
        }
        EXPECT_FALSE(at::autocast::is_cpu_enabled()) << "autocast must be restored";
        EXPECT_FALSE(Int8Scope::active()) << "the int8 scope must be left";
        EXPECT_LT(maxAbsDiff(extractLayersWindowed(loaded.module, wave, {3})[0], a[2]), 1e-6);
    }
}

TEST(WindowedExtraction, Bfloat16StaysCloseToFloat32) { expectCloseToFloat32(Precision::BFloat16, 0.1); }

TEST(WindowedExtraction, Int8StaysCloseToFloat32) {
    if (!int8Available()) GTEST_SKIP() << "this libtorch has no oneDNN int8";
    expectCloseToFloat32(Precision::Int8, 0.2);
}

TEST(WindowedExtraction, Int8PacksTheWeightsAgainWhenTheyChange) {
    if (!int8Available()) GTEST_SKIP() << "this libtorch has no oneDNN int8";
    WindowOptions int8;
    int8.precision = Precision::Int8;
    const auto wave = fixtureInput();
    auto halve = [](HubertModel& model) {
        torch::NoGradGuard noGrad;
        for (auto& p : model->named_parameters())
            if (p.key().find("output_dense.weight") != std::string::npos) p.value().mul_(0.5);
    };
    // One model runs in int8 (packing its weights), then has weights changed and runs again...
    auto model = loadHubert(hubertData("base_like")).module;
    const auto before = extractLayersWindowed(model, wave, {-1}, int8)[0];
    halve(model);
    const auto after = extractLayersWindowed(model, wave, {-1}, int8)[0];
    // ...and must give what a model that never ran before gives with the changed weights.
    auto fresh = loadHubert(hubertData("base_like")).module;
    halve(fresh);
    const auto expected = extractLayersWindowed(fresh, wave, {-1}, int8)[0];
    EXPECT_LT(maxAbsDiff(after, expected), 1e-6);
    EXPECT_GT(maxAbsDiff(before, expected), 0.1);  // the change is large enough to see
}

TEST(WindowedExtraction, Int8LeavesTrainingInFloat) {
    // With autograd recording (fine-tuning), the linear layers stay float even inside the scope.
    auto model = loadHubert(hubertData("base_like")).module;
    const auto wave = fixtureInput().unsqueeze(0);
    const torch::Tensor plain = model->forward(wave).back().detach();
    torch::Tensor scoped;
    {
        Int8Scope int8(true);
        scoped = model->forward(wave).back();
    }
    EXPECT_TRUE(scoped.requires_grad());
    EXPECT_LT(maxAbsDiff(scoped.detach(), plain), 1e-6);
}

TEST(HubertModel, LayerIndicesResolveOneBasedAndFromTheEnd) {
    EXPECT_EQ(resolveLayer(-1, 24), 24);
    EXPECT_EQ(resolveLayer(1, 24), 1);
    EXPECT_EQ(resolveLayer(-24, 24), 1);
    EXPECT_THROW(resolveLayer(0, 24), parley::Error);
    EXPECT_THROW(resolveLayer(25, 24), parley::Error);
    EXPECT_THROW(resolveLayer(-25, 24), parley::Error);
}

TEST(HubertModel, PublishedShapesCountFramesAt50Hz) {
    const auto large = HubertConfig::large();
    EXPECT_EQ(large.receptiveField(), 400);
    EXPECT_EQ(large.hopSamples(), 320);
    EXPECT_EQ(large.framesFor(16000), 49);
    EXPECT_EQ(large.framesFor(399), 0);
    EXPECT_EQ(large.framesFor(400), 1);
    // Count parameters of 1- and 2-layer stacks (cheap) and extrapolate to 24 layers.
    auto countFor = [&](int layers) {
        auto c = large;
        c.numHiddenLayers = layers;
        HubertModel model(c);
        int64_t count = 0;
        for (const auto& p : model->parameters()) count += p.numel();
        return count;
    };
    const int64_t one = countFor(1), perLayer = countFor(2) - one;
    EXPECT_EQ(perLayer, 4 * (1024 * 1024 + 1024) + 2 * 1024 * 4096 + 4096 + 1024 + 4 * 1024);
    EXPECT_NEAR(double(one + 23 * perLayer), 315.4e6, 1.5e6);  // HuBERT-large: ~316M parameters
}

}  // namespace
