#include "parley/synth/TalkingStyle.h"

#include "parley/synth/Random.h"

namespace parley::synth {

TalkingStyle TalkingStyle::random(Rng& rng) {
    TalkingStyle s;
    s.mouthAmplitude = rng.uniform(0.75, 1.3);
    s.asymmetry = rng.uniform(-0.25, 0.25);
    s.sharpness = rng.uniform(0.75, 1.35);
    s.browPitchGain = rng.uniform(0.05, 0.5);
    s.browEnergyGain = rng.uniform(0.0, 0.2);
    s.browAccent = rng.uniform(0.1, 0.7);
    s.frownShare = rng.uniform(0.0, 0.6);
    s.blinkRate = rng.uniform(8.0, 26.0);
    s.restingSmile = rng.uniform(-0.25, 0.35);
    s.restingBrow = rng.uniform(-0.15, 0.2);
    return s;
}

std::vector<std::pair<std::string, double>> TalkingStyle::fields() const {
    return {{"mouthAmplitude", mouthAmplitude}, {"asymmetry", asymmetry},           {"sharpness", sharpness},
            {"browPitchGain", browPitchGain},   {"browEnergyGain", browEnergyGain}, {"browAccent", browAccent},
            {"frownShare", frownShare},         {"blinkRate", blinkRate},           {"restingSmile", restingSmile},
            {"restingBrow", restingBrow}};
}

}  // namespace parley::synth
