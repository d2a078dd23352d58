#include "parley/synth/FaceAnimator.h"

#include <algorithm>
#include <cmath>

#include "UpperFaceEvents.h"
#include "parley/synth/Coarticulation.h"
#include "parley/synth/Prosody.h"
#include "parley/synth/Random.h"

namespace parley::synth {

namespace {

// Standardises a series to zero mean, unit deviation (zero if it is constant).
std::vector<double> standardise(std::vector<double> x) {
    if (x.empty()) return x;
    double mean = 0, var = 0;
    for (double v : x) mean += v;
    mean /= x.size();
    for (double v : x) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / x.size());
    for (double& v : x) v = sd > 1e-9 ? (v - mean) / sd : 0.0;
    return x;
}

// Pitch in semitones with unvoiced gaps bridged linearly, so smoothing sees a contour.
std::vector<double> pitchContour(const std::vector<double>& f0) {
    std::vector<double> st(f0.size(), 0.0);
    long last = -1;
    for (std::size_t i = 0; i < f0.size(); ++i) {
        if (f0[i] <= 0) continue;
        st[i] = 12.0 * std::log2(f0[i] / 100.0);
        if (last >= 0)
            for (std::size_t j = last + 1; j < i; ++j)
                st[j] = st[last] + (st[i] - st[last]) * double(j - last) / double(i - last);
        else
            for (std::size_t j = 0; j < i; ++j) st[j] = st[i];
        last = long(i);
    }
    if (last >= 0)
        for (std::size_t j = last + 1; j < st.size(); ++j) st[j] = st[last];
    return st;
}

// A smooth bump: raised-cosine attack, hold, raised-cosine release (seconds).
double bump(double t, double start, double attack, double hold, double release) {
    const double u = t - start;
    if (u <= 0 || u >= attack + hold + release) return 0.0;
    if (u < attack) return 0.5 - 0.5 * std::cos(M_PI * u / attack);
    if (u < attack + hold) return 1.0;
    return 0.5 + 0.5 * std::cos(M_PI * (u - attack - hold) / release);
}

}  // namespace

std::size_t framesFor(std::size_t samples, int sampleRate, double fps) {
    return std::max<std::size_t>(1, std::size_t(std::ceil(double(samples) * fps / sampleRate - 1e-9)));
}

std::vector<RigControls> animateUtterance(const Utterance& u, const TalkingStyle& style, double fps, std::size_t frames,
                                          Rng& rng) {
    const auto mouth = coarticulate(u.phonemes, u.sampleRate, fps, frames, style.sharpness);
    const Prosody prosody = analyseProsody(u.samples, u.sampleRate, fps, frames);
    const auto pitch = standardise(smoothSeries(pitchContour(prosody.f0), 0.25 * fps));
    const auto loudness = standardise(smoothSeries(prosody.energyDb, 0.5 * fps));

    // Upper-face events, timed by the audio (see UpperFaceEvents.h); the rng only varies each
    // event's size a little, as no two blinks or raises are quite alike.
    struct Event {
        double start, attack, hold, release, amount;
    };
    std::vector<Event> accents, blinks;
    const auto accentPitch = standardise(smoothSeries(pitchContour(prosody.f0), 0.08 * fps));
    for (int peak : findPitchAccents(accentPitch, prosody, fps))
        accents.push_back({peak / fps - 0.15, 0.15, 0.2, 0.35, style.browAccent * rng.uniform(0.9, 1.1)});
    const double interval = style.blinkRate > 0 ? 60.0 / style.blinkRate : 1e9;
    for (double t : findBlinkOnsets(prosody, findPauses(prosody, fps), fps, interval, 0.08))
        blinks.push_back({t, 0.07, 0.04, 0.16, rng.uniform(0.92, 1.0)});
    const double blinkSkew = rng.uniform(-0.05, 0.05);

    const double amp = style.mouthAmplitude;
    std::vector<RigControls> out(frames);
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = f / fps;
        RigControls& c = out[f];
        const MouthFrame& m = mouth[f];
        c.jawOpen = amp * m[kJaw];
        c.lipRound = amp * m[kRound];
        c.lipStretch = amp * m[kStretch];
        c.lipPress = m[kPress];  // a contact, not an excursion: the style does not scale it
        c.lowerLipTuck = std::min(1.2, amp * m[kTuck]);
        c.upperLipRaise = amp * m[kUpperRaise];
        c.mouthAsymmetry = style.asymmetry;
        c.smile = style.restingSmile;
        double brow =
            style.restingBrow + 0.35 * style.browPitchGain * pitch[f] + 0.35 * style.browEnergyGain * loudness[f];
        double frown = 0;
        for (const Event& e : accents) {
            const double b = e.amount * bump(t, e.start, e.attack, e.hold, e.release);
            brow += (1 - style.frownShare) * b;
            frown += style.frownShare * b;
        }
        c.browRaise = std::clamp(brow, -0.6, 1.2);
        c.browFrown = std::min(1.0, frown);
        double blink = 0;
        for (const Event& e : blinks) blink = std::max(blink, e.amount * bump(t, e.start, e.attack, e.hold, e.release));
        c.blinkLeft = std::min(1.0, blink * (1 + blinkSkew));
        c.blinkRight = std::min(1.0, blink * (1 - blinkSkew));
    }
    return out;
}

}  // namespace parley::synth
