#include "parley/model/LocalLauncher.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>

#include "parley/base/Error.h"

extern char** environ;

namespace parley::model {

namespace {

using Clock = std::chrono::steady_clock;

// The parent's environment without torchrun's variables, plus this rank's.
std::vector<std::string> rankEnvironment(int rank, int world, int port) {
    static const char* const ours[] = {
        "RANK=", "WORLD_SIZE=", "LOCAL_RANK=", "LOCAL_WORLD_SIZE=", "MASTER_ADDR=", "MASTER_PORT="};
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        bool replaced = false;
        for (const char* name : ours) replaced = replaced || std::strncmp(*e, name, std::strlen(name)) == 0;
        if (!replaced) env.emplace_back(*e);
    }
    env.push_back("RANK=" + std::to_string(rank));
    env.push_back("WORLD_SIZE=" + std::to_string(world));
    env.push_back("LOCAL_RANK=" + std::to_string(rank));
    env.push_back("LOCAL_WORLD_SIZE=" + std::to_string(world));
    env.push_back("MASTER_ADDR=127.0.0.1");
    env.push_back("MASTER_PORT=" + std::to_string(port));
    return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
    std::vector<char*> p;
    for (auto& s : strings) p.push_back(s.data());
    p.push_back(nullptr);
    return p;
}

// Everything the child needs is prepared before fork(): after it, only async-signal-safe calls.
int startRank(const std::vector<std::string>& command, std::vector<std::string> env) {
    std::vector<std::string> argv = command;
    auto args = pointers(argv), envp = pointers(env);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start a rank: fork failed: " + std::string(std::strerror(errno)));
    if (pid == 0) {
        // A rank outlives no launcher: if it is killed, the ranks get SIGTERM.
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent) _exit(127);
        execve(args[0], args.data(), envp.data());
        _exit(127);
    }
    return int(pid);
}

std::string describe(const RankOutcome& r) {
    const std::string who = "rank " + std::to_string(r.rank) + " (pid " + std::to_string(r.pid) + ")";
    if (r.signal) return who + " was killed by signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
    if (r.exitCode == 127) return who + " could not be started (exit status 127)";
    return who + " failed (exit status " + std::to_string(r.exitCode) + ")";
}

}  // namespace

int freeTcpPort() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) throw Error("cannot open a socket to find a free port: " + std::string(std::strerror(errno)));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0;
    close(fd);
    if (!ok) throw Error("cannot find a free TCP port: " + std::string(std::strerror(errno)));
    return ntohs(a.sin_port);
}

LaunchResult launchLocalRanks(const LocalLaunch& launch) {
    if (launch.processes < 1) throw Error("the number of processes must be at least 1");
    // More ranks than cores is useful for testing; thousands only fork until the machine stalls.
    const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
    if (launch.processes > kLocalRanksPerHardwareThread * hardware)
        throw Error("cannot start " + std::to_string(launch.processes) + " local ranks: this machine has " +
                    std::to_string(hardware) + " hardware threads, and at most " +
                    std::to_string(kLocalRanksPerHardwareThread) + " ranks per thread are started");
    if (launch.command.empty()) throw Error("no command to start the ranks with");
    const int port = launch.port > 0 ? launch.port : freeTcpPort();
    LaunchResult result;
    std::vector<bool> running;
    for (int r = 0; r < launch.processes; ++r) {
        RankOutcome o;
        o.rank = r;
        o.pid = startRank(launch.command, rankEnvironment(r, launch.processes, port));
        result.ranks.push_back(o);
        running.push_back(true);
        if (launch.onStarted) launch.onStarted(r, o.pid);
    }
    auto signalRunning = [&](int sig) {
        for (std::size_t i = 0; i < running.size(); ++i)
            if (running[i]) kill(pid_t(result.ranks[i].pid), sig);
    };
    bool stopSent = false, failed = false;
    Clock::time_point killAt{};
    // Polled per pid (never waitpid(-1)): the caller may have children of its own.
    for (int left = launch.processes; left > 0;) {
        bool reaped = false;
        for (std::size_t i = 0; i < running.size(); ++i) {
            RankOutcome& r = result.ranks[i];
            int status = 0;
            if (!running[i] || waitpid(pid_t(r.pid), &status, WNOHANG) != pid_t(r.pid)) continue;
            reaped = true;
            running[i] = false;
            --left;
            if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
            else r.exitCode = WEXITSTATUS(status);
            r.stoppedByLauncher = failed;
            // 130: the rank was asked to stop and saved; not a failure.
            const bool bad = r.signal != 0 || (r.exitCode != 0 && r.exitCode != 130);
            // Every failure, in the order they ended: the first is usually the cause, the rest
            // the other ranks noticing it (or being stopped).
            if (bad && !r.stoppedByLauncher) result.failure += (result.failure.empty() ? "" : "; then ") + describe(r);
            if (bad && !failed) {
                failed = true;
                result.exitCode = r.signal ? 128 + r.signal : r.exitCode;
                signalRunning(SIGTERM);
                killAt = Clock::now() + std::chrono::milliseconds(long(launch.graceSeconds * 1000));
            } else if (!failed && r.exitCode == 130) {
                result.exitCode = 130;
            }
        }
        if (reaped) continue;
        if (launch.stop && launch.stop->load() && !stopSent) {
            stopSent = true;
            signalRunning(SIGTERM);
        }
        if (failed && Clock::now() >= killAt) {
            signalRunning(SIGKILL);
            killAt = Clock::now() + std::chrono::hours(1);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return result;
}

}  // namespace parley::model
