#pragma once
// libgomp (the OpenMP runtime libtorch uses here) spins idle worker threads for a while at the
// end of every parallel region, and reads its wait policy once, when it is loaded, before main.
// On these 2-core machines the spinning threads compete with the thread that still has work:
// the main thread writing a cache, OpenBLAS's own threads, the data loader. The default preset
// trains at 4.3 steps/s on two spinning threads and 7.2 on two passive ones (5.7 on one);
// docs/model-evaluation.md#speed has the table.
namespace parley {

// Starts this program again with OMP_WAIT_POLICY=PASSIVE unless the variable is already set
// (a user's own choice is kept). Call first thing in main; returns only when nothing was done
// (the variable was set, or re-executing failed, then the process goes on as it is). Startup
// runs twice (about 0.3 s of loading libtorch on these machines). `program`: for tests.
void relaunchWithPassiveThreadWaits(char** argv, const char* program = "/proc/self/exe");

}  // namespace parley
