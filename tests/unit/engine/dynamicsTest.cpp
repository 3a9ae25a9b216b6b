// Free-flight primitives: exact collision times (eq. 2.31), wall times (2.32), skin exit.
#include "dpm/engine/dynamics.hpp"

#include <gtest/gtest.h>
#include <cmath>

using namespace dpm;

namespace {
double pairTime(double x, double y, double vx, double vy, double sigma, double horizon = never)
{
    bool over = false;
    const double t = pairCollisionTime(x*x + y*y, x*vx + y*vy, vx*vx + vy*vy, sigma*sigma, horizon, over);
    EXPECT_FALSE(over);
    return t;
}
} // namespace

// Head-on: t = (d - sigma)/u.
TEST(Dynamics, HeadOnTime)
{
    EXPECT_NEAR(pairTime(3e-3, 0, -2.0, 0, 1e-3), 1e-3, 1e-18);
}

// Impact parameter b: t = (x0 - sqrt(sigma^2 - b^2))/u; b > sigma misses.
TEST(Dynamics, ObliqueTimeAndMiss)
{
    const double sigma = 1e-3, b = 0.6e-3, x0 = 5e-3, u = 0.5;
    EXPECT_NEAR(pairTime(x0, b, -u, 0, sigma), (x0 - std::sqrt(sigma*sigma - b*b))/u, 1e-16);
    EXPECT_EQ(pairTime(x0, 1.01*sigma, -u, 0, sigma), never);
    EXPECT_EQ(pairTime(x0, 0, +u, 0, sigma), never);          // separating
}

// The horizon rejects collisions whose lower bound c/(-2b) lies after it, never earlier ones.
TEST(Dynamics, HorizonFilter)
{
    // c = 8e-6, -2b = 1.2e-2: lower bound 6.67e-4 s
    EXPECT_EQ(pairTime(3e-3, 0, -2.0, 0, 1e-3, 6.6e-4), never);
    EXPECT_NEAR(pairTime(3e-3, 0, -2.0, 0, 1e-3, 6.7e-4), 1e-3, 1e-18);
    EXPECT_NEAR(pairTime(3e-3, 0, -2.0, 0, 1e-3, 1.01e-3), 1e-3, 1e-18);
}

TEST(Dynamics, ContactAndOverlap)
{
    bool over = false;
    EXPECT_EQ(pairCollisionTime(1e-6*(1 - 1e-12), -1e-3, 1.0, 1e-6, never, over), 0.0);
    EXPECT_FALSE(over);
    pairCollisionTime(0.9e-6, -1e-3, 1.0, 1e-6, never, over);
    EXPECT_TRUE(over);
    over = false;
    pairCollisionTime(0.9e-6, +1e-3, 1.0, 1e-6, never, over);   // separating but overlapped
    EXPECT_TRUE(over);
}

TEST(Dynamics, WallAndExitTimes)
{
    EXPECT_NEAR(wallCollisionTime(2e-3, 0.5), 4e-3, 1e-18);
    EXPECT_EQ(wallCollisionTime(2e-3, -0.5), never);
    // |d + v t| = L from d = (0.1, 0), v = (1, 0), L = 0.3: t = 0.2
    EXPECT_NEAR(exitTime(0.01, 0.1, 1.0, 0.09), 0.2, 1e-15);
}
