#include "model/RunningSpeechLevel.h"

#include <algorithm>
#include <cmath>

namespace parley::model {

namespace {
constexpr std::size_t kBins = 481;  // -120 .. 0 dBFS in quarter decibels
}

RunningSpeechLevel::RunningSpeechLevel(double priorDb, double priorFrames) : counts_(kBins, 0.0) {
    // The prior as frames at a typical speech level: ranked with the real ones, it is the 95th
    // percentile until louder speech outnumbers it.
    counts_[bin(priorDb)] += priorFrames;
    total_ += priorFrames;
}

std::size_t RunningSpeechLevel::bin(double levelDb) {
    return std::size_t(std::clamp<long>(std::lround((levelDb - kLowDb) / kStepDb), 0, long(kBins) - 1));
}

void RunningSpeechLevel::add(double levelDb) {
    counts_[bin(levelDb)] += 1;
    total_ += 1;
}

double RunningSpeechLevel::threshold(const SilenceGateOptions& o) const {
    const double rank = 0.95 * total_;
    double seen = 0;
    std::size_t bin = 0;
    for (; bin + 1 < counts_.size(); ++bin) {
        seen += counts_[bin];
        if (seen > rank) break;
    }
    return std::max(o.floorDb, kLowDb + double(bin) * kStepDb - o.relativeDb);
}

}  // namespace parley::model
