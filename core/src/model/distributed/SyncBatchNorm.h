#pragma once
// BatchNorm over the global batch of every rank (PyTorch's SyncBatchNorm semantics): in training
// mode, while a SyncBatchNormScope is active on the calling thread, the batch mean and variance
// are those of all ranks' samples together, and so are the running statistics; the gradient
// flows back through the all-reduced sums. libtorch's C++ API has no SyncBatchNorm, and its
// modules have no forward hooks, so the network's BatchNorm call sites go through batchNorm().
#include <torch/torch.h>

namespace parley::model {

class Communicator;

// A rank without a sample in this global batch still runs its forward (every rank must join every
// collective) on a stand-in sample with `sampleWeight` 0: it then adds nothing to the statistics.
class SyncBatchNormScope {
public:
    SyncBatchNormScope(Communicator& communicator, bool hasSamples);
    ~SyncBatchNormScope();
    SyncBatchNormScope(const SyncBatchNormScope&) = delete;
    SyncBatchNormScope& operator=(const SyncBatchNormScope&) = delete;

private:
    SyncBatchNormScope* previous_;
    Communicator* communicator_;
    bool hasSamples_;
    friend torch::Tensor batchNorm(torch::nn::BatchNorm1dImpl& bn, const torch::Tensor& x);
};

// bn(x), synchronised across ranks when a scope is active and bn is in training mode.
torch::Tensor batchNorm(torch::nn::BatchNorm1dImpl& bn, const torch::Tensor& x);

}  // namespace parley::model
