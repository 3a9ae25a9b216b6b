// Momentum budget of the particle phase: force impulses, wall forces, closure.
#include "../testSystems.hpp"
#include "dpm/diagnostics/momentumBudget.hpp"

#include <gtest/gtest.h>

using namespace dpm;
using namespace dpmTest;

namespace {

double totalMass(const ParticleStore<2>& p)
{
    double m = 0;
    for (double mi : p.mass) m += mi;
    return m;
}

} // namespace

// Free fall without collisions: the gravity impulse is M g t exactly and nothing else acts.
TEST(MomentumBudget, FreeFallImpulseIsWeightTimesTime)
{
    Settings s = box2D(1.0, 1.0);
    s.gravity = {0, -9.81, 0};
    ParticleStore<2> p;
    p.add({0.5, 0.9}, {0.1, 0}, 0.5e-3, 2500, 0);
    Simulation<2> sim(s, p);
    const MomentumSnapshot a = momentumSnapshot(sim);
    for (int k = 0; k < 100; ++k) sim.step();
    const ForceBalance b = meanForces(a, momentumSnapshot(sim));
    ASSERT_EQ(b.forces.size(), 1u);
    EXPECT_EQ(b.forces[0].first, "gravity");
    const double W = totalMass(sim.particles())*9.81;
    EXPECT_NEAR(b.forces[0].second[1], -W, 1e-12*W);
    EXPECT_NEAR(b.momentumRate[1], -W, 1e-12*W);
    for (const auto& w : b.walls) EXPECT_EQ(w[1], 0.0);
}

// A bed settling onto the floor: the budget closes to round-off at every stage (only
// particle-particle collisions, which conserve momentum, are not counted), and once
// at rest the floor carries the whole weight (mean momentum change zero).
TEST(MomentumBudget, FloorCarriesTheWeightOfABedAtRest)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.0);
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    auto sim = makeSimulation<2>(s, fill);
    const double W = totalMass(sim.particles())*9.81;
    const MomentumSnapshot start = momentumSnapshot(sim);
    for (int k = 0; k < 2000; ++k) sim.step();              // 0.2 s: settled
    const MomentumSnapshot settled = momentumSnapshot(sim);
    for (int k = 0; k < 1000; ++k) sim.step();              // 0.1 s at rest
    const MomentumSnapshot end = momentumSnapshot(sim);

    const ForceBalance whole = meanForces(start, end);
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(whole.residual[d], 0.0, 1e-9*W);

    const ForceBalance rest = meanForces(settled, end);
    const double floor = rest.walls[2][1];                  // wall 2: low side of y
    const double sideFriction = rest.wallsNormalTo(0)[1];
    EXPECT_NEAR(floor + sideFriction, W, 0.01*W);           // dp/dt ~ 0 at rest
    EXPECT_GT(floor, 0.5*W);
    EXPECT_NEAR(rest.walls[3][1], 0.0, 1e-12*W);            // nothing touches the lid
    EXPECT_NEAR(rest.wallsNormalTo(0)[0], 0.0, 0.01*W);     // side walls push equally
    std::printf("bed at rest: floor force / weight = %.5f, side-wall friction / weight = %.2e\n",
                floor/W, sideFriction/W);
}
