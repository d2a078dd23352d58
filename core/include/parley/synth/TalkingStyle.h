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
    double mouthAmplitude = 1.0;   // scales jaw and lip excursions
    double asymmetry = 0.0;        // > 0: the speaker's left mouth side moves more
    double sharpness = 1.0;        // articulation: > 1 crisper targets, less coarticulation
    double browPitchGain = 0.3;    // brow raise per standard deviation of (smoothed) pitch
    double browEnergyGain = 0.1;   // brow raise per standard deviation of (slow) loudness
    double browEventRate = 0.25;   // spontaneous brow raises / frowns per second
    double blinkRate = 15.0;       // blinks per minute (Poisson)
    double restingSmile = 0.0;     // resting expression: > 0 smile, < 0 corners down
    double restingBrow = 0.0;      // resting brow height (raise > 0)

    static TalkingStyle random(Rng& rng);
    std::vector<std::pair<std::string, double>> fields() const;
};

}  // namespace parley::synth
