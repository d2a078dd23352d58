#pragma once
// The feature-domain half of training-time augmentation (AugmentationSettings' colour and mask):
// a recipe drawn from a seed, applied to one crop's (bins, frames) natural-log mel power.
// A linear filter H multiplies a band's power by |H|^2, so a microphone's colouring is an
// added curve in this domain; frames at the spectrogram's floor (digital silence) stay there,
// as a filter leaves silence silent.
#include <cstdint>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "parley/base/AudioAugmentation.h"

namespace parley::model {

struct SpectralRecipe {
    struct Bump {
        double centreBin = 0, widthBins = 1, gainDb = 0;
    };
    double tiltDbPerOctave = 0;
    std::vector<Bump> bumps;
    std::vector<std::pair<int, int>> masks;  // [first, first + width) bins
    bool colours() const { return tiltDbPerOctave != 0 || !bumps.empty(); }
    bool empty() const { return !colours() && masks.empty(); }
};

SpectralRecipe drawSpectralRecipe(const AugmentationSettings& settings, std::uint64_t seed, int bins);

// The colouring in dB for each of `bins` mel bins of 16 kHz audio (for tests and plots).
std::vector<double> colouringDb(const SpectralRecipe& recipe, int bins);

// (bins, frames) log-mel -> the same shape, coloured and masked. A masked band holds its mean
// over the crop's frames: its level stays plausible, its time course is gone.
torch::Tensor applySpectralRecipe(const torch::Tensor& logMel, const SpectralRecipe& recipe);

}  // namespace parley::model
