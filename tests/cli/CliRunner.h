#pragma once
// Runs the real parley-cli binary with arguments and captures its exit status and output.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ScratchDir.h"

namespace parley::test {

struct CliResult {
    int status = -1;
    std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Output goes to files in `scratch` (not pipes) so large outputs can never dead-lock.
inline CliResult runCli(const ScratchDir& scratch, const std::vector<std::string>& args) {
    std::string command = shellQuote(PARLEY_CLI_PATH);
    for (const auto& a : args) command += " " + shellQuote(a);
    const std::string out = scratch.file(".cli-stdout"), err = scratch.file(".cli-stderr");
    command += " >" + shellQuote(out) + " 2>" + shellQuote(err);
    const int raw = std::system(command.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readBytes(out);
    r.err = readBytes(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

struct CliOutput {
    int status = -1;
    std::string output;  // stdout and stderr together, in the order written
};

// Runs `[environment] parley-cli arguments` through the shell; `arguments` is shell text (quote
// paths with shellQuote).
inline CliOutput runCliCombined(const std::string& arguments, const std::string& environment = {}) {
    const std::string command = environment + " " + shellQuote(PARLEY_CLI_PATH) + " " + arguments + " 2>&1";
    CliOutput run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

}  // namespace parley::test
