#pragma once
// Runs the real parley-cli binary with arguments and captures its exit status and output.
#include <sys/wait.h>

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

}  // namespace parley::test
