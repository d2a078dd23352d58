// Training-time augmentation: the same seed gives bit-identical audio and another seed other
// audio, and every effect does what it says, measured: the SNR of added noise, the telephone
// line's band, the room's direct path and decaying tail, and speed perturbation's length with
// the motion resampled in step.
#include "parley/base/AudioAugmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>

#include <unsupported/Eigen/FFT>

#include "parley/base/Error.h"

using namespace parley;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRate = 16000;

// A vowel-like test signal: a 150 Hz pulse train's first harmonics, amplitude-modulated.
std::vector<float> voiced(double seconds) {
    std::vector<float> x(std::size_t(seconds * kRate));
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = double(i) / kRate, env = 0.5 + 0.5 * std::sin(2 * kPi * 3 * t);
        double v = 0;
        for (int h = 1; h <= 20; ++h) v += std::sin(2 * kPi * 150 * h * t) / h;
        x[i] = float(0.2 * env * v);
    }
    return x;
}

double snrDb(const std::vector<float>& clean, const std::vector<float>& mixed) {
    double ps = 0, pn = 0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
        ps += double(clean[i]) * clean[i];
        pn += (double(mixed[i]) - clean[i]) * (double(mixed[i]) - clean[i]);
    }
    return 10 * std::log10(ps / pn);
}

// Energy of the signal in [lo, hi) Hz, from one DFT over the whole signal.
double bandEnergy(const std::vector<float>& x, double lo, double hi) {
    Eigen::FFT<double> fft;
    std::vector<double> in(x.begin(), x.end());
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, in);
    double e = 0;
    for (std::size_t k = 0; k <= in.size() / 2; ++k) {
        const double hz = double(k) * kRate / double(in.size());
        if (hz >= lo && hz < hi) e += std::norm(spectrum[k]);
    }
    return e;
}

AugmentationSettings everything() {
    AugmentationSettings s = AugmentationSettings::preset("real-voices");
    s.gainProbability = s.noiseProbability = s.reverbProbability = s.telephoneProbability = s.speedProbability =
        s.vtlpProbability = 1.0;
    return s;
}

}  // namespace

TEST(Augmentation, SameSeedGivesBitIdenticalAudioAndOtherSeedsDiffer) {
    const auto clean = voiced(1.0), other = voiced(0.7);
    const std::vector<const std::vector<float>*> babble{&other};
    const AugmentationSettings s = everything();
    const std::uint64_t seed = augmentationSeed(7, 3, 1);
    EXPECT_EQ(seed, augmentationSeed(7, 3, 1));
    EXPECT_NE(seed, augmentationSeed(7, 3, 2));
    EXPECT_NE(seed, augmentationSeed(7, 4, 1));
    EXPECT_NE(seed, augmentationSeed(8, 3, 1));
    const auto a = applyRecipe(clean, drawRecipe(s, seed), babble);
    const auto b = applyRecipe(clean, drawRecipe(s, seed), babble);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
    const auto c = applyRecipe(clean, drawRecipe(s, augmentationSeed(7, 3, 2)), babble);
    EXPECT_TRUE(c.size() != a.size() || std::memcmp(a.data(), c.data(), a.size() * sizeof(float)) != 0);
    EXPECT_NE(drawRecipe(s, seed).describe(), drawRecipe(s, augmentationSeed(7, 3, 2)).describe());
}

TEST(Augmentation, EachEffectDrawsFromItsOwnStream) {
    // Switching the telephone line on changes nothing else a recipe draws.
    AugmentationSettings s = everything();
    s.telephoneProbability = 0;
    AugmentationRecipe without = drawRecipe(s, 42);
    s.telephoneProbability = 1;
    AugmentationRecipe with = drawRecipe(s, 42);
    EXPECT_FALSE(without.telephone);
    EXPECT_TRUE(with.telephone);
    EXPECT_EQ(without.gainDb, with.gainDb);
    EXPECT_EQ(without.snrDb, with.snrDb);
    EXPECT_EQ(without.rt60, with.rt60);
    EXPECT_EQ(without.speed, with.speed);
    EXPECT_EQ(without.vtlp, with.vtlp);
}

TEST(Augmentation, RecipesStayInsideTheirRanges) {
    const AugmentationSettings s = everything();
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        const AugmentationRecipe r = drawRecipe(s, seed);
        EXPECT_GE(r.gainDb, s.gainDb[0]);
        EXPECT_LE(r.gainDb, s.gainDb[1]);
        EXPECT_GE(r.snrDb, s.noiseSnrDb[0]);
        EXPECT_LE(r.snrDb, s.noiseSnrDb[1]);
        EXPECT_GE(r.rt60, s.rt60[0]);
        EXPECT_LE(r.rt60, s.rt60[1]);
        EXPECT_GE(r.speed, s.speed[0] - 1.0 / kRate);
        EXPECT_LE(r.speed, s.speed[1] + 1.0 / kRate);
        EXPECT_GE(r.vtlp, s.vtlp[0]);
        EXPECT_LE(r.vtlp, s.vtlp[1]);
        EXPECT_NE(r.noise, NoiseKind::None);
    }
    EXPECT_FALSE(AugmentationSettings::preset("off").enabled());
    EXPECT_THROW(AugmentationSettings::preset("loud"), Error);
    AugmentationSettings bad;
    bad.speed = {1.2, 0.8};
    EXPECT_THROW(bad.validate(), Error);
}

TEST(Augmentation, NoiseIsAddedAtTheRequestedSnr) {
    const auto clean = voiced(2.0), other = voiced(1.3);
    for (NoiseKind kind : {NoiseKind::White, NoiseKind::Pink, NoiseKind::Brown, NoiseKind::Babble})
        for (double target : {0.0, 10.0, 25.0}) {
            const auto noise = kind == NoiseKind::Babble ? babbleNoise({&other}, clean.size(), 4, 9)
                                                         : coloredNoise(kind, clean.size(), 9);
            EXPECT_NEAR(rmsOf(noise), 1.0, 1e-3) << noiseKindName(kind);
            EXPECT_NEAR(snrDb(clean, addNoiseAtSnr(clean, noise, target)), target, 0.5) << noiseKindName(kind);
        }
    // The colours are what they say: pink and brown put more of their energy low than white.
    const auto white = coloredNoise(NoiseKind::White, kRate, 1), pink = coloredNoise(NoiseKind::Pink, kRate, 1),
               brown = coloredNoise(NoiseKind::Brown, kRate, 1);
    auto lowShare = [](const std::vector<float>& x) { return bandEnergy(x, 0, 1000) / bandEnergy(x, 0, 8000); };
    EXPECT_NEAR(lowShare(white), 1000.0 / 8000.0, 0.02);
    EXPECT_GT(lowShare(pink), 2 * lowShare(white));
    EXPECT_GT(lowShare(brown), lowShare(pink));
    // Silence stays silence: an SNR of nothing is undefined.
    const std::vector<float> silence(1000, 0.f);
    EXPECT_EQ(addNoiseAtSnr(silence, white, 10), silence);
}

TEST(Augmentation, TelephoneLineRemovesEverythingAboveFourKilohertz) {
    const auto in = coloredNoise(NoiseKind::White, kRate, 3);
    std::vector<float> quiet(in);
    applyGainDb(quiet, -12);
    const auto out = telephoneChannel(quiet);
    ASSERT_EQ(out.size(), in.size());
    const double total = bandEnergy(out, 0, 8000);
    EXPECT_LT(bandEnergy(out, 4000, 8000) / total, 1e-3);
    // The band-pass: below 150 Hz little is left, the speech band is kept.
    EXPECT_LT(bandEnergy(out, 0, 150) / bandEnergy(quiet, 0, 150), 0.1);
    EXPECT_GT(bandEnergy(out, 500, 3000) / bandEnergy(quiet, 500, 3000), 0.7);
}

TEST(Augmentation, MuLawQuantisesLikeEightBitG711) {
    std::vector<float> x{0.f, 0.001f, -0.01f, 0.1f, -0.5f, 1.f, 2.f};
    const auto y = muLawRoundTrip(x);
    EXPECT_EQ(y[0], 0.f);
    EXPECT_FLOAT_EQ(y[5], 1.f);
    EXPECT_FLOAT_EQ(y[6], 1.f);  // clamped
    for (std::size_t i = 1; i < 5; ++i) EXPECT_NEAR(y[i], x[i], 0.05 * std::fabs(x[i]) + 2e-4) << i;
}

TEST(Augmentation, RoomKeepsTheDirectPathAndAddsADecayingTail) {
    const double rt60 = 0.5, drr = 6;
    const auto h = roomImpulseResponse(rt60, drr, kRate, 11);
    ASSERT_EQ(h.size(), std::size_t(rt60 * kRate));
    EXPECT_EQ(h[0], 1.f);
    for (std::size_t i = 1; i < 40; ++i) EXPECT_EQ(h[i], 0.f) << i;  // 2.5 ms gap
    double tail = 0;
    for (std::size_t i = 1; i < h.size(); ++i) tail += double(h[i]) * h[i];
    EXPECT_NEAR(10 * std::log10(1.0 / tail), drr, 0.01);
    // Energy in 50 ms windows falls by 60 dB per RT60, i.e. 12 dB per 0.1 s here.
    auto windowDb = [&](double t0) {
        double e = 0;
        for (std::size_t i = std::size_t(t0 * kRate); i < std::size_t((t0 + 0.05) * kRate); ++i)
            e += double(h[i]) * h[i];
        return 10 * std::log10(e);
    };
    EXPECT_NEAR(windowDb(0.05) - windowDb(0.35), 60.0 * 0.3 / rt60, 3.0);
    // An impulse through the room: the direct path arrives unchanged, the tail follows, nothing before.
    std::vector<float> click(kRate, 0.f);
    click[4000] = 0.5f;
    const auto wet = convolveSameLength(click, h);
    ASSERT_EQ(wet.size(), click.size());
    EXPECT_NEAR(wet[4000], 0.5f, 1e-6);
    for (std::size_t i = 0; i < 4000; ++i) ASSERT_NEAR(wet[i], 0.f, 1e-6) << i;
    double after = 0;
    for (std::size_t i = 4001; i < 4000 + h.size(); ++i) after += double(wet[i]) * wet[i];
    EXPECT_NEAR(after, 0.25 * tail, 1e-4);
}

TEST(Augmentation, SpeedChangesTheLengthByOneOverFactorAndTheMotionStaysInStep) {
    for (double f : {0.9, 1.1, 0.95}) {
        // A click at 1.0 s in the audio; the motion's value is its frame number (a ramp in time).
        std::vector<float> audio(2 * kRate, 0.f);
        audio[kRate] = 1.f;
        VertexSequence motion(60, 1, 30.0);
        for (std::size_t t = 0; t < 60; ++t) motion.frame(t)[0] = motion.frame(t)[1] = motion.frame(t)[2] = float(t);
        const double q = quantisedSpeed(f);
        const auto fast = speedPerturb(audio, f);
        const auto moved = speedPerturbMotion(motion, f);
        EXPECT_EQ(fast.size(), std::size_t(std::llround(audio.size() / q))) << f;
        EXPECT_EQ(moved.frames, std::size_t(std::llround(60 / q))) << f;
        EXPECT_EQ(moved.fps, 30.0);
        EXPECT_NEAR(double(fast.size()) / kRate, moved.duration(), 1.0 / 30) << f;
        // The click moved to 1.0 / f s; the motion at that time shows source frame 30.
        std::size_t peak = 0;
        for (std::size_t i = 0; i < fast.size(); ++i)
            if (std::fabs(fast[i]) > std::fabs(fast[peak])) peak = i;
        EXPECT_NEAR(double(peak) / kRate, 1.0 / q, 2.0 / kRate) << f;
        const double frameAtPeak = double(peak) / kRate * 30.0;
        const auto i = std::size_t(std::lround(frameAtPeak));
        EXPECT_NEAR(moved.frame(i)[1], 30.0, 0.6) << f;
    }
    EXPECT_EQ(quantisedSpeed(1.0), 1.0);
    EXPECT_THROW(quantisedSpeed(0.0), Error);
}

TEST(Augmentation, CleanRecipeLeavesTheAudioAlone) {
    const auto clean = voiced(0.5);
    EXPECT_EQ(applyRecipe(clean, AugmentationRecipe{}), clean);
    EXPECT_EQ(AugmentationRecipe{}.describe(), "clean");
}
