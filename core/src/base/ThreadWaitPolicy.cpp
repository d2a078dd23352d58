#include "parley/base/ThreadWaitPolicy.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace parley {

void relaunchWithPassiveThreadWaits(char** argv, const char* program) {
    if (std::getenv("OMP_WAIT_POLICY")) return;
    // Under valgrind the new image would run outside it (it follows exec only when asked to).
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload && std::strstr(preload, "valgrind")) return;
    if (::setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
    ::execv(program, argv);  // only returns on failure: carry on with spinning waits
}

}  // namespace parley
