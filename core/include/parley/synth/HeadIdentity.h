#pragma once
// Identity parameters of the procedural head: one set per synthetic speaker, so every speaker has
// a template of its own (same topology, different shape). Ratios are relative to an average
// adult head; offsets are in centimetres.
#include <string>
#include <utility>
#include <vector>

namespace parley::synth {

class Rng;

struct HeadIdentity {
    double faceWidth = 1.0;   // cranium and cheek width
    double faceHeight = 1.0;  // vertical scale of the lower face
    double jawWidth = 1.0;    // mandible width
    double chinLength = 1.0;  // how far the chin reaches down
    double noseLength = 1.0;
    double noseWidth = 1.0;
    double noseProjection = 1.0;  // how far the tip stands out
    double lipThickness = 1.0;
    double mouthWidth = 1.0;
    double browHeight = 0.0;  // cm above the average position
    double eyeSpacing = 1.0;
    double eyeSize = 1.0;
    double cheekFullness = 1.0;

    static HeadIdentity random(Rng& rng);
    // (name, value) pairs in a fixed order, for the corpus description.
    std::vector<std::pair<std::string, double>> fields() const;
};

}  // namespace parley::synth
