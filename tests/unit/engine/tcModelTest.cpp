// The TC model (collision.tcModel): quick repeat collisions elastic, isolated ones exact, past inelastic collapse, exact restart.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/state.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace dpm;
using namespace dpmTest;

namespace {

//- Three disks of 1 mm in a row: A moving at u towards B at rest, C at rest a gap delta
//  beyond B; A hits B at t0 = 5.05e-4 s, B then hits C delta/vB = 1.33e-5 s later.
Simulation<2> row(double e, double tc)
{
    Settings s = box2D(0.02, 0.004);
    s.particleParticle = {e, 0.0, 0.0};
    s.particleWall = {e, 0.0, 0.0};
    s.deltaT = 1e-5;
    s.tcContactDuration = tc;
    const double R = 0.5e-3, u = 0.1, gapAB = u*5.05e-4, delta = 1e-6;
    ParticleStore<2> p;
    p.add({0.005, 0.002}, {u, 0}, R, 2500, 0);
    p.add({0.005 + 2*R + gapAB, 0.002}, {0, 0}, R, 2500, 0);
    p.add({0.005 + 4*R + gapAB + delta, 0.002}, {0, 0}, R, 2500, 0);
    return Simulation<2>(s, p);
}

//- Steps up to 5.2e-4 s: the two collisions, and not yet A's second one with B (5.45e-4 s).
void runTwoCollisions(Simulation<2>& sim)
{
    for (int k = 0; k < 52; ++k) sim.step();
    ASSERT_EQ(sim.stats().particleCollisions, 2);
}

} // namespace

// Without the TC model both collisions have e = 0.5: B leaves A at u (1 + e)/2, C leaves
// B at that times (1 + e)/2. With contactDuration 1e-4 s > 1.33e-5 s the second is elastic:
// C takes B's whole velocity, B stops (equal masses, head-on). The first collision (no
// earlier one) is the exact model's in both runs.
TEST(TCModel, QuickRepeatCollisionIsElasticIsolatedOneExact)
{
    const double u = 0.1, e = 0.5, vB = u*(1 + e)/2;
    Simulation<2> exact = row(e, 0), tc = row(e, 1e-4);
    runTwoCollisions(exact);
    runTwoCollisions(tc);
    const auto& pe = exact.particles();
    const auto& pt = tc.particles();
    EXPECT_NEAR(pe.v[0][0], u*(1 - e)/2, 1e-15);        // A after the first collision, both runs
    EXPECT_NEAR(pt.v[0][0], u*(1 - e)/2, 1e-15);
    EXPECT_NEAR(pe.v[0][2], vB*(1 + e)/2, 1e-15);       // C, exact: inelastic
    EXPECT_NEAR(pe.v[0][1], vB*(1 - e)/2, 1e-15);
    EXPECT_NEAR(pt.v[0][2], vB, 1e-15);                 // C, TC model: elastic
    EXPECT_NEAR(pt.v[0][1], 0.0, 1e-15);
    EXPECT_EQ(exact.stats().tcElasticCollisions, 0);
    EXPECT_EQ(tc.stats().tcElasticCollisions, 1);
    // only the first collision dissipates: m u^2 (1 - e^2)/4 for equal masses
    const double m = pt.mass[0];
    EXPECT_NEAR(tc.stats().dissipation.total(), 0.25*m*u*u*(1 - e*e), 1e-12*m*u*u);
}

// The classic inelastic collapse: 100 disks with e = 0.5, no friction, MINCO 0 settle in the
// 2-D box; the exact model stops as inelastic collapse when the bed forms (step 305 of
// 1e-4 s, measured); with the TC model (contactDuration 1e-5 s) the repeated collisions of
// the forming contacts are elastic and the settling goes on past it, dissipating.
TEST(TCModel, SettlingBedPastTheExactModelsInelasticCollapse)
{
    Settings s = settlingBox2D(0.5, 0.0, 0.0);
    s.minco = 0;
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    auto exact = makeSimulation<2>(s, fill);
    EXPECT_THROW({ for (int k = 0; k < 600; ++k) exact.step(); }, Error);
    s.tcContactDuration = 1e-5;
    auto tc = makeSimulation<2>(s, fill);
    const double E0 = tc.energies().potential + tc.energies().kinetic;
    for (int k = 0; k < 600; ++k) ASSERT_NO_THROW(tc.step()) << "step " << k;
    const double elastic = double(tc.stats().tcElasticCollisions)/tc.stats().collisions();
    EXPECT_GT(elastic, 0.0);
    EXPECT_LT(elastic, 1.0);
    EXPECT_GT(tc.stats().dissipation.total(), 0.0);
    EXPECT_LT(tc.energies().potential + tc.energies().kinetic, E0);
    std::printf("settling bed with the TC model: %ld collisions in 600 steps, %.1f%% of them elastic\n",
                static_cast<long>(tc.stats().collisions()), 100*elastic);
}

// A settling bed with the TC model saved after 300 steps and restored into another
// simulation continues bit-identically: the last collision times are part of the state.
TEST(TCModel, RestartIsBitIdentical)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.3);
    s.tcContactDuration = 2e-5;
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    Simulation<2> a = makeSimulation<2>(s, fill);
    for (int k = 0; k < 300; ++k) a.step();
    MemoryState state;
    a.save(state);
    for (int k = 0; k < 300; ++k) a.step();
    InitialFill other = fill;
    other.seed = 99;
    Simulation<2> b = makeSimulation<2>(s, other);
    b.restore(state);
    for (int k = 0; k < 300; ++k) b.step();
    EXPECT_GT(a.stats().tcElasticCollisions, 0);
    EXPECT_EQ(a.stats().tcElasticCollisions, b.stats().tcElasticCollisions);
    for (int d = 0; d < 2; ++d)
    {
        EXPECT_EQ(a.particles().r[d], b.particles().r[d]);
        EXPECT_EQ(a.particles().v[d], b.particles().v[d]);
    }
    EXPECT_EQ(a.stats().dissipation.total(), b.stats().dissipation.total());
}

// The soft-sphere model has no TC model: refused.
TEST(TCModel, SoftSphereRefusesIt)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.3);
    s.particleModel = "softSphere";
    s.tcContactDuration = 1e-5;
    InitialFill fill;
    fill.nParticles = 10;
    EXPECT_THROW(makeSimulation<2>(s, fill), Error);
}
