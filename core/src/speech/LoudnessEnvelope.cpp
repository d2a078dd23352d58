#include "parley/speech/LoudnessEnvelope.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parley::speech {

namespace {

// RMS in dBFS of samples [first, last) clipped to the clip; -inf when silent or empty.
double rmsDb(const std::vector<float>& mono, long first, long last) {
    first = std::max(first, 0L);
    last = std::min(last, long(mono.size()));
    if (last <= first) return -std::numeric_limits<double>::infinity();
    double energy = 0;
    for (long i = first; i < last; ++i) energy += double(mono[std::size_t(i)]) * mono[std::size_t(i)];
    energy /= double(last - first);
    return energy > 0 ? 10.0 * std::log10(energy) : -std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<double> loudnessEnvelope(const std::vector<float>& mono, int sampleRate, double fps, std::size_t frames) {
    std::vector<double> db(frames, -std::numeric_limits<double>::infinity());
    if (sampleRate <= 0 || fps <= 0) return db;
    const long half = long(std::lround(sampleRate / fps));  // two frames wide in all
    double loudest = -std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < frames; ++t) {
        const long centre = long(std::lround(double(t) / fps * sampleRate));
        db[t] = rmsDb(mono, centre - half, centre + half);
        loudest = std::max(loudest, db[t]);
    }
    const double floor = std::isfinite(loudest) ? loudest - kEnvelopeFloorDb : -120.0;
    for (double& v : db) v = std::max(v, floor);
    return db;
}

double peakLevelDbfs(const std::vector<float>& mono, int sampleRate) {
    const long window = std::max(1L, long(0.025 * sampleRate)), hop = std::max(1L, long(0.010 * sampleRate));
    double peak = -std::numeric_limits<double>::infinity();
    for (long start = 0; start < long(mono.size()); start += hop)
        peak = std::max(peak, rmsDb(mono, start, start + window));
    return peak;
}

}  // namespace parley::speech
