#include "parley/base/RuntimeTuning.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace parley {

CpuFeatures CpuFeatures::ofThisMachine() {
    CpuFeatures f;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    f.avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl");
#endif
    return f;
}

std::vector<std::pair<std::string, std::string>> runtimeTuning(const CpuFeatures& cpu,
                                                               const char* (*getenv)(const char*)) {
    auto unset = [&](const char* name) { return getenv ? getenv(name) == nullptr : std::getenv(name) == nullptr; };
    std::vector<std::pair<std::string, std::string>> out;
    if (unset("OMP_WAIT_POLICY")) out.emplace_back("OMP_WAIT_POLICY", "PASSIVE");
    if (cpu.avx512 && unset("OPENBLAS_CORETYPE")) out.emplace_back("OPENBLAS_CORETYPE", "SKYLAKEX");
    return out;
}

void relaunchWithTunedRuntimes(char** argv, const char* program) {
    // Under valgrind the new image would run outside it (it follows exec only when asked to).
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload && std::strstr(preload, "valgrind")) return;
    const auto settings = runtimeTuning(CpuFeatures::ofThisMachine());
    if (settings.empty()) return;
    for (const auto& [name, value] : settings)
        if (::setenv(name.c_str(), value.c_str(), 0) != 0) return;
    ::execv(program, argv);  // only returns on failure: carry on as loaded
}

}  // namespace parley
