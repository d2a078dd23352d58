#include "model/distributed/NcclGroup.h"

#include "parley/base/Error.h"

// USE_C10D_NCCL comes with a libtorch built with NCCL (its targets' compile definitions); without
// it ProcessGroupNCCL.hpp declares nothing.
#if defined(PARLEY_WITH_NCCL) && defined(USE_C10D_NCCL)
#define PARLEY_NCCL_BRANCH 1
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

namespace parley::model {

void requireNccl() {
#ifndef PARLEY_NCCL_BRANCH
    throw Error(
        "data-parallel training on a CUDA device needs NCCL, and the libtorch Parley was built against has "
        "none (no CUDA, or no torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp): train the ranks with --device "
        "cpu, or build Parley against a CUDA libtorch (-DTorch_DIR=..., see README)");
#endif
}

c10::intrusive_ptr<c10d::ProcessGroup> makeNcclGroup(const c10::intrusive_ptr<c10d::Store>& store, int rank, int size,
                                                     std::chrono::milliseconds timeout) {
    requireNccl();
#ifdef PARLEY_NCCL_BRANCH
    // libtorch 1.13's API; untested here (no CUDA libtorch or GPU on the machine it was written on).
    auto options = c10d::ProcessGroupNCCL::Options::create();
    options->timeout = timeout;
    return c10::make_intrusive<c10d::ProcessGroupNCCL>(store, rank, size, options);
#else
    (void)store, (void)rank, (void)size, (void)timeout;
    return {};
#endif
}

}  // namespace parley::model
