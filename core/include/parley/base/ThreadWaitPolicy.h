#pragma once
// libgomp (the OpenMP runtime libtorch uses here) spins idle worker threads for a while at the
// end of every parallel region, and reads its wait policy once, when it is loaded, before main.
// On these 2-core machines the spinning threads compete with the thread that still has work:
// the main thread writing a cache, OpenBLAS's own threads, a second process. 600 s of audio to
// a PC2 file took 19 s of wall time with spinning and 7.9 s without (docs/model-evaluation.md#speed).
namespace parley {

// Starts this program again with OMP_WAIT_POLICY=PASSIVE unless the variable is already set
// (a user's own choice is kept). Call first thing in main; returns only when nothing was done
// (the variable was set, or re-executing failed, then the process goes on as it is). Startup
// runs twice (about 0.3 s of loading libtorch on these machines). `program`: for tests.
void relaunchWithPassiveThreadWaits(char** argv, const char* program = "/proc/self/exe");

}  // namespace parley
