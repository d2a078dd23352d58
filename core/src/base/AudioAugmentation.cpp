// Drawing and applying augmentation recipes. Which effects a copy gets and their parameters
// come from per-effect streams of the copy's seed (see AugmentationRng.h), and every sample
// of noise and reverberation from a seed stored in the recipe, so (settings, seed) alone fix
// the augmented audio bit for bit.
#include "parley/base/AudioAugmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/AugmentationRng.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"

namespace parley {

namespace {

enum Stream : std::uint64_t { kGain = 1, kNoise, kReverb, kTelephone, kSpeed, kVtlp, kSamples };

bool validRange(const std::array<double, 2>& r) { return std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] <= r[1]; }

}  // namespace

bool AugmentationSettings::isPresetName(const std::string& name) { return name == "off" || name == "real-voices"; }

AugmentationSettings AugmentationSettings::preset(const std::string& name) {
    AugmentationSettings s;
    if (name == "off") return s;
    if (name == "real-voices") {
        // Every effect, each on a part of the copies, so a copy is usually changed in two or
        // three ways and the clean clip (always one of the choices) stays in the mix. Ranges
        // are those of the speech-recognition literature (Ko et al. 2015 for speed, Jaitly &
        // Hinton 2013 for VTLP, 5-30 dB SNR, RT60 of living rooms to halls).
        s.copies = 4;
        s.gainProbability = 0.8;
        s.noiseProbability = 0.5;
        s.reverbProbability = 0.4;
        s.telephoneProbability = 0.15;
        s.speedProbability = 0.5;
        s.vtlpProbability = 0.6;
        return s;
    }
    throw Error("unknown augmentation preset '" + name + "' (expected off or real-voices)");
}

void AugmentationSettings::validate() const {
    auto need = [](bool ok, const std::string& what) {
        if (!ok) throw Error("augment: " + what);
    };
    need(copies >= 0 && copies <= 64, "copies must be in [0, 64]");
    for (double p : {gainProbability, noiseProbability, reverbProbability, telephoneProbability, speedProbability,
                     vtlpProbability, colourProbability, maskProbability})
        need(p >= 0 && p <= 1, "probabilities must be in [0, 1]");
    need(validRange(gainDb) && gainDb[0] >= -60 && gainDb[1] <= 20, "gain_db must be a range within [-60, 20]");
    need(validRange(noiseSnrDb) && noiseSnrDb[0] >= -10, "noise_snr_db must be a range from -10 dB up");
    need(noiseProbability == 0 || !noiseKinds.empty(), "noise_kinds is empty");
    for (NoiseKind k : noiseKinds) need(k != NoiseKind::None, "noise_kinds cannot hold 'none'");
    need(validRange(rt60) && rt60[0] > 0 && rt60[1] <= 3, "reverb_rt60 must be a range within (0, 3] s");
    need(validRange(drrDb), "reverb_drr_db must be a range");
    need(validRange(speed) && speed[0] >= 0.5 && speed[1] <= 2, "speed must be a range within [0.5, 2]");
    need(validRange(vtlp) && vtlp[0] >= 0.7 && vtlp[1] <= 1.3, "vtlp must be a range within [0.7, 1.3]");
    need(validRange(colourDb) && colourDb[0] >= -20 && colourDb[1] <= 20, "colour.db must be a range within [-20, 20]");
    need(validRange(tiltDbPerOctave) && tiltDbPerOctave[0] >= -12 && tiltDbPerOctave[1] <= 12,
         "colour.tilt_db must be a range within [-12, 12] dB per octave");
    need(validRange(maskBins) && maskBins[0] >= 1 && maskBins[1] <= 40, "mask.bins must be a range within [1, 40]");
}

std::string noiseKindName(NoiseKind kind) {
    switch (kind) {
        case NoiseKind::None: return "none";
        case NoiseKind::White: return "white";
        case NoiseKind::Pink: return "pink";
        case NoiseKind::Brown: return "brown";
        case NoiseKind::Babble: return "babble";
    }
    return "none";
}

NoiseKind noiseKindFromName(const std::string& name) {
    for (NoiseKind k : {NoiseKind::None, NoiseKind::White, NoiseKind::Pink, NoiseKind::Brown, NoiseKind::Babble})
        if (noiseKindName(k) == name) return k;
    throw Error("unknown noise kind '" + name + "' (expected white, pink, brown or babble)");
}

std::uint64_t augmentationSeed(std::uint64_t runSeed, std::uint64_t clip, std::uint64_t copy) {
    using augment::splitmix;
    return splitmix(splitmix(splitmix(runSeed ^ 0xa0761d6478bd642fULL) ^ clip) ^ (copy * 0x9e3779b97f4a7c15ULL));
}

AugmentationRecipe drawRecipe(const AugmentationSettings& s, std::uint64_t seed) {
    using augment::Rng;
    using augment::stream;
    AugmentationRecipe r;
    r.seed = stream(seed, kSamples);
    // Each stream draws its chance first and its parameters after, always the same count.
    Rng gain(stream(seed, kGain));
    if (gain.chance(s.gainProbability)) r.gainDb = gain.uniform(s.gainDb[0], s.gainDb[1]);
    Rng noise(stream(seed, kNoise));
    if (noise.chance(s.noiseProbability) && !s.noiseKinds.empty()) {
        r.noise = s.noiseKinds[noise.index(s.noiseKinds.size())];
        r.snrDb = noise.uniform(s.noiseSnrDb[0], s.noiseSnrDb[1]);
    }
    Rng reverb(stream(seed, kReverb));
    if (reverb.chance(s.reverbProbability)) {
        r.rt60 = reverb.uniform(s.rt60[0], s.rt60[1]);
        r.drrDb = reverb.uniform(s.drrDb[0], s.drrDb[1]);
    }
    Rng phone(stream(seed, kTelephone));
    r.telephone = phone.chance(s.telephoneProbability);
    Rng speed(stream(seed, kSpeed));
    if (speed.chance(s.speedProbability)) r.speed = quantisedSpeed(speed.uniform(s.speed[0], s.speed[1]));
    Rng vtlp(stream(seed, kVtlp));
    if (vtlp.chance(s.vtlpProbability)) r.vtlp = vtlp.uniform(s.vtlp[0], s.vtlp[1]);
    return r;
}

std::vector<float> applyRecipe(const std::vector<float>& mono16k, const AugmentationRecipe& r,
                               const std::vector<const std::vector<float>*>& babbleSources) {
    using augment::stream;
    std::vector<float> x = r.speed != 1.0 ? speedPerturb(mono16k, r.speed) : mono16k;
    if (r.rt60 > 0)
        x = convolveSameLength(x, roomImpulseResponse(r.rt60, r.drrDb, kModelSampleRate, stream(r.seed, 1)));
    if (r.noise != NoiseKind::None) {
        const std::vector<float> noise = r.noise == NoiseKind::Babble
                                             ? babbleNoise(babbleSources, x.size(), 4, stream(r.seed, 2))
                                             : coloredNoise(r.noise, x.size(), stream(r.seed, 2));
        x = addNoiseAtSnr(x, noise, r.snrDb);
    }
    if (r.telephone) x = telephoneChannel(x);
    if (r.gainDb != 0) applyGainDb(x, r.gainDb);
    for (float& v : x) v = std::clamp(v, -1.f, 1.f);
    return x;
}

std::string AugmentationRecipe::describe() const {
    std::string out;
    char buf[96];
    auto add = [&](const char* text) { out += (out.empty() ? "" : ", ") + std::string(text); };
    if (speed != 1.0) std::snprintf(buf, sizeof buf, "speed x%.4f", speed), add(buf);
    if (vtlp != 1.0) std::snprintf(buf, sizeof buf, "vtlp %.3f", vtlp), add(buf);
    if (rt60 > 0) std::snprintf(buf, sizeof buf, "room RT60 %.2f s DRR %.1f dB", rt60, drrDb), add(buf);
    if (noise != NoiseKind::None)
        std::snprintf(buf, sizeof buf, "%s noise %.1f dB SNR", noiseKindName(noise).c_str(), snrDb), add(buf);
    if (telephone) add("telephone");
    if (gainDb != 0) std::snprintf(buf, sizeof buf, "gain %+.1f dB", gainDb), add(buf);
    return out.empty() ? "clean" : out;
}

}  // namespace parley
