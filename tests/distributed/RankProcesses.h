#pragma once
// Starts parley-cli as the ranks of a data-parallel job (with --nproc, or one process per rank
// with torchrun's environment, as torchrun would), with the output in a file, and waits for it
// with a deadline: a run that hangs fails the test instead of hanging it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace parley::test {

struct Process {
    pid_t pid = -1;
    std::string outputPath;
};

// `environment`: NAME=VALUE entries added to this process's environment.
inline Process startCli(const std::vector<std::string>& args, const std::string& outputPath,
                        const std::vector<std::string>& environment = {}) {
    std::vector<std::string> argv{PARLEY_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> p;
    for (auto& a : argv) p.push_back(a.data());
    p.push_back(nullptr);
    // Everything the child needs is made before fork(): the test process has threads.
    std::vector<std::string> env(environment);
    for (char** e = environ; *e; ++e) env.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int fd = open(outputPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        execve(p[0], p.data(), envp.data());
        _exit(127);
    }
    close(fd);
    return {pid, outputPath};
}

struct Ended {
    bool ended = false;
    int exitCode = -1, signal = 0;
    double seconds = 0;
};

inline Ended waitFor(const Process& process, double deadlineSeconds) {
    const auto t0 = std::chrono::steady_clock::now();
    Ended e;
    for (;;) {
        int status = 0;
        if (waitpid(process.pid, &status, WNOHANG) == process.pid) {
            e.ended = true;
            if (WIFEXITED(status)) e.exitCode = WEXITSTATUS(status);
            if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
            break;
        }
        if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(deadlineSeconds)) {
            kill(process.pid, SIGKILL);
            waitpid(process.pid, nullptr, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return e;
}

inline std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Waits until `path` holds at least `lines` lines containing `needle` (or the deadline passes).
inline bool waitForLines(const std::string& path, const std::string& needle, int lines, double deadlineSeconds) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(deadlineSeconds)) {
        std::istringstream in(readText(path));
        int n = 0;
        for (std::string line; std::getline(in, line);) n += line.find(needle) != std::string::npos;
        if (n >= lines) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

// The pid `parley-cli ... --nproc` printed for `rank` ("started rank 1 (pid 4242)").
inline std::optional<pid_t> rankPid(const std::string& outputPath, int rank) {
    const std::string key = "started rank " + std::to_string(rank) + " (pid ";
    const std::string text = readText(outputPath);
    const auto at = text.find(key);
    if (at == std::string::npos) return std::nullopt;
    return pid_t(std::stol(text.substr(at + key.size())));
}

}  // namespace parley::test
