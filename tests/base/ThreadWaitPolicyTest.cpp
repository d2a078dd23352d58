// relaunchWithPassiveThreadWaits: without OMP_WAIT_POLICY the program starts again with PASSIVE
// (libgomp reads it only at load time); a policy the user set is kept and nothing is re-run.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "parley/base/ThreadWaitPolicy.h"

namespace {

namespace fs = std::filesystem;

// Runs the relaunch in a child whose "program" is a shell that writes the policy it sees to a
// file; returns that file's text, or "not relaunched" when the call returned.
std::string policySeenBy(const char* presetPolicy) {
    const fs::path out = fs::temp_directory_path() / ("parley-wait-policy-" + std::to_string(::getpid()));
    fs::remove(out);
    const std::string script = "printf %s \"$OMP_WAIT_POLICY\" > " + out.string();
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (presetPolicy) ::setenv("OMP_WAIT_POLICY", presetPolicy, 1);
        else ::unsetenv("OMP_WAIT_POLICY");
        char* argv[] = {const_cast<char*>("sh"), const_cast<char*>("-c"), const_cast<char*>(script.c_str()), nullptr};
        parley::relaunchWithPassiveThreadWaits(argv, "/bin/sh");
        std::ofstream(out) << "not relaunched";
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::ifstream in(out);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    fs::remove(out);
    return text;
}

TEST(ThreadWaitPolicy, RelaunchesWithPassiveWaitsWhenUnset) { EXPECT_EQ(policySeenBy(nullptr), "PASSIVE"); }

TEST(ThreadWaitPolicy, KeepsAPolicyTheUserSet) { EXPECT_EQ(policySeenBy("ACTIVE"), "not relaunched"); }

}  // namespace
