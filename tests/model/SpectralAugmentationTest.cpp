// The feature-domain augmentation (augment's colour and mask): recipes drawn from a seed, a
// colouring that adds its curve to the log-mel power and leaves digital silence alone, masks
// that flatten their band, and the config keys.
#include <gtest/gtest.h>

#include <cmath>

#include <torch/torch.h>

#include "model/AugmentationConfig.h"
#include "model/MelSpectrogram.h"
#include "model/ModelConfig.h"
#include "model/SpectralAugmentation.h"
#include "parley/base/Error.h"

using namespace parley;
using namespace parley::model;

namespace {

const double kFloor = MelSpectrogram::logFloor();  // digital silence

AugmentationSettings spectral(double colour, double mask) {
    AugmentationSettings s = AugmentationSettings::preset("real-voices");
    s.colourProbability = colour;
    s.maskProbability = mask;
    return s;
}

// Speech-like log-mel frames with the first `silent` frames at the spectrogram's floor.
torch::Tensor frames(int bins, int count, int silent) {
    torch::manual_seed(1);
    auto x = torch::randn({bins, count}) - 4.0;
    x.narrow(1, 0, silent).fill_(kFloor);
    return x;
}

}  // namespace

TEST(SpectralAugmentation, TheSeedFixesTheRecipeAndOffDrawsNothing) {
    const auto s = spectral(1.0, 1.0);
    const auto a = drawSpectralRecipe(s, 7, 80), b = drawSpectralRecipe(s, 7, 80), c = drawSpectralRecipe(s, 8, 80);
    ASSERT_EQ(a.bumps.size(), 3u);
    ASSERT_EQ(a.masks.size(), 2u);
    EXPECT_EQ(a.tiltDbPerOctave, b.tiltDbPerOctave);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a.bumps[k].gainDb, b.bumps[k].gainDb);
    EXPECT_EQ(a.masks, b.masks);
    EXPECT_NE(a.tiltDbPerOctave, c.tiltDbPerOctave);
    for (const auto& [first, width] : a.masks) {
        EXPECT_GE(width, 1);
        EXPECT_LE(width, 8);
        EXPECT_LE(first + width, 80);
    }
    EXPECT_TRUE(drawSpectralRecipe(spectral(0, 0), 7, 80).empty());
    // Each effect has its own stream: turning masks off leaves the colouring as it was.
    EXPECT_EQ(drawSpectralRecipe(spectral(1.0, 0), 7, 80).tiltDbPerOctave, a.tiltDbPerOctave);
}

TEST(SpectralAugmentation, ColouringAddsItsCurveInPowerAndLeavesSilenceSilent) {
    SpectralRecipe r;
    r.tiltDbPerOctave = 3.0;
    r.bumps.push_back({60.0, 3.0, -6.0});  // far above 1 kHz (bin 20)
    const auto x = frames(80, 30, 5);
    const auto y = applySpectralRecipe(x, r);
    const auto db = colouringDb(r, 80);
    // 3 dB per octave about 1 kHz: 0 dB near 1 kHz, +3 dB an octave above.
    int at1k = 0;
    while (MelSpectrogram::centreFrequency(at1k, 80, 16000) < 1000) ++at1k;
    EXPECT_NEAR(db[at1k], 3.0 * std::log2(MelSpectrogram::centreFrequency(at1k, 80, 16000) / 1000.0), 0.05);
    EXPECT_NEAR(db[60] - 3.0 * std::log2(MelSpectrogram::centreFrequency(60, 80, 16000) / 1000.0), -6.0, 1e-9);
    for (int m : {0, 20, 50, 79}) {
        const double expected = db[m] * std::log(10.0) / 10.0;
        EXPECT_NEAR((y[m][10] - x[m][10]).item<double>(), expected, 1e-4) << "bin " << m;
        EXPECT_EQ(y[m][2].item<double>(), x[m][2].item<double>()) << "silent frames stay at the floor";
    }
    EXPECT_GE(y.min().item<double>(), kFloor - 1e-6);
}

TEST(SpectralAugmentation, AMaskFlattensItsBandToTheMeanOfTheHeardFrames) {
    SpectralRecipe r;
    r.masks.emplace_back(10, 4);
    const auto x = frames(80, 30, 5);
    const auto y = applySpectralRecipe(x, r);
    for (int m = 10; m < 14; ++m) {
        const double mean = x[m].narrow(0, 5, 25).mean().item<double>();
        for (int t : {5, 17, 29}) EXPECT_NEAR(y[m][t].item<double>(), mean, 1e-5);
        EXPECT_FLOAT_EQ(y[m][0].item<float>(), float(kFloor));
    }
    EXPECT_TRUE(torch::equal(y.narrow(0, 0, 10), x.narrow(0, 0, 10)));
    EXPECT_TRUE(torch::equal(y.narrow(0, 14, 66), x.narrow(0, 14, 66)));
    EXPECT_TRUE(torch::equal(applySpectralRecipe(x, SpectralRecipe{}), x));
}

TEST(SpectralAugmentation, ConfigKeysRoundTripAndNonsenseIsRefused) {
    const auto s = augmentationFromJson({{"preset", "real-voices"},
                                         {"colour", {{"p", 0.5}, {"db", {-4, 4}}, {"tilt_db", {-2, 2}}}},
                                         {"mask", {{"p", 0.25}, {"bins", {2, 6}}}}});
    EXPECT_EQ(s.colourProbability, 0.5);
    EXPECT_EQ(s.colourDb[1], 4.0);
    EXPECT_EQ(s.tiltDbPerOctave[0], -2.0);
    EXPECT_EQ(s.maskProbability, 0.25);
    EXPECT_EQ(s.maskBins[1], 6.0);
    EXPECT_TRUE(s.spectralEffects());
    const auto back = augmentationFromJson(augmentationToJson(s));
    EXPECT_EQ(back.maskBins[0], 2.0);
    EXPECT_EQ(back.tiltDbPerOctave[1], 2.0);
    EXPECT_FALSE(AugmentationSettings::preset("real-voices").spectralEffects());
    EXPECT_THROW(augmentationFromJson({{"copies", 1}, {"mask", {{"bins", {0, 6}}}}}), Error);
    EXPECT_THROW(augmentationFromJson({{"copies", 1}, {"colour", {{"p", 2}}}}), Error);
    // HuBERT reads raw samples: there is no log-mel to colour.
    EXPECT_THROW(
        ModelConfig::fromJson({{"preset", "paper-hubert"}, {"augment", {{"preset", "real-voices"}, {"colour", 0.5}}}}),
        Error);
}
