// The threads: the idle-thread warning (more than one thread unless OMP_WAIT_POLICY is passive) and the default count.
#include "dpm/core/threads.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace dpm;

TEST(Threads, SpinningIdleThreadsAreNamed)
{
    const char* before = std::getenv("OMP_WAIT_POLICY");
    const std::string saved = before ? before : "";
    unsetenv("OMP_WAIT_POLICY");
    const std::string unset = idleThreadWarning(2);
    EXPECT_NE(unset.find("2 threads with OMP_WAIT_POLICY unset"), std::string::npos) << unset;
    EXPECT_NE(unset.find("set OMP_WAIT_POLICY=PASSIVE"), std::string::npos) << unset;
    EXPECT_EQ(idleThreadWarning(1), "");              // one thread: nothing waits
    setenv("OMP_WAIT_POLICY", "active", 1);
    EXPECT_NE(idleThreadWarning(3).find("3 threads with OMP_WAIT_POLICY active"), std::string::npos);
    setenv("OMP_WAIT_POLICY", "Passive", 1);
    EXPECT_EQ(idleThreadWarning(2), "");
    if (before) setenv("OMP_WAIT_POLICY", saved.c_str(), 1); else unsetenv("OMP_WAIT_POLICY");
    EXPECT_EQ(effectiveThreads(4), 4);
}

// Without nThreads in the case a run takes one thread unless OMP_NUM_THREADS asks for more: two
// threads were measured slower than one for both models on the 2-core machine (threads.hpp).
TEST(Threads, OneThreadUnlessAskedFor)
{
    const char* before = std::getenv("OMP_NUM_THREADS");
    const std::string saved = before ? before : "";
    unsetenv("OMP_NUM_THREADS");
    EXPECT_EQ(defaultThreads(), 1);
    EXPECT_NE(threadsOrigin(1, false).find("1 (the default without OMP_NUM_THREADS"), std::string::npos);
    setenv("OMP_NUM_THREADS", "", 1);                 // set but empty: not a request
    EXPECT_EQ(defaultThreads(), 1);
    setenv("OMP_NUM_THREADS", "2", 1);
    EXPECT_EQ(defaultThreads(), 0);                   // OpenMP's default, which reads OMP_NUM_THREADS
    EXPECT_NE(threadsOrigin(0, false).find("(OMP_NUM_THREADS=2)"), std::string::npos) << threadsOrigin(0, false);
    EXPECT_EQ(threadsOrigin(3, true), "3 (nThreads 3 in the case)");
    if (before) setenv("OMP_NUM_THREADS", saved.c_str(), 1); else unsetenv("OMP_NUM_THREADS");
}
