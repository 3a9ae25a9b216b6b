// The idle-thread warning: given with more than one thread unless OMP_WAIT_POLICY is passive (any case).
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
