#pragma once
// The trainer's side of data-parallel training: the communicator, the gradient reducer for the
// parameters that train now, synchronised BatchNorm, and the few small collectives of a step.
#include <memory>
#include <optional>
#include <vector>

#include <torch/torch.h>

#include "model/distributed/Communicator.h"
#include "model/distributed/GradientReducer.h"
#include "model/distributed/SyncBatchNorm.h"

namespace parley::model {

class DataParallel {
public:
    // `cuda`: the model is on a GPU (its gradients then go through NCCL).
    DataParallel(const DistributedOptions& options, bool syncBatchNorm, bool cuda);

    Communicator& communicator() { return communicator_; }
    int rank() const { return communicator_.rank(); }
    int size() const { return communicator_.size(); }

    // Rank 0's parameters and buffers to every rank: one random initialisation, or the resumed
    // checkpoint as rank 0 read it.
    void broadcast(torch::nn::Module& model);
    // The reducer for the module's parameters that require gradients now; rebuilt when that set
    // changes (HuBERT is unfrozen after its first epochs).
    GradientReducer& reducer(torch::nn::Module& model, bool findUnused);
    // Active for a step's forward and backward; empty when BatchNorm stays per rank.
    std::optional<SyncBatchNormScope> batchNormScope(bool hasSamples);
    // Whether any rank wants to stop (Ctrl-C or SIGTERM reaches one rank, or all): every rank
    // then stops after the same step, and rank 0 saves.
    bool anyStop(bool local);
    // Sums `values` over the ranks (the step's weighted losses).
    std::vector<double> sum(const std::vector<double>& values);
    // Every rank's `values` (the same count on each), in rank order: an all-gather done as a sum
    // of zero-padded rows, on the step group.
    std::vector<std::vector<double>> gather(const std::vector<double>& values);
    ReductionTimes reductionTimes() const;

private:
    Communicator communicator_;
    bool syncBatchNorm_;
    std::unique_ptr<GradientReducer> reducer_;
};

}  // namespace parley::model
