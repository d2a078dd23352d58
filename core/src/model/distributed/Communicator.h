#pragma once
// One rank's link to the others, on PyTorch's c10d: a TCPStore for the rendezvous (rank 0 serves
// it at MASTER_ADDR:MASTER_PORT, as torchrun expects) and two Gloo process groups over it. The
// gradient group carries only the Reducer's buckets, which run asynchronously during backward;
// the step group carries the small blocking collectives (BatchNorm statistics, the stop flag,
// losses, broadcasts), so those never queue behind a bucket. Ranks on CUDA reduce their
// gradients with NCCL instead (NcclGroup.h).
#include <string>
#include <vector>

#include <torch/csrc/distributed/c10d/ProcessGroup.hpp>
#include <torch/csrc/distributed/c10d/Store.hpp>
#include <torch/torch.h>

#include "parley/model/Distributed.h"

namespace parley::model {

class Communicator {
public:
    // Blocks until every rank has joined (or the timeout passes: DistributedError). `cuda`: the
    // gradients live on a GPU, and go through NCCL (parley::Error at once where it is missing).
    Communicator(const DistributedOptions& options, bool cuda);

    int rank() const { return options_.rank; }
    int size() const { return options_.worldSize; }
    const DistributedOptions& options() const { return options_; }
    const c10::intrusive_ptr<c10d::ProcessGroup>& gradientGroup() const { return gradients_; }

    // Blocking collectives on the step group, in place; `what` names the collective in errors.
    void allReduceSum(torch::Tensor& t, const std::string& what);
    void allReduceMax(torch::Tensor& t, const std::string& what);
    void broadcast(std::vector<torch::Tensor>& tensors, const std::string& what);  // from rank 0
    // Every rank's "host (pid N)", in rank order (the training log's start record).
    std::vector<std::string> hosts();

    // Waits for `work`, turning a peer's death or the timeout into a DistributedError.
    void wait(const c10::intrusive_ptr<c10d::Work>& work, const std::string& what) const;
    DistributedError failure(const std::string& what, const std::string& cause) const;
    // Wall time spent in the blocking collectives above since construction (for `bench`).
    double blockingSeconds() const { return blockingSeconds_; }
    DistributedError failure(const std::string& what, const std::exception& cause) const;

private:
    DistributedOptions options_;
    c10::intrusive_ptr<c10d::Store> store_;
    c10::intrusive_ptr<c10d::ProcessGroup> gradients_, step_;
    mutable double blockingSeconds_ = 0;
};

}  // namespace parley::model
