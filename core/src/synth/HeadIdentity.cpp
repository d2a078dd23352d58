#include "parley/synth/HeadIdentity.h"

#include "parley/synth/Random.h"

namespace parley::synth {

HeadIdentity HeadIdentity::random(Rng& rng) {
    HeadIdentity id;
    id.faceWidth = rng.clippedNormal(1.0, 0.05);
    id.faceHeight = rng.clippedNormal(1.0, 0.05);
    id.jawWidth = rng.clippedNormal(1.0, 0.07);
    id.chinLength = rng.clippedNormal(1.0, 0.07);
    id.noseLength = rng.clippedNormal(1.0, 0.08);
    id.noseWidth = rng.clippedNormal(1.0, 0.09);
    id.noseProjection = rng.clippedNormal(1.0, 0.05);
    id.lipThickness = rng.clippedNormal(1.0, 0.12);
    id.mouthWidth = rng.clippedNormal(1.0, 0.06);
    id.browHeight = rng.clippedNormal(0.0, 0.25);
    id.eyeSpacing = rng.clippedNormal(1.0, 0.04);
    id.eyeSize = rng.clippedNormal(1.0, 0.05);
    id.cheekFullness = rng.clippedNormal(1.0, 0.1);
    return id;
}

std::vector<std::pair<std::string, double>> HeadIdentity::fields() const {
    return {{"faceWidth", faceWidth},           {"faceHeight", faceHeight},     {"jawWidth", jawWidth},
            {"chinLength", chinLength},         {"noseLength", noseLength},     {"noseWidth", noseWidth},
            {"noseProjection", noseProjection}, {"lipThickness", lipThickness}, {"mouthWidth", mouthWidth},
            {"browHeight", browHeight},         {"eyeSpacing", eyeSpacing},     {"eyeSize", eyeSize},
            {"cheekFullness", cheekFullness}};
}

}  // namespace parley::synth
