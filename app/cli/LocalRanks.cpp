#include "LocalRanks.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "parley/base/Error.h"
#include "parley/model/Distributed.h"
#include "parley/model/LocalLauncher.h"

namespace parley::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int) { g_stop.store(true); }

}  // namespace

int threadsForRank(int threadsOption) {
    if (threadsOption > 0) return threadsOption;
    const int local = parley::model::distributedFromEnvironment().localWorldSize;
    const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
    return local > 1 ? std::max(1, hardware / local) : 0;
}

LocalRanksRun runLocalRanks(const std::string& verb, const std::vector<std::string>& arguments, int processes,
                            const std::function<void(int rank, int pid)>& onStarted) {
    if (parley::model::distributedFromEnvironment().active())
        throw Error("--nproc inside a distributed job (WORLD_SIZE is set): start the ranks with one or the other");
    parley::model::LocalLaunch launch;
    launch.processes = processes;
    launch.command = {std::filesystem::read_symlink("/proc/self/exe").string(), verb};
    for (const auto& a : arguments) launch.command.push_back(a);
    launch.stop = &g_stop;
    launch.onStarted = [&onStarted](int rank, int pid) {
        std::cerr << "started rank " << rank << " (pid " << pid << ")\n";
        if (onStarted) onStarted(rank, pid);
    };
    // The ranks handle Ctrl-C themselves (they share the terminal's process group); this process
    // only passes SIGTERM on, and must not die of SIGINT before they have saved.
    auto previousInt = std::signal(SIGINT, SIG_IGN);
    auto previousTerm = std::signal(SIGTERM, onStopSignal);
    parley::model::LaunchResult result;
    try {
        result = parley::model::launchLocalRanks(launch);
    } catch (...) {
        std::signal(SIGINT, previousInt);
        std::signal(SIGTERM, previousTerm);
        throw;
    }
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    if (!result.failure.empty()) {
        std::string others;
        for (const auto& r : result.ranks)
            if (r.stoppedByLauncher) others += (others.empty() ? "" : ", ") + std::to_string(r.rank);
        throw Error("distributed " + verb + " failed: " + result.failure +
                    (others.empty() ? "" : "; stopped the other rank(s): " + others));
    }
    return {result.exitCode};
}

}  // namespace parley::cli
