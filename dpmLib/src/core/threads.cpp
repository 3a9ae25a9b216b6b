// The threads of the parallel parts (OpenMP) and how they wait between them.
#include "dpm/core/threads.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace dpm {

int effectiveThreads(int nThreads)
{
    if (nThreads > 0) return nThreads;
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

int defaultThreads()
{
    const char* env = std::getenv("OMP_NUM_THREADS");
    return env && *env ? 0 : 1;
}

std::string threadsOrigin(int nThreads, bool fromCase)
{
    const std::string n = std::to_string(effectiveThreads(nThreads));
    if (fromCase) return n + " (nThreads " + std::to_string(nThreads) + " in the case)";
    if (nThreads == 0) return n + " (OMP_NUM_THREADS=" + std::getenv("OMP_NUM_THREADS") + ")";
    return n + " (the default without OMP_NUM_THREADS; nThreads or OMP_NUM_THREADS asks for more)";
}

std::string idleThreadWarning(int nThreads)
{
    const int threads = effectiveThreads(nThreads);
    if (threads < 2) return "";
    const char* env = std::getenv("OMP_WAIT_POLICY");
    std::string policy = env ? env : "";
    std::transform(policy.begin(), policy.end(), policy.begin(), [](unsigned char c) { return std::tolower(c); });
    if (policy == "passive") return "";
    return std::to_string(threads) + " threads with OMP_WAIT_POLICY " + (env ? policy : std::string("unset"))
        + ": OpenMP's idle threads spin between the parallel parts of each step, burning their cores (on a"
          " shared machine twice the CPU time, and slower); set OMP_WAIT_POLICY=PASSIVE (bin/openfoamEnv does)"
          " or nThreads 1";
}

} // namespace dpm
