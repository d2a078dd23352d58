#pragma once
// A synthetic speaker's talking style: the speech-independent factors that modulate a whole
// clip (the paper's "composite" nature) and the upper-face behaviour that runs independently of
// the jaw (the "regional" nature).
#include <string>
#include <utility>
#include <vector>

namespace parley::synth {

class Rng;

struct TalkingStyle {
    double mouthAmplitude = 1.0;  // scales jaw and lip excursions
    double asymmetry = 0.0;       // > 0: the speaker's left mouth side moves more
    double sharpness = 1.0;       // articulation: > 1 crisper targets, less coarticulation
    double browPitchGain = 0.3;   // brow raise per standard deviation of (smoothed) pitch
    double browEnergyGain = 0.1;  // brow raise per standard deviation of (slow) loudness
    double browAccent = 0.35;     // brow motion on each pitch accent (emphasis)
    double frownShare = 0.2;      // share of that emphasis shown as a frown instead of a raise
    double blinkRate = 15.0;      // blinks per minute in running speech (besides those at pauses)
    double restingSmile = 0.0;    // resting expression: > 0 smile, < 0 corners down
    double restingBrow = 0.0;     // resting brow height (raise > 0)

    static TalkingStyle random(Rng& rng);
    std::vector<std::pair<std::string, double>> fields() const;
};

}  // namespace parley::synth
