#pragma once
// Lip metrics of an animation against the phone timings of its audio: does the mouth do what
// each phone needs, and does it rest when nobody speaks. They need no ground-truth motion, so
// they measure a model on any recording; on the synthetic corpus (exact timings, ground-truth
// motion) the same numbers for the ground truth are the target.
//
// Per frame t (time t / fps) the tracks of LipGeometry.h: lip gap g, mouth width w, jaw opening
// j; the template (rest pose) gives g0, w0, j0.
//  * Speech frames: inside a phone span that is not silence. Silent frames: inside a "sil" span
//    or outside every span, and at least `silenceGuard` seconds from every speech phone (lips
//    move before a phrase starts and after it ends; that is coarticulation, not resting).
//  * Over speech frames: the range R(x) = p95(x) - p5(x) and the median med(x), for g and w.
//  * A phone's window: the frames whose time lies in [start - 1/fps, end + 1/fps] (the span
//    +-1 frame), at least the one frame nearest the span's middle.
//  * closed reference c = min(g0, p5(g)): the template's gap when the model's lips reach it,
//    else the lowest the sequence's lips get (a template with parted lips must not make
//    "closed" unreachable).
//
// The metrics, each over every phone of its class (PhoneClass.h) in the clip:
//  * bilabialClosure (p b m): the fraction whose window reaches min g <= c + closedFraction R(g).
//  * closedElsewhere: the fraction of speech frames outside every p b m and f v window whose
//    gap is as closed as bilabialClosure asks, g <= c + closedFraction R(g). Closure alone
//    rewards a mouth that stays shut; this is its false-alarm side (frames, not phones).
//  * labiodentalContact (f v): min g <= c + labiodentalFraction R(g) in the window: the lower
//    lip rises to (nearly) the upper lip and teeth.
//  * rounding (uw w ow): min w < med(w) - marginFraction R(w): the mouth narrows.
//  * openVowelAperture (aa ae ao aw ay): max g > med(g) + marginFraction R(g).
//  * envelopeCorrelation: Pearson correlation over all frames of g with the loudness envelope
//    (LoudnessEnvelope.h).
//  * silenceLipOpening: mean over silent frames of max(0, g - g0) / (p95(g) - g0): how far the
//    lips stand open when nobody speaks, as a fraction of how far speech opens them from the
//    template (issue 11's goal: under 0.15). Normalised by the opening from rest, not by R: a
//    jaw rarely closes fully in running speech, so p5(j) sits well above j0 and R(j) would
//    make a small offset look large.
//  * silenceJawOpening: the same for the jaw, max(0, j - j0) / (p95(j) - j0).
// A metric with nothing to measure (no phone of the class, no silent frame, no motion) is NaN.
#include <cmath>
#include <cstddef>
#include <vector>

#include "parley/speech/LipGeometry.h"
#include "parley/speech/PhoneTiming.h"

namespace parley::speech {

struct LipMetricsOptions {
    double closedFraction = 0.10;
    double labiodentalFraction = 0.30;
    double marginFraction = 0.10;
    double silenceGuard = 0.10;  // seconds
};

struct RateMetric {
    std::size_t hits = 0, count = 0;
    double rate() const { return count ? double(hits) / double(count) : std::nan(""); }
};

struct LipMetricsReport {
    RateMetric bilabialClosure, labiodentalContact, rounding, openVowelAperture;
    RateMetric closedElsewhere;  // counts frames
    double envelopeCorrelation = std::nan("");
    double silenceLipOpening = std::nan("");
    double silenceJawOpening = std::nan("");
    std::size_t frames = 0, speechFrames = 0, silentFrames = 0;
    std::size_t clips = 1;
    double gapRange = 0;  // R(g), data units
};

// `rest`: the template's positions (3N). `envelope`: one value per frame (loudnessEnvelope());
// frames beyond either the sequence or the envelope are not used. Throws parley::Error for a
// sequence whose topology does not fit the geometry.
LipMetricsReport computeLipMetrics(const VertexSequence& sequence, const std::vector<float>& rest,
                                   const LipGeometry& geometry, const std::vector<PhoneSpan>& phones,
                                   const std::vector<double>& envelope, const LipMetricsOptions& options = {});
// The same on tracks already measured (what the tests build by hand).
LipMetricsReport computeLipMetrics(const LipTracks& tracks, const LipTracks& rest, const std::vector<PhoneSpan>& phones,
                                   const std::vector<double>& envelope, const LipMetricsOptions& options = {});

// Pools clips: rates over all their phones, silence openings weighted by silent frames,
// the correlation as the mean of the clips' (each clip's loudness scale differs).
LipMetricsReport combineLipMetrics(const std::vector<LipMetricsReport>& clips);

// Pearson correlation of the first min(a, b) values; NaN when either is constant.
double pearson(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace parley::speech
