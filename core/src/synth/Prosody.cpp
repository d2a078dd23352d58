#include "parley/synth/Prosody.h"

#include <algorithm>
#include <cmath>

namespace parley::synth {

std::vector<double> smoothSeries(const std::vector<double>& x, double sigma) {
    if (sigma <= 0 || x.empty()) return x;
    const int radius = int(std::ceil(3 * sigma));
    std::vector<double> kernel(2 * radius + 1);
    for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
    std::vector<double> out(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        double sum = 0, weight = 0;
        for (int k = -radius; k <= radius; ++k) {
            const long j = long(i) + k;
            if (j < 0 || j >= long(x.size())) continue;
            sum += kernel[k + radius] * x[j];
            weight += kernel[k + radius];
        }
        out[i] = sum / weight;
    }
    return out;
}

Prosody analyseProsody(const std::vector<float>& samples, int rate, double fps, std::size_t frames) {
    Prosody p;
    p.energyDb.assign(frames, -80.0);
    p.f0.assign(frames, 0.0);
    // Pitch runs on a 2x decimated signal (pair averages): plenty for 60-400 Hz speech.
    std::vector<float> low(samples.size() / 2);
    for (std::size_t i = 0; i < low.size(); ++i) low[i] = 0.5f * (samples[2 * i] + samples[2 * i + 1]);
    const double lowRate = rate / 2.0;
    const int minLag = int(lowRate / 400.0), maxLag = int(lowRate / 60.0);
    const int window = int(0.04 * lowRate);
    for (std::size_t f = 0; f < frames; ++f) {
        const long centre = long(f / fps * rate);
        const long half = long(0.5 * rate / fps);
        double sum = 0;
        long count = 0;
        for (long i = std::max(0L, centre - half); i < std::min(long(samples.size()), centre + half); ++i, ++count)
            sum += double(samples[i]) * samples[i];
        if (count > 0) p.energyDb[f] = std::max(-80.0, 10.0 * std::log10(sum / count + 1e-12));
        if (p.energyDb[f] < -40.0) continue;  // silence: no pitch
        const long start = long(f / fps * lowRate) - window / 2;
        if (start < 0 || start + window + maxLag >= long(low.size())) continue;
        const float* x = low.data() + start;
        double e0 = 0;
        for (int i = 0; i < window; ++i) e0 += double(x[i]) * x[i];
        double best = 0;
        int bestLag = 0;
        for (int lag = minLag; lag <= maxLag; ++lag) {
            double r = 0, e1 = 0;
            for (int i = 0; i < window; ++i) r += double(x[i]) * x[i + lag], e1 += double(x[i + lag]) * x[i + lag];
            const double norm = r / std::sqrt(e0 * e1 + 1e-12);
            if (norm > best) best = norm, bestLag = lag;
        }
        if (best > 0.6 && bestLag > 0) p.f0[f] = lowRate / bestLag;
    }
    return p;
}

}  // namespace parley::synth
