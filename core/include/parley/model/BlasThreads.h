#pragma once
// Debian's libtorch does its matrix products through OpenBLAS, whose own worker threads (one per
// core, apart from libtorch's OpenMP team) spin on sched_yield between calls. A live stream that
// calls a small product every frame then keeps a whole core busy doing nothing, and during
// training the spinning threads compete with the OpenMP ones. setComputeThreads() sizes both
// pools alike; the live path asks for one.
namespace parley::model {

// Sets OpenBLAS's thread count when libtorch runs on OpenBLAS; returns the previous count, or 0
// when there is no OpenBLAS (then nothing changes).
int setBlasThreads(int threads);

// The OpenMP team size of parallel regions started by the calling thread only (OpenMP's per-
// thread nthreads-var): a live stream's worker runs its small convolutions on its own thread
// instead of waking a team that the GUI, the renderer and the engine compete with.
void setComputeThreadsOfThisThread(int threads);

}  // namespace parley::model
