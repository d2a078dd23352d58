#pragma once
// The gradient process group of ranks that train on CUDA: c10d's ProcessGroupNCCL, compiled only
// when the libtorch Parley is built against has CUDA and ships ProcessGroupNCCL.hpp (CMake sets
// PARLEY_WITH_NCCL; Debian's CPU-only libtorch does not). The step group stays on Gloo either
// way: its small collectives (the stop flag, the losses) are host tensors, which NCCL cannot carry.
#include <chrono>

#include <torch/csrc/distributed/c10d/ProcessGroup.hpp>
#include <torch/csrc/distributed/c10d/Store.hpp>

namespace parley::model {

// Throws parley::Error saying why, when this build cannot make an NCCL group.
void requireNccl();

// Throws as requireNccl() does.
c10::intrusive_ptr<c10d::ProcessGroup> makeNcclGroup(const c10::intrusive_ptr<c10d::Store>& store, int rank, int size,
                                                     std::chrono::milliseconds timeout);

}  // namespace parley::model
