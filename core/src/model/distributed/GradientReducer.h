#pragma once
// Gradient all-reduce in buckets, overlapped with backward: PyTorch's own c10d::Reducer (the
// engine of DistributedDataParallel), driven from C++. Its autograd hooks launch each bucket
// (1 MB first, then 25 MB, as DDP) as soon as its gradients are ready, through a comm hook of
// ours that sums (the trainer weights each rank's loss by its share of the global batch, so the
// sum is the global batch's gradient even when the shares are uneven) and times the buckets.
#include <chrono>
#include <memory>
#include <mutex>
#include <vector>

#include <torch/csrc/distributed/c10d/reducer.hpp>
#include <torch/torch.h>

namespace parley::model {

class Communicator;

// Where the all-reduce time of the steps went (seconds, summed over the steps since reset()).
struct ReductionTimes {
    double busy = 0;     // per bucket, launch to completion, summed (overlaps backward)
    double exposed = 0;  // after the last bucket's launch (end of backward) until the last completion
    long steps = 0;
    long buckets = 0;
};

class GradientReducer {
public:
    // `parameters`: the trainable ones, in registration order. `findUnused`: some of them may get
    // no gradient in a step (the style encoder of a --no-composite run).
    GradientReducer(Communicator& communicator, std::vector<torch::Tensor> parameters, bool findUnused);
    ~GradientReducer();

    void beforeForward();
    void beforeBackward(const torch::Tensor& loss);
    // After loss.backward(): the step's times go into times().
    void afterBackward();

    const std::vector<torch::Tensor>& parameters() const { return parameters_; }
    ReductionTimes times() const;
    void resetTimes();

    struct Timeline;  // shared with the comm hook, which outlives nothing but the Reducer

private:
    std::vector<torch::Tensor> parameters_;
    std::shared_ptr<Timeline> timeline_;
    std::unique_ptr<c10d::Reducer> reducer_;
};

}  // namespace parley::model
