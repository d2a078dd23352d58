#pragma once
// Settings of the runtime libraries that they read once, when they are loaded, before main; so a
// long-running command starts itself again with them set. Each is added only when unset (a
// user's own choice is kept):
// - OMP_WAIT_POLICY=PASSIVE. libgomp (libtorch's OpenMP runtime here) spins idle worker threads
//   at the end of every parallel region; on these 2-core machines they compete with the thread
//   that still has work (the main thread writing a cache, OpenBLAS's threads, the data loader).
//   The default preset trains at 4.3 steps/s on two spinning threads and 7.2 on two passive ones.
// - OPENBLAS_CORETYPE=SKYLAKEX on CPUs with AVX-512 (F, CD, BW, DQ, VL). Debian 12's OpenBLAS
//   0.3.21 does not know AMD's Zen 4 and Zen 5 and runs its AVX2 (Haswell) kernels there; its
//   AVX-512 ones make sgemm, the larger part of a training step, faster (default preset 1.2x).
//   On CPUs it does know, such as Intel's with AVX-512, this is what it picks anyway.
// docs/model-evaluation.md#speed has the measurements.
#include <string>
#include <utility>
#include <vector>

namespace parley {

struct CpuFeatures {
    bool avx512 = false;  // F, CD, BW, DQ and VL: what OpenBLAS's SkylakeX kernels use
    static CpuFeatures ofThisMachine();
};

// The variables to set, as (name, value): those of the list above that are unset and apply to
// `cpu`. `getenv` is the environment to read (for tests).
std::vector<std::pair<std::string, std::string>> runtimeTuning(const CpuFeatures& cpu,
                                                               const char* (*getenv)(const char*) = nullptr);

// Starts this program again with runtimeTuning()'s variables set. Call first thing in main;
// returns only when nothing was done (nothing to set, or re-executing failed: then the process
// goes on as it is). Startup runs twice (about 0.3 s of loading libtorch on these machines).
// `program`: for tests.
void relaunchWithTunedRuntimes(char** argv, const char* program = "/proc/self/exe");

}  // namespace parley
