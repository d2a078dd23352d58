// relaunchWithTunedRuntimes: without OMP_WAIT_POLICY the program starts again with PASSIVE
// (libgomp reads it only at load time), and on AVX-512 CPUs with OpenBLAS's AVX-512 kernels; a
// value the user set is kept, and with everything set nothing is re-run.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "parley/base/RuntimeTuning.h"

namespace {

namespace fs = std::filesystem;

// Runs the relaunch in a child whose "program" is a shell that writes the variables it sees to a
// file; returns that file's text, or "not relaunched" when the call returned.
std::string seenBy(const char* presetPolicy, const char* presetCore) {
    const fs::path out = fs::temp_directory_path() / ("parley-runtime-tuning-" + std::to_string(::getpid()));
    fs::remove(out);
    const std::string script = "printf '%s %s' \"$OMP_WAIT_POLICY\" \"${OPENBLAS_CORETYPE:-unset}\" > " + out.string();
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (presetPolicy) ::setenv("OMP_WAIT_POLICY", presetPolicy, 1);
        else ::unsetenv("OMP_WAIT_POLICY");
        if (presetCore) ::setenv("OPENBLAS_CORETYPE", presetCore, 1);
        else ::unsetenv("OPENBLAS_CORETYPE");
        char* argv[] = {const_cast<char*>("sh"), const_cast<char*>("-c"), const_cast<char*>(script.c_str()), nullptr};
        parley::relaunchWithTunedRuntimes(argv, "/bin/sh");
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

const char* noEnvironment(const char*) { return nullptr; }
const char* userChoseHaswell(const char* name) {
    return std::strcmp(name, "OPENBLAS_CORETYPE") == 0 ? "HASWELL" : nullptr;
}

TEST(RuntimeTuning, RelaunchesWithPassiveWaitsAndThisCpusKernelsWhenUnset) {
    const bool avx512 = parley::CpuFeatures::ofThisMachine().avx512;
    EXPECT_EQ(seenBy(nullptr, nullptr), std::string("PASSIVE ") + (avx512 ? "SKYLAKEX" : "unset"));
}

TEST(RuntimeTuning, KeepsWhatTheUserSet) {
    EXPECT_EQ(seenBy("ACTIVE", "HASWELL"), "not relaunched");
    EXPECT_EQ(seenBy("ACTIVE", nullptr),
              parley::CpuFeatures::ofThisMachine().avx512 ? "ACTIVE SKYLAKEX" : "not relaunched");
}

TEST(RuntimeTuning, OpenBlasKernelsOnlyWhereTheCpuHasAvx512) {
    parley::CpuFeatures with, without;
    with.avx512 = true;
    using Settings = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(parley::runtimeTuning(with, noEnvironment),
              (Settings{{"OMP_WAIT_POLICY", "PASSIVE"}, {"OPENBLAS_CORETYPE", "SKYLAKEX"}}));
    EXPECT_EQ(parley::runtimeTuning(without, noEnvironment), (Settings{{"OMP_WAIT_POLICY", "PASSIVE"}}));
    EXPECT_EQ(parley::runtimeTuning(with, userChoseHaswell), (Settings{{"OMP_WAIT_POLICY", "PASSIVE"}}));
}

}  // namespace
