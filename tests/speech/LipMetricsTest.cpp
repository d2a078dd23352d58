// Every lip metric on hand-made tracks whose answer is known: lips closed exactly during /p/
// give closure 1, never closed 0; narrowing on /uw/; opening on /aa/; a sine opening against the
// same sine envelope correlates 1; lips parted in silence by half the speech range give 0.5.
#include <gtest/gtest.h>

#include <cmath>

#include "parley/speech/LipMetrics.h"
#include "parley/speech/LoudnessEnvelope.h"

using namespace parley::speech;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFps = 30;
constexpr std::size_t kFrames = 90;  // 3 s

// Tracks at rest (gap 0, width 5, jaw 10) for the whole clip.
LipTracks restTracks(std::size_t frames = kFrames) {
    LipTracks t;
    t.fps = kFps;
    t.gap.assign(frames, 0.0);
    t.width.assign(frames, 5.0);
    t.jaw.assign(frames, 10.0);
    return t;
}

LipTracks restPose() { return restTracks(1); }

std::size_t frameAt(double seconds) { return std::size_t(std::lround(seconds * kFps)); }

// Sets `track` to `value` on the frames whose time lies in [from, to).
void set(std::vector<double>& track, double from, double to, double value) {
    for (std::size_t t = 0; t < track.size(); ++t)
        if (t / kFps >= from - 1e-9 && t / kFps < to - 1e-9) track[t] = value;
}

// "sil p aa m aa sil": speech from 0.5 s to 2.0 s.
std::vector<PhoneSpan> bilabialPhones() {
    return {{"sil", 0.0, 0.5}, {"p", 0.5, 0.6}, {"aa", 0.6, 1.2}, {"m", 1.2, 1.4}, {"aa", 1.4, 2.0}, {"sil", 2.0, 3.0}};
}

// Lips open 1.0 through speech, except where the bilabials are.
LipTracks speakingTracks() {
    LipTracks t = restTracks();
    set(t.gap, 0.5, 2.0, 1.0);
    return t;
}

// The same, shut exactly during /p/ and /m/.
LipTracks shutOnTheBilabials() {
    LipTracks t = speakingTracks();
    set(t.gap, 0.5, 0.6, 0.0);
    set(t.gap, 1.2, 1.4, 0.0);
    return t;
}

const std::vector<double> kNoEnvelope;

}  // namespace

TEST(LipMetrics, LipsClosedExactlyDuringEveryBilabialGiveClosureOne) {
    const auto r = computeLipMetrics(shutOnTheBilabials(), restPose(), bilabialPhones(), kNoEnvelope);
    EXPECT_EQ(r.bilabialClosure.count, 2u);
    EXPECT_DOUBLE_EQ(r.bilabialClosure.rate(), 1.0);
}

// Closure's false-alarm side: speech frames outside every p b m (and f v) window +-1 frame.
// Speech is frames 15-59; the windows of /p/ (0.5-0.6 s) and /m/ (1.2-1.4 s) are 14-19 and
// 35-43, which leaves 31 frames.
TEST(LipMetrics, LipsShutElsewhereCountsClosedFramesOutsideTheBilabials) {
    LipTracks t = shutOnTheBilabials();
    const auto exact = computeLipMetrics(t, restPose(), bilabialPhones(), kNoEnvelope);
    EXPECT_EQ(exact.closedElsewhere.count, 31u);
    EXPECT_EQ(exact.closedElsewhere.hits, 0u);
    // A mouth that never opens closes on every bilabial, and on every other frame too.
    const auto shut = computeLipMetrics(restTracks(), restPose(), bilabialPhones(), kNoEnvelope);
    EXPECT_DOUBLE_EQ(shut.bilabialClosure.rate(), 1.0);
    EXPECT_EQ(shut.closedElsewhere.count, 31u);
    EXPECT_DOUBLE_EQ(shut.closedElsewhere.rate(), 1.0);
    // Shut for a third of the open frames (every third one).
    for (std::size_t i = frameAt(0.7); i < frameAt(1.2) - 1; i += 3) t.gap[i] = 0.0;
    const auto some = computeLipMetrics(t, restPose(), bilabialPhones(), kNoEnvelope);
    EXPECT_EQ(some.closedElsewhere.hits, 5u);  // frames 21, 24, 27, 30, 33
    EXPECT_DOUBLE_EQ(combineLipMetrics({exact, some}).closedElsewhere.rate(), 5.0 / 62.0);
}

TEST(LipMetrics, LipsThatNeverCloseGiveClosureZero) {
    // The gap moves between 0.5 and 1 in speech and stands at 1 in the pauses: the template's
    // closed lips (gap 0) are never reached.
    LipTracks t = restTracks();
    set(t.gap, 0.0, 3.0, 1.0);
    for (std::size_t i = frameAt(0.5); i < frameAt(2.0); i += 2) t.gap[i] = 0.5;
    const auto r = computeLipMetrics(t, restPose(), bilabialPhones(), kNoEnvelope);
    EXPECT_EQ(r.bilabialClosure.count, 2u);
    EXPECT_DOUBLE_EQ(r.bilabialClosure.rate(), 0.0);
    // A constant opening has no speech range: "closed" is then the template's own gap.
    set(t.gap, 0.0, 3.0, 0.4);
    EXPECT_DOUBLE_EQ(computeLipMetrics(t, restPose(), bilabialPhones(), kNoEnvelope).bilabialClosure.rate(), 0.0);
}

TEST(LipMetrics, ClosureCountsOneFrameEitherSideOfTheSpanButNotTwo) {
    LipTracks early = speakingTracks(), tooEarly = speakingTracks();
    early.gap[frameAt(1.2) - 1] = 0.0;     // the frame just before /m/
    tooEarly.gap[frameAt(1.2) - 2] = 0.0;  // two frames before
    const std::vector<PhoneSpan> phones = {{"aa", 0.5, 1.2}, {"m", 1.2, 1.4}, {"aa", 1.4, 2.0}};
    EXPECT_DOUBLE_EQ(computeLipMetrics(early, restPose(), phones, kNoEnvelope).bilabialClosure.rate(), 1.0);
    EXPECT_DOUBLE_EQ(computeLipMetrics(tooEarly, restPose(), phones, kNoEnvelope).bilabialClosure.rate(), 0.0);
}

TEST(LipMetrics, LabiodentalContactWhenTheLowerLipRisesNearlyShut) {
    const std::vector<PhoneSpan> phones = {
        {"aa", 0.5, 1.0}, {"f", 1.0, 1.2}, {"aa", 1.2, 1.7}, {"v", 1.7, 1.9}, {"aa", 1.9, 2.4}};
    LipTracks t = restTracks();
    set(t.gap, 0.5, 2.4, 1.0);
    set(t.gap, 1.0, 1.2, 0.2);  // /f/: within 30% of the range of closed
    set(t.gap, 1.7, 1.9, 0.6);  // /v/: lips still well apart
    const auto r = computeLipMetrics(t, restPose(), phones, kNoEnvelope);
    EXPECT_EQ(r.labiodentalContact.count, 2u);
    EXPECT_EQ(r.labiodentalContact.hits, 1u);
}

TEST(LipMetrics, RoundingWhenTheMouthNarrowsOnUw) {
    const std::vector<PhoneSpan> phones = {
        {"iy", 0.5, 1.0}, {"uw", 1.0, 1.4}, {"iy", 1.4, 2.0}, {"w", 2.0, 2.2}, {"iy", 2.2, 2.6}};
    LipTracks narrows = restTracks(), constant = restTracks();
    set(narrows.gap, 0.5, 2.6, 0.5);
    set(constant.gap, 0.5, 2.6, 0.5);
    set(narrows.width, 1.0, 1.4, 4.0);  // 1 below the speech median of 5
    set(narrows.width, 2.0, 2.2, 4.0);
    const auto r = computeLipMetrics(narrows, restPose(), phones, kNoEnvelope);
    EXPECT_EQ(r.rounding.count, 2u);
    EXPECT_DOUBLE_EQ(r.rounding.rate(), 1.0);
    EXPECT_DOUBLE_EQ(computeLipMetrics(constant, restPose(), phones, kNoEnvelope).rounding.rate(), 0.0);
}

TEST(LipMetrics, ApertureWhenOpenVowelsOpenWiderThanTheSpeechMedian) {
    const std::vector<PhoneSpan> phones = {
        {"t", 0.5, 0.8}, {"aa", 0.8, 1.1}, {"s", 1.1, 1.6}, {"ae", 1.6, 1.9}, {"s", 1.9, 2.4}};
    LipTracks opens = restTracks(), flat = restTracks();
    set(opens.gap, 0.5, 2.4, 0.3);
    set(flat.gap, 0.5, 2.4, 0.3);
    set(opens.gap, 0.8, 1.1, 1.0);
    set(opens.gap, 1.6, 1.9, 1.0);
    EXPECT_DOUBLE_EQ(computeLipMetrics(opens, restPose(), phones, kNoEnvelope).openVowelAperture.rate(), 1.0);
    EXPECT_DOUBLE_EQ(computeLipMetrics(flat, restPose(), phones, kNoEnvelope).openVowelAperture.rate(), 0.0);
}

TEST(LipMetrics, SineOpeningAgainstTheSameEnvelopeCorrelatesOne) {
    LipTracks t = restTracks();
    std::vector<double> envelope(kFrames), inverted(kFrames);
    for (std::size_t i = 0; i < kFrames; ++i) {
        t.gap[i] = 0.5 + 0.5 * std::sin(2 * kPi * 2.0 * i / kFps);
        envelope[i] = -30 + 20 * std::sin(2 * kPi * 2.0 * i / kFps);
        inverted[i] = -envelope[i];
    }
    const std::vector<PhoneSpan> phones = {{"aa", 0.0, 3.0}};
    EXPECT_NEAR(computeLipMetrics(t, restPose(), phones, envelope).envelopeCorrelation, 1.0, 1e-9);
    EXPECT_NEAR(computeLipMetrics(t, restPose(), phones, inverted).envelopeCorrelation, -1.0, 1e-9);
}

TEST(LipMetrics, EnvelopeOfAmplitudeModulatedAudioFollowsTheModulation) {
    // A 200 Hz tone whose amplitude swells and fades twice a second, and lips that open with it.
    const int rate = 16000;
    std::vector<float> audio(3 * rate);
    for (std::size_t i = 0; i < audio.size(); ++i) {
        const double s = double(i) / rate;
        audio[i] = float((0.05 + 0.45 * (0.5 + 0.5 * std::sin(2 * kPi * 2.0 * s))) * std::sin(2 * kPi * 200.0 * s));
    }
    LipTracks t = restTracks();
    for (std::size_t i = 0; i < kFrames; ++i) t.gap[i] = 0.5 + 0.5 * std::sin(2 * kPi * 2.0 * i / kFps);
    const auto envelope = loudnessEnvelope(audio, rate, kFps, kFrames);
    ASSERT_EQ(envelope.size(), kFrames);
    EXPECT_GT(computeLipMetrics(t, restPose(), {{"aa", 0.0, 3.0}}, envelope).envelopeCorrelation, 0.95);
}

TEST(LipMetrics, EnvelopeOfDigitalSilenceIsFiniteAndFlat) {
    const auto envelope = loudnessEnvelope(std::vector<float>(16000, 0.f), 16000, kFps, 30);
    for (double v : envelope) EXPECT_DOUBLE_EQ(v, envelope.front());
    EXPECT_TRUE(std::isfinite(envelope.front()));
    EXPECT_FALSE(std::isfinite(peakLevelDbfs(std::vector<float>(16000, 0.f), 16000)));
}

TEST(LipMetrics, SilenceOpeningIsAFractionOfTheSpeechRange) {
    // Speech opens the lips from the template's 0 to 1; in the pauses they stand 0.5 apart.
    // The jaw moves between 10 (its rest) and 11 in speech and stands at 10.25 in the pauses.
    LipTracks t = restTracks();
    for (std::size_t i = frameAt(0.5); i < frameAt(2.0); ++i) t.gap[i] = (i % 2) ? 1.0 : 0.0;
    set(t.gap, 0.0, 0.5, 0.5);
    set(t.gap, 2.0, 3.0, 0.5);
    set(t.jaw, 0.0, 0.5, 10.25);
    set(t.jaw, 2.0, 3.0, 10.25);
    for (std::size_t i = frameAt(0.5); i < frameAt(2.0); ++i) t.jaw[i] = (i % 2) ? 11.0 : 10.0;
    const std::vector<PhoneSpan> phones = {{"sil", 0.0, 0.5}, {"aa", 0.5, 2.0}, {"sil", 2.0, 3.0}};
    LipMetricsOptions options;
    options.silenceGuard = 0.09;
    const auto r = computeLipMetrics(t, restPose(), phones, kNoEnvelope, options);
    EXPECT_NEAR(r.gapRange, 1.0, 1e-12);
    EXPECT_NEAR(r.silenceLipOpening, 0.5, 1e-12);
    EXPECT_NEAR(r.silenceJawOpening, 0.25, 1e-12);
    // The guard: frames within 0.09 s of speech are neither speech nor silence: 0.433 and
    // 0.467 s before it, 2.0 (the span's end), 2.033 and 2.067 s after it.
    EXPECT_EQ(r.speechFrames, frameAt(2.0) - frameAt(0.5));
    EXPECT_EQ(r.silentFrames, kFrames - r.speechFrames - 5u);
    // At rest in the pauses: 0.
    set(t.gap, 0.0, 0.5, 0.0);
    set(t.gap, 2.0, 3.0, 0.0);
    EXPECT_NEAR(computeLipMetrics(t, restPose(), phones, kNoEnvelope).silenceLipOpening, 0.0, 1e-12);
}

TEST(LipMetrics, NothingToMeasureIsNaN) {
    const auto r = computeLipMetrics(restTracks(), restPose(), {{"sil", 0.0, 3.0}}, kNoEnvelope);
    EXPECT_EQ(r.bilabialClosure.count, 0u);
    EXPECT_TRUE(std::isnan(r.bilabialClosure.rate()));
    EXPECT_TRUE(std::isnan(r.silenceLipOpening));  // no speech range to compare with
    EXPECT_TRUE(std::isnan(r.envelopeCorrelation));
}

TEST(LipMetrics, CombinePoolsPhonesAndWeighsSilenceByFrames) {
    LipMetricsReport a, b;
    a.bilabialClosure = {3, 4};
    b.bilabialClosure = {0, 4};
    a.envelopeCorrelation = 0.8, b.envelopeCorrelation = 0.4;
    a.silenceLipOpening = 0.1, a.silentFrames = 30;
    b.silenceLipOpening = 0.4, b.silentFrames = 10;
    const auto c = combineLipMetrics({a, b});
    EXPECT_EQ(c.clips, 2u);
    EXPECT_DOUBLE_EQ(c.bilabialClosure.rate(), 3.0 / 8.0);
    EXPECT_DOUBLE_EQ(c.envelopeCorrelation, 0.6);
    EXPECT_NEAR(c.silenceLipOpening, (0.1 * 30 + 0.4 * 10) / 40, 1e-12);
    EXPECT_TRUE(std::isnan(c.silenceJawOpening));
}
