#pragma once
// Training-time augmentation of speech, seeded and reproducible, so a model trained on the
// synthetic corpus hears what real recordings sound like: other levels, noise, rooms, phone
// lines, speaking rates and vocal tract lengths. AugmentationSettings says which effects to use
// and over which ranges (a model config's "augment" key); drawRecipe turns (settings, seed) into
// one concrete AugmentationRecipe; applyRecipe applies it to 16 kHz audio. The same seed gives a
// bit-identical result: every effect draws from its own stream of the seed, so changing one
// effect's probability leaves the others' draws as they were.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/AudioEffects.h"

namespace parley {

struct AugmentationSettings {
    int copies = 0;          // augmented copies per training clip; 0 = augmentation off
    std::uint64_t seed = 0;  // the run's seed, kept so a resumed run rebuilds the same copies
    double gainProbability = 0;
    std::array<double, 2> gainDb{-12, 6};
    double noiseProbability = 0;
    std::array<double, 2> noiseSnrDb{5, 30};
    std::vector<NoiseKind> noiseKinds{NoiseKind::White, NoiseKind::Pink, NoiseKind::Brown, NoiseKind::Babble};
    double reverbProbability = 0;
    std::array<double, 2> rt60{0.15, 0.8};
    std::array<double, 2> drrDb{0, 12};
    double telephoneProbability = 0;
    double speedProbability = 0;
    std::array<double, 2> speed{0.9, 1.1};
    double vtlpProbability = 0;
    std::array<double, 2> vtlp{0.9, 1.1};
    // Two effects on the log-mel features rather than the audio, drawn anew for every crop a
    // training step sees (clean clip or copy), so no two steps hear the same channel: a
    // microphone's colouring (a spectral tilt and three smooth peaks or dips) and frequency
    // masks (SpecAugment, Park et al. 2019), which keep the encoder from leaning on a narrow
    // band of the synthetic voices' spectra. Mel encoders only; off unless augmentation is on.
    double colourProbability = 0;
    std::array<double, 2> colourDb{-6, 6};         // the gain of each peak or dip
    std::array<double, 2> tiltDbPerOctave{-3, 3};  // about 1 kHz
    double maskProbability = 0;
    std::array<double, 2> maskBins{1, 8};  // the width of each of two masks, in mel bins
    bool spectralEffects() const { return enabled() && (colourProbability > 0 || maskProbability > 0); }

    bool enabled() const { return copies > 0; }
    // "off" (no copies) or "real-voices" (every effect, 4 copies). Throws Error for other names.
    static AugmentationSettings preset(const std::string& name);
    static bool isPresetName(const std::string& name);
    void validate() const;  // throws parley::Error naming the setting out of range
};

// One drawn augmentation. Neutral values (0 dB, no noise, rt60 0, speed 1, vtlp 1) mean "off".
struct AugmentationRecipe {
    std::uint64_t seed = 0;  // for the noise and impulse-response samples
    double gainDb = 0;
    NoiseKind noise = NoiseKind::None;
    double snrDb = 0;
    double rt60 = 0;  // 0 = no reverberation
    double drrDb = 0;
    bool telephone = false;
    double speed = 1;              // already quantised (quantisedSpeed)
    double vtlp = 1;               // the mel filterbank's frequency warp; the encoder applies it
    std::string describe() const;  // "gain -3.2 dB, pink noise 12.0 dB, ..." for logs
};

// The seed of copy `copy` of training clip `clip` in a run seeded `runSeed` (SplitMix64 mixing).
std::uint64_t augmentationSeed(std::uint64_t runSeed, std::uint64_t clip, std::uint64_t copy);

AugmentationRecipe drawRecipe(const AugmentationSettings& settings, std::uint64_t seed);

// Speed, room, noise, telephone line, level, in that order (a talker in a room, picked up with
// the room's noise, sent down a phone line, recorded at some level), then clamped to [-1, 1].
// `babbleSources` are other clips' 16 kHz audio for babble noise (pink noise without them).
// The vocal tract warp is not applied here: it belongs to the mel filterbank.
std::vector<float> applyRecipe(const std::vector<float>& mono16k, const AugmentationRecipe& recipe,
                               const std::vector<const std::vector<float>*>& babbleSources = {});

}  // namespace parley
