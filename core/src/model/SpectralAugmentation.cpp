#include "model/SpectralAugmentation.h"

#include <algorithm>
#include <cmath>

#include "base/AugmentationRng.h"
#include "model/MelSpectrogram.h"

namespace parley::model {

namespace {

enum Stream : std::uint64_t { kColour = 1, kMask };

}  // namespace

SpectralRecipe drawSpectralRecipe(const AugmentationSettings& s, std::uint64_t seed, int bins) {
    using augment::Rng;
    using augment::stream;
    SpectralRecipe r;
    // Each stream draws its chance first and then always the same count, as drawRecipe does.
    Rng colour(stream(seed, kColour));
    if (colour.chance(s.colourProbability)) {
        r.tiltDbPerOctave = colour.uniform(s.tiltDbPerOctave[0], s.tiltDbPerOctave[1]);
        for (int k = 0; k < 3; ++k) {
            SpectralRecipe::Bump b;
            b.centreBin = colour.uniform(0, bins);
            b.widthBins = colour.uniform(2, 10);
            b.gainDb = colour.uniform(s.colourDb[0], s.colourDb[1]);
            r.bumps.push_back(b);
        }
    }
    Rng mask(stream(seed, kMask));
    if (mask.chance(s.maskProbability)) {
        for (int k = 0; k < 2; ++k) {
            const int width = std::clamp(int(std::lround(mask.uniform(s.maskBins[0], s.maskBins[1]))), 1, bins);
            const int first = int(mask.index(std::size_t(bins - width + 1)));
            r.masks.emplace_back(first, width);
        }
    }
    return r;
}

std::vector<double> colouringDb(const SpectralRecipe& r, int bins) {
    std::vector<double> db(std::size_t(bins), 0.0);
    for (int m = 0; m < bins; ++m) {
        const double hz = std::max(MelSpectrogram::centreFrequency(m, bins, 16000), 50.0);
        double g = r.tiltDbPerOctave * std::log2(hz / 1000.0);
        for (const auto& b : r.bumps) {
            const double z = (m - b.centreBin) / b.widthBins;
            g += b.gainDb * std::exp(-0.5 * z * z);
        }
        db[std::size_t(m)] = g;
    }
    return db;
}

torch::Tensor applySpectralRecipe(const torch::Tensor& logMel, const SpectralRecipe& r) {
    if (r.empty() || logMel.size(1) == 0) return logMel;
    torch::NoGradGuard guard;
    const int bins = int(logMel.size(0));
    const double floor = MelSpectrogram::logFloor();
    const auto silent = logMel <= floor + 1e-3;
    auto x = logMel.clone();
    if (r.colours()) {
        const auto db = colouringDb(r, bins);
        auto curve = torch::empty({bins, 1}, logMel.options());
        auto c = curve.accessor<float, 2>();
        for (int m = 0; m < bins; ++m) c[m][0] = float(db[std::size_t(m)] * std::log(10.0) / 10.0);  // dB -> ln power
        x = torch::where(silent, x, (x + curve).clamp_min(floor));
    }
    for (const auto& [first, width] : r.masks) {
        auto band = x.narrow(0, first, width);  // a view: copy_ writes into x
        const auto heard = silent.narrow(0, first, width).logical_not().to(x.dtype());
        const auto mean = (band * heard).sum(1, /*keepdim=*/true) / heard.sum(1, /*keepdim=*/true).clamp_min(1.0);
        band.copy_(torch::where(heard > 0, mean.expand_as(band), band));
    }
    return x;
}

}  // namespace parley::model
