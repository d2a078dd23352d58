#pragma once
// Starts the ranks of a data-parallel job on this machine, as torchrun does: N copies of one
// command, each with RANK, WORLD_SIZE, LOCAL_RANK, LOCAL_WORLD_SIZE, MASTER_ADDR and MASTER_PORT
// in its environment, and watches them. When one fails (an error exit, a signal) the others are
// stopped (SIGTERM, then SIGKILL after a grace period), so no rank is left waiting on a dead one;
// a rank that hangs is ended by the others' collective timeout. POSIX, torch-free.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace parley::model {

struct LocalLaunch {
    int processes = 2;
    std::vector<std::string> command;  // program (a path) and its arguments, for every rank
    int port = 0;                      // MASTER_PORT; 0 = a free one
    double graceSeconds = 10;          // after the first failure, before SIGKILL
    // Set (e.g. by a SIGINT/SIGTERM handler) to stop the job: every rank gets SIGTERM once.
    const std::atomic<bool>* stop = nullptr;
    std::function<void(int rank, int pid)> onStarted;
};

struct RankOutcome {
    int rank = 0, pid = 0;
    int exitCode = -1;               // when it exited
    int signal = 0;                  // when a signal ended it
    bool stoppedByLauncher = false;  // ended after another rank failed
};

struct LaunchResult {
    int exitCode = 0;  // 0 when every rank succeeded; else the first failure's (128 + signal)
    // "rank 1 (pid 4242) was killed by signal 9 (Killed); then rank 0 (pid 4241) failed (exit
    // status 1)": the ranks that failed before the launcher stopped the rest. Empty on success.
    std::string failure;
    std::vector<RankOutcome> ranks;
};

// At most this many ranks per hardware thread of this machine.
constexpr int kLocalRanksPerHardwareThread = 4;

// Blocks until every rank has ended. Throws parley::Error when a rank cannot be started, or for a
// number of processes below 1 or beyond kLocalRanksPerHardwareThread per hardware thread.
LaunchResult launchLocalRanks(const LocalLaunch& launch);

// A TCP port on the loopback that was free a moment ago.
int freeTcpPort();

}  // namespace parley::model
