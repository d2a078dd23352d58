// Talking style (the composite nature) and independence of the upper face (the regional
// nature), measured on the animated mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "parley/synth/Espeak.h"
#include "parley/synth/FaceAnimator.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/Prosody.h"
#include "parley/synth/Random.h"

using namespace parley::synth;

namespace {

const HeadModel& head() {
    static const HeadModel h = buildHead();
    return h;
}

const FaceRig& rig() {
    static const FaceRig r(head());
    return r;
}

struct Track {
    std::vector<double> lowerLip;  // displacement of the lower-lip midline from the template (m)
    std::vector<double> lipGap;    // distance between the lip midlines (m)
    std::vector<double> brow;      // mean vertical displacement of the brows (m)
    std::vector<double> corners;   // mean height change of the mouth corners (m)
};

Track animate(const Utterance& u, const TalkingStyle& style, std::uint64_t seed) {
    const std::size_t frames = framesFor(u.samples.size(), u.sampleRate, 30.0);
    Rng rng(seed);
    const auto controls = animateUtterance(u, style, 30.0, frames, rng);
    const HeadModel& h = head();
    std::vector<std::uint32_t> brows;
    for (std::uint32_t v = 0; v < h.rest.size(); ++v) {
        const Vec3 q{std::abs(h.rest[v].x), h.rest[v].y, h.rest[v].z};
        if (length(q - h.browCenter) < 1.0) brows.push_back(v);
    }
    Track t;
    for (const RigControls& c : controls) {
        const auto p = rig().evaluate(c);
        auto at = [&](std::uint32_t v) { return Vec3{p[3 * v], p[3 * v + 1], p[3 * v + 2]}; };
        const Vec3 restLower = h.rest[h.lowerLipMid()] * 0.01;
        t.lowerLip.push_back(length(at(h.lowerLipMid()) - restLower));
        t.lipGap.push_back(length(at(h.upperLipMid()) - at(h.lowerLipMid())));
        double b = 0;
        for (std::uint32_t v : brows) b += at(v).y - h.rest[v].y * 0.01;
        t.brow.push_back(b / brows.size());
        t.corners.push_back(0.5 * (at(h.upperLip.front()).y + at(h.upperLip.back()).y) -
                            0.005 * (h.rest[h.upperLip.front()].y + h.rest[h.upperLip.back()].y));
    }
    return t;
}

double mean(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); }

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    const double ma = mean(a), mb = mean(b);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
    return sab / std::sqrt(saa * sbb);
}

double stddev(const std::vector<double>& x) {
    const double m = mean(x);
    double s = 0;
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / x.size());
}

Utterance speak(const std::string& text) {
    VoiceSettings voice;
    voice.variant = "m3";
    return EspeakEngine::instance().speak(text, voice);
}

}  // namespace

TEST(TalkingStyle, MouthAmplitudeScalesJawAndLipMotion) {
    const Utterance u = speak("Peter bought a big map of the old harbour.");
    TalkingStyle base;
    TalkingStyle wide = base;
    wide.mouthAmplitude = 1.5;
    const Track a = animate(u, base, 42), b = animate(u, wide, 42);
    const double ratioLip = mean(b.lowerLip) / mean(a.lowerLip);
    const double ratioGap = mean(b.lipGap) / mean(a.lipGap);
    EXPECT_NEAR(ratioLip, 1.5, 0.15);
    EXPECT_NEAR(ratioGap, 1.5, 0.15);
    // The upper face does not care about mouth amplitude.
    EXPECT_NEAR(stddev(b.brow), stddev(a.brow), 1e-9);
}

TEST(TalkingStyle, RestingExpressionShiftsTheMouthCorners) {
    const Utterance u = speak("My brother moves boxes every morning.");
    TalkingStyle smiling, frowning;
    smiling.restingSmile = 0.3;
    frowning.restingSmile = -0.2;
    EXPECT_GT(mean(animate(u, smiling, 1).corners), mean(animate(u, frowning, 1).corners) + 0.001);
}

TEST(TalkingStyle, BrowMotionIsIndependentOfTheJaw) {
    // Several sentences, a speaker whose brows are strongly driven by pitch and loudness.
    TalkingStyle lively;
    lively.browPitchGain = 0.5;
    lively.browEnergyGain = 0.2;
    lively.browAccent = 0.6;
    std::vector<double> brow, gap;
    std::uint64_t seed = 100;
    for (const char* text :
         {"Please pass me the blue bowl of soup.", "Five brave women found the hidden valley.",
          "The bus was full, so we walked home in the rain.", "Mum baked apple pie for the whole family."}) {
        const Track t = animate(speak(text), lively, seed++);
        brow.insert(brow.end(), t.brow.begin(), t.brow.end());
        gap.insert(gap.end(), t.lipGap.begin(), t.lipGap.end());
    }
    EXPECT_GT(stddev(brow), 0.0005);  // the brows do move (> 0.5 mm)
    EXPECT_GT(stddev(gap), 0.003);
    EXPECT_LT(std::abs(pearson(brow, gap)), 0.3);
}

TEST(TalkingStyle, BlinkRateFollowsTheStyle) {
    const Utterance u = speak(
        "The moon was bright above the quiet farm, and the boat moved slowly past the pier, "
        "while the old fisherman sang softly to the gulls.");
    const std::size_t frames = framesFor(u.samples.size(), u.sampleRate, 30.0);
    auto countBlinks = [&](double rate) {
        TalkingStyle s;
        s.blinkRate = rate;
        Rng rng(7);
        const auto c = animateUtterance(u, s, 30.0, frames, rng);
        int blinks = 0;
        for (std::size_t f = 1; f < c.size(); ++f) blinks += c[f].blinkLeft > 0.8 && c[f - 1].blinkLeft <= 0.8;
        return blinks;
    };
    const int rare = countBlinks(4.0), frequent = countBlinks(40.0);
    EXPECT_GE(rare, 1);  // at least at the end of the utterance
    EXPECT_GE(frequent, rare + 2);
}

TEST(TalkingStyle, BlinksFallInThePausesOfTheAudio) {
    // A speaker who rarely blinks in running speech: every blink belongs to a pause, so it starts
    // while the audio is silent.
    const Utterance u = speak("The moon was bright above the quiet farm, and the boat moved slowly past the pier.");
    const std::size_t frames = framesFor(u.samples.size(), u.sampleRate, 30.0);
    TalkingStyle s;
    s.blinkRate = 1.0;
    Rng rng(3);
    const auto c = animateUtterance(u, s, 30.0, frames, rng);
    const Prosody prosody = analyseProsody(u.samples, u.sampleRate, 30.0, frames);
    int blinks = 0;
    for (std::size_t f = 1; f < c.size(); ++f) {
        if (!(c[f].blinkLeft > 0.5 && c[f - 1].blinkLeft <= 0.5)) continue;
        ++blinks;
        bool silentBefore = false;  // the pause began at most 0.25 s before the lids half close
        for (std::size_t g = f >= 8 ? f - 8 : 0; g <= f; ++g) silentBefore |= prosody.energyDb[g] < -40.0;
        EXPECT_TRUE(silentBefore) << "blink at frame " << f;
    }
    EXPECT_GE(blinks, 1);
}

TEST(TalkingStyle, EmphasisRaisesOrFrownsTheBrowsByTheStyle) {
    const Utterance u = speak("I said the BLUE one, not the red one, and I meant it!");
    const std::size_t frames = framesFor(u.samples.size(), u.sampleRate, 30.0);
    auto peak = [&](double accent, double share, double RigControls::*control) {
        TalkingStyle s;
        s.browPitchGain = s.browEnergyGain = 0;
        s.restingBrow = 0;
        s.browAccent = accent;
        s.frownShare = share;
        Rng rng(1);
        double best = 0;
        for (const RigControls& c : animateUtterance(u, s, 30.0, frames, rng)) best = std::max(best, c.*control);
        return best;
    };
    EXPECT_NEAR(peak(0.0, 0.0, &RigControls::browRaise), 0.0, 1e-12);
    EXPECT_GT(peak(0.6, 0.0, &RigControls::browRaise), 0.45);  // an accent was found and raised the brows
    EXPECT_NEAR(peak(0.6, 0.0, &RigControls::browRaise) / peak(0.3, 0.0, &RigControls::browRaise), 2.0, 0.2);
    EXPECT_NEAR(peak(0.6, 0.0, &RigControls::browFrown), 0.0, 1e-12);
    EXPECT_GT(peak(0.6, 0.5, &RigControls::browFrown), 0.2);  // a frowner shows the same emphasis as a frown
}
