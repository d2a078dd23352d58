#pragma once
// Running per-channel mean and variance of a stream of feature frames, for AdaIN's time
// statistics when the clip has no end yet. Old frames fade with a time constant (a speaker who
// moves away from the microphone is followed), and a prior worth a fixed number of frames, the
// statistics the network was trained with, stands in until enough audio has been heard.
#include <vector>

#include <torch/torch.h>

#include "model/Modulation.h"

namespace parley::model {

class RunningTimeStats {
public:
    // priorMean, priorVar: C each; priorFrames: the prior's weight; decay: per-frame factor < 1.
    RunningTimeStats(std::vector<double> priorMean, std::vector<double> priorVar, double priorFrames, double decay);
    // Adds frames (C, n) of a (1, C, n) or (C, n) float tensor, in time order.
    void add(const torch::Tensor& frames);
    TimeStats current(double eps) const;  // (1, C) each, as timeStats() gives them

private:
    std::vector<double> priorMean_, priorVar_, sum_, sumSq_;
    double priorFrames_, decay_, weight_ = 0;
};

}  // namespace parley::model
