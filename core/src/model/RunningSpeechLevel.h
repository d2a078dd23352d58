#pragma once
// The silence gate's speech level (the 95th percentile of frame levels, SilenceGate.h) over the
// frames heard so far, from a histogram, with a prior: a stream that starts in silence would
// otherwise take its noise floor for speech and never close the mouth.
#include <vector>

#include "parley/model/SilenceGate.h"

namespace parley::model {

class RunningSpeechLevel {
public:
    RunningSpeechLevel(double priorDb, double priorFrames);
    void add(double levelDb);
    double threshold(const SilenceGateOptions& options) const;  // as speechThreshold() gives it

private:
    static std::size_t bin(double levelDb);
    static constexpr double kLowDb = -120, kStepDb = 0.25;
    std::vector<double> counts_;
    double total_ = 0;
};

}  // namespace parley::model
