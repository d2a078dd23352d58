#include "parley/model/BlasThreads.h"

#include <dlfcn.h>

namespace parley::model {

int setBlasThreads(int threads) {
    // Looked up at run time: libtorch links OpenBLAS on Debian, another BLAS elsewhere.
    using Set = void (*)(int);
    using Get = int (*)();
    const auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    const auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (!set || !get) return 0;
    const int previous = get();
    if (threads > 0) set(threads);
    return previous;
}

void setComputeThreadsOfThisThread(int threads) {
    using Set = void (*)(int);
    if (const auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "omp_set_num_threads")))
        set(threads > 0 ? threads : 1);
}

}  // namespace parley::model
