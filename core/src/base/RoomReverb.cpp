// Reverberation from a synthetic room: real rooms' late reverberation is well described by
// exponentially decaying noise (Polack's model), and its two numbers are the ones that matter
// to a listener: how long it rings (RT60) and how strong it is against the direct sound (DRR).
// Measured room responses would need data Parley does not ship.
#include <algorithm>
#include <cmath>
#include <complex>

#include <unsupported/Eigen/FFT>

#include "base/AugmentationRng.h"
#include "parley/base/AudioEffects.h"
#include "parley/base/Error.h"

namespace parley {

std::vector<float> roomImpulseResponse(double rt60, double drrDb, int sampleRate, std::uint64_t seed) {
    if (!(rt60 > 0) || !std::isfinite(rt60) || sampleRate <= 0)
        throw Error("roomImpulseResponse: RT60 and sample rate must be positive");
    const auto length = std::max<std::size_t>(2, std::size_t(std::ceil(rt60 * sampleRate)));
    // The tail starts after a first-reflection gap of 2.5 ms (a wall about 40 cm further away
    // than the talker); before it only the direct path.
    const std::size_t gap = std::min(length - 1, std::size_t(std::lround(0.0025 * sampleRate)));
    std::vector<double> tail(length, 0.0);
    augment::Rng rng(seed);
    // Amplitude falls by 60 dB (a factor 1000) over rt60: exp(-ln(1000) t / rt60).
    const double decay = std::log(1000.0) / (rt60 * sampleRate);
    double energy = 0;
    for (std::size_t i = gap; i < length; ++i) {
        tail[i] = rng.normal() * std::exp(-decay * double(i));
        energy += tail[i] * tail[i];
    }
    const double scale = energy > 0 ? std::sqrt(std::pow(10.0, -drrDb / 10.0) / energy) : 0.0;
    std::vector<float> h(length);
    for (std::size_t i = 0; i < length; ++i) h[i] = float(tail[i] * scale);
    h[0] = 1.f;
    return h;
}

std::vector<float> convolveSameLength(const std::vector<float>& signal, const std::vector<float>& impulse) {
    if (signal.empty() || impulse.empty()) return signal;
    const std::size_t full = signal.size() + impulse.size() - 1;
    std::size_t n = 1;
    while (n < full) n <<= 1;
    // Double precision: a 65536-point float FFT would add noise about 100 dB down, audible to
    // nobody but visible in a bit-exact test of the direct path.
    std::vector<double> a(n, 0.0), b(n, 0.0);
    std::copy(signal.begin(), signal.end(), a.begin());
    std::copy(impulse.begin(), impulse.end(), b.begin());
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> fa, fb;
    fft.fwd(fa, a);
    fft.fwd(fb, b);
    for (std::size_t i = 0; i < fa.size(); ++i) fa[i] *= fb[i];
    std::vector<double> y;
    fft.inv(y, fa);
    std::vector<float> out(signal.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(y[i]);
    return out;
}

}  // namespace parley
