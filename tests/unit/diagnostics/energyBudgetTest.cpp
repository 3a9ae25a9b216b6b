// Energy budget, eqs. 2.57-2.64: closure, zero dissipation for ideal collisions, fractions.
#include "../testSystems.hpp"
#include "dpm/diagnostics/energyBudget.hpp"

#include <gtest/gtest.h>

using namespace dpm;
using namespace dpmTest;

namespace {

InitialFill fill100()
{
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    return fill;
}

} // namespace

// A bed settling without gas (e = 0.9, mu = 0.2): E_kin + E_rot + E_pot + E_dsp stays
// E_tot^0 (eq. 2.62 with E_drag = E_buoy = 0) to round-off at every step, where E_pot
// changes by the work of the gravity kicks; the positional E_pot of eq. 2.59 follows
// it within the kicks' splitting error (first order in DT), reported beside it.
TEST(EnergyBudget, SettlingWithoutGasConservesTotalEnergy)
{
    Simulation<2> sim = makeSimulation<2>(settlingBox2D(0.9, 0.2, 0.0), fill100());
    const EnergyBudget<2> budget(sim);
    double worst = 0;
    for (int k = 0; k < 1500; ++k)
    {
        sim.step();
        worst = std::max(worst, std::abs(budget.now().closureError));
    }
    const EnergyBudgetRow r = budget.now();
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(r.dissipated.particleNormal, 0.0);
    EXPECT_GT(r.dissipated.particleTangential + r.dissipated.wallTangential, 0.0);
    EXPECT_GT(r.rotational, 0.0);
    EXPECT_NEAR(r.fKin + r.fRot + r.fPot + r.fDsp, 1.0, 1e-12);
    // the bed lost potential energy and dissipated it; the kicks' potential is within 1% of it
    const double released = r.initialTotal - r.potential;
    EXPECT_GT(released, 0.0);
    EXPECT_LT(std::abs(r.potential - r.potentialKicks), 0.01*released);
    std::printf("settled: E_dsp / released E_pot = %.4f, splitting error / released = %.2e\n",
                r.dissipated.total()/released, (r.potential - r.potentialKicks)/released);
}

// e = 1 and mu = 0: collisions dissipate nothing, exactly, and energy is conserved.
TEST(EnergyBudget, IdealCollisionsDissipateNothing)
{
    Settings s = settlingBox2D(1.0, 0.0, 0.0);
    s.minco = 0;
    Simulation<2> sim = makeSimulation<2>(s, fill100());
    const EnergyBudget<2> budget(sim);
    for (int k = 0; k < 500; ++k) sim.step();
    const EnergyBudgetRow r = budget.now();
    EXPECT_GT(sim.stats().collisions(), 1000);
    EXPECT_EQ(r.dissipated.total(), 0.0);
    EXPECT_LT(std::abs(r.closureError), 1e-12);
    EXPECT_EQ(r.rotational, 0.0);                   // no friction: no rotation modelled
}

// A gas force named "drag" (here a constant upward acceleration 0.5 g) is E_drag of
// eq. 2.60 and enters the denominator of eq. 2.64; the budget still closes.
TEST(EnergyBudget, DragWorkIsCountedAsInput)
{
    Simulation<2> sim = makeSimulation<2>(settlingBox2D(0.9, 0.2, 0.0), fill100());
    auto& drag = static_cast<ParticleAcceleration<2>&>(sim.addForce(std::make_unique<ParticleAcceleration<2>>(ForceRole::drag)));
    drag.a[0].assign(sim.particles().size(), 0.0);
    drag.a[1].assign(sim.particles().size(), 0.5*9.81);
    const EnergyBudget<2> budget(sim);
    for (int k = 0; k < 1000; ++k) sim.step();
    const EnergyBudgetRow r = budget.now();
    EXPECT_LT(r.drag, 0.0);                         // the bed falls against it
    const double gravityWork = sim.forceTotals(ForceRole::gravity).work;
    EXPECT_NEAR(r.drag, -0.5*gravityWork, 0.01*std::abs(gravityWork));   // half of g, opposed
    EXPECT_LT(std::abs(r.closureError), 1e-12);
    EXPECT_DOUBLE_EQ(r.denominator(), r.initialTotal + r.drag);
}
