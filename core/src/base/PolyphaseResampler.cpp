#include "base/PolyphaseResampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "parley/base/Error.h"

namespace parley {
namespace {

// The kernel of every output sample. Sixteen running sums in a fixed order: the compiler turns
// them into vector registers, and the result does not depend on the chunking of the input.
// On GCC x86-64 the function is built for AVX-512, AVX2 and the baseline, picked at load time,
// since Debian's packages target the baseline.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
float dot(const float* a, const float* b, int n) {
    float acc[16] = {};
    for (int i = 0; i < n; i += 16)
        for (int j = 0; j < 16; ++j) acc[j] += a[i + j] * b[i + j];
    float sum = 0.f;
    for (float v : acc) sum += v;
    return sum;
}

bool whole(double rate) { return rate > 0 && rate < 1e9 && std::floor(rate) == rate; }

// I0 by its power series, which converges in a few dozen terms for a Kaiser window's beta
// (about 10); std::cyl_bessel_i took most of a bank's 36 ms for 44.1 kHz.
double besselI0(double x) {
    const double q = x * x / 4;
    double term = 1, sum = 1;
    for (int k = 1; k < 200 && term > 1e-17 * sum; ++k) {
        term *= q / (double(k) * double(k));
        sum += term;
    }
    return sum;
}

// The bank's shape for a conversion: the reduced ratio and the taps per phase that Kaiser's
// formula asks for (stopband from the lower rate's Nyquist, passband to design.passband of it).
struct Shape {
    std::int64_t up = 0, down = 0, perPhase = 0;
    double pass = 0, stop = 0;  // in cycles per upsampled sample
};

Shape shapeOf(double fromRate, double toRate, const PolyphaseResampler::Design& design) {
    Shape s;
    const auto from = std::int64_t(fromRate), to = std::int64_t(toRate);
    const std::int64_t g = std::gcd(from, to);
    s.up = to / g;
    s.down = from / g;
    const double upRate = fromRate * double(s.up), nyquist = std::min(fromRate, toRate) / 2;
    s.stop = nyquist / upRate;
    s.pass = design.passband * nyquist / upRate;
    const auto length = std::int64_t(std::ceil((design.attenuationDb - 7.95) / (14.36 * (s.stop - s.pass)))) + 1;
    s.perPhase = (length + s.up - 1) / s.up;
    return s;
}

}  // namespace

bool PolyphaseResampler::supports(double fromRate, double toRate) {
    if (!whole(fromRate) || !whole(toRate)) return false;
    const Shape s = shapeOf(fromRate, toRate, Design{});
    return s.up <= kMaxUp && s.up * s.perPhase <= kMaxCoefficients;
}

PolyphaseResampler::PolyphaseResampler(double fromRate, double toRate, Design design) {
    if (!supports(fromRate, toRate))
        throw Error("polyphase resampler: no small ratio from " + std::to_string(fromRate) + " Hz to " +
                    std::to_string(toRate) + " Hz");
    const Shape shape = shapeOf(fromRate, toRate, design);
    up_ = shape.up;
    down_ = shape.down;
    const std::int64_t perPhase = shape.perPhase;
    taps_ = int((perPhase + 15) / 16 * 16);  // whole vectors; the extra taps are zero

    // A Kaiser-windowed sinc at the upsampled rate, cut off between passband and stopband.
    const double a = design.attenuationDb;
    const double beta = a > 50 ? 0.1102 * (a - 8.7) : 0.5842 * std::pow(a - 21, 0.4) + 0.07886 * (a - 21);
    std::int64_t odd = perPhase * up_;
    if (odd % 2 == 0) --odd;  // an odd length puts the centre on a sample
    delay_ = (odd - 1) / 2;
    const double cutoff = (shape.pass + shape.stop) / 2, norm = besselI0(beta);
    std::vector<double> h(std::size_t(perPhase * up_), 0.0);
    for (std::int64_t j = 0; j < odd; ++j) {
        const double t = double(j - delay_);
        const double x = 2 * cutoff * t;
        const double sinc = t == 0 ? 1.0 : std::sin(M_PI * x) / (M_PI * x);
        const double r = t / double(delay_);
        h[std::size_t(j)] = 2 * cutoff * sinc * besselI0(beta * std::sqrt(std::max(0.0, 1 - r * r))) / norm;
    }

    // Phase p's tap for the input m places before the newest is h[p + m * up]; stored oldest
    // first, each phase scaled to a gain of exactly one at DC.
    bank_.assign(std::size_t(up_) * std::size_t(taps_), 0.f);
    for (std::int64_t p = 0; p < up_; ++p) {
        float* phase = bank_.data() + std::size_t(p) * std::size_t(taps_);
        double sum = 0;
        for (std::int64_t m = 0; m < perPhase; ++m) sum += h[std::size_t(p + m * up_)];
        for (std::int64_t m = 0; m < perPhase; ++m) phase[taps_ - 1 - m] = float(h[std::size_t(p + m * up_)] / sum);
    }
    history_.assign(std::size_t(taps_ - 1), 0.f);
    base_ = -(taps_ - 1);
}

void PolyphaseResampler::produce(std::vector<float>& out, std::int64_t available, std::int64_t limit) {
    for (; produced_ < limit; ++produced_) {
        const std::int64_t newest = lastInputFor(produced_);
        if (newest >= available) break;
        const std::int64_t phase = (produced_ * down_ + delay_) % up_;
        const float* x = history_.data() + (newest - taps_ + 1 - base_);
        out.push_back(dot(bank_.data() + std::size_t(phase) * std::size_t(taps_), x, taps_));
    }
    // Drop the input no later output reads, in large steps so the erase stays linear overall.
    const std::int64_t oldest = lastInputFor(produced_) - taps_ + 1;
    const std::int64_t spare = std::min<std::int64_t>(oldest - base_, std::int64_t(history_.size()));
    if (spare > 0 && spare * 2 >= std::int64_t(history_.size())) {
        history_.erase(history_.begin(), history_.begin() + spare);
        base_ += spare;
    }
}

void PolyphaseResampler::process(const float* in, std::size_t count, std::vector<float>& out) {
    if (count == 0) return;
    history_.insert(history_.end(), in, in + count);
    received_ += std::int64_t(count);
    produce(out, received_, std::numeric_limits<std::int64_t>::max());
}

void PolyphaseResampler::flush(std::vector<float>& out) {
    const std::int64_t total = (received_ * up_ + down_ - 1) / down_;
    if (produced_ >= total) return;
    // The filter's tail: zeros after the last sample, as many as the last output reads.
    const std::int64_t end = base_ + std::int64_t(history_.size());
    const std::int64_t needed = lastInputFor(total - 1) + 1;
    if (needed > end) history_.insert(history_.end(), std::size_t(needed - end), 0.f);
    produce(out, std::max(needed, end), total);
}

}  // namespace parley
