// Level and additive noise. Noise is generated, not recorded: white, pink and brown cover the
// broadband hums and hisses of real rooms and microphones; babble (other voices) is the noise
// that is hardest for a speech model, because it looks like speech.
#include <algorithm>
#include <cmath>

#include "base/AugmentationRng.h"
#include "parley/base/AudioEffects.h"
#include "parley/base/Error.h"

namespace parley {

double rmsOf(const std::vector<float>& samples) {
    if (samples.empty()) return 0.0;
    double sum = 0;
    for (float s : samples) sum += double(s) * s;
    return std::sqrt(sum / double(samples.size()));
}

void applyGainDb(std::vector<float>& samples, double db) {
    const float g = float(std::pow(10.0, db / 20.0));
    for (float& s : samples) s *= g;
}

namespace {

void normaliseToUnitRms(std::vector<float>& x) {
    const double r = rmsOf(x);
    if (r > 0)
        for (float& s : x) s = float(s / r);
}

}  // namespace

std::vector<float> coloredNoise(NoiseKind kind, std::size_t count, std::uint64_t seed) {
    augment::Rng rng(seed);
    std::vector<double> white(count);
    for (double& w : white) w = rng.normal();
    std::vector<float> out(count);
    switch (kind) {
        case NoiseKind::White:
            for (std::size_t i = 0; i < count; ++i) out[i] = float(white[i]);
            break;
        case NoiseKind::Pink: {
            // Paul Kellet's refined filter: a sum of first-order lowpasses, within 0.05 dB of
            // -3 dB/octave from 10 Hz up to about a quarter of the sample rate.
            double b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0, b6 = 0;
            for (std::size_t i = 0; i < count; ++i) {
                const double w = white[i];
                b0 = 0.99886 * b0 + w * 0.0555179;
                b1 = 0.99332 * b1 + w * 0.0750759;
                b2 = 0.96900 * b2 + w * 0.1538520;
                b3 = 0.86650 * b3 + w * 0.3104856;
                b4 = 0.55000 * b4 + w * 0.5329522;
                b5 = -0.7616 * b5 - w * 0.0168980;
                out[i] = float(b0 + b1 + b2 + b3 + b4 + b5 + b6 + w * 0.5362);
                b6 = w * 0.115926;
            }
            break;
        }
        case NoiseKind::Brown: {
            // A leaky integrator (-6 dB/octave above ~5 Hz) rather than a pure one, whose random walk
            // would drift without bound; the mean is removed so no DC offset is added to the speech.
            double b = 0, mean = 0;
            for (std::size_t i = 0; i < count; ++i) {
                b = 0.998 * b + 0.05 * white[i];
                out[i] = float(b);
                mean += b;
            }
            mean /= double(std::max<std::size_t>(1, count));
            for (float& s : out) s = float(s - mean);
            break;
        }
        case NoiseKind::None:
        case NoiseKind::Babble: throw Error("coloredNoise: " + noiseKindName(kind) + " is not a noise colour");
    }
    normaliseToUnitRms(out);
    return out;
}

std::vector<float> babbleNoise(const std::vector<const std::vector<float>*>& sources, std::size_t count, int talkers,
                               std::uint64_t seed) {
    std::vector<const std::vector<float>*> usable;
    for (const auto* s : sources)
        if (s && rmsOf(*s) > 0) usable.push_back(s);
    if (usable.empty() || talkers < 1) return coloredNoise(NoiseKind::Pink, count, seed);
    augment::Rng rng(seed);
    std::vector<float> out(count, 0.f);
    for (int t = 0; t < talkers; ++t) {
        const std::vector<float>& voice = *usable[rng.index(usable.size())];
        // Each talker at its own unit level so one loud clip does not make the babble one voice.
        const double scale = 1.0 / rmsOf(voice);
        std::size_t at = rng.index(voice.size());
        for (std::size_t i = 0; i < count; ++i) {
            out[i] += float(voice[at] * scale);
            if (++at == voice.size()) at = 0;
        }
    }
    normaliseToUnitRms(out);
    return out;
}

std::vector<float> addNoiseAtSnr(const std::vector<float>& signal, const std::vector<float>& noise, double snrDb) {
    const double ps = rmsOf(signal), pn = rmsOf(noise);
    if (ps == 0 || pn == 0 || signal.empty()) return signal;
    const double scale = ps / pn * std::pow(10.0, -snrDb / 20.0);
    std::vector<float> out(signal);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += float(scale * noise[i % noise.size()]);
    return out;
}

}  // namespace parley
