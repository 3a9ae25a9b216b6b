// Event engine: exact collision sequences, conservation over long runs, list-size independence.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/models/hardSphere/hardSphereModel.hpp"

#include <gtest/gtest.h>

using namespace dpm;
using namespace dpmTest;

// Two disks approaching head-on collide exactly at t = (d - sigma)/u (eq. 2.31) and
// then fly apart; checked through the positions after the step.
TEST(Engine, TwoParticleCollisionTime)
{
    Settings s = box2D(0.02, 0.02);
    ParticleStore<2> p;
    const double u = 0.5, gap = 2e-3;          // surfaces 2 mm apart, closing at 2u
    p.add({0.010 - 0.5e-3 - 0.5*gap, 0.01}, {u, 0}, 0.5e-3, 2500, 0);
    p.add({0.010 + 0.5e-3 + 0.5*gap, 0.01}, {-u, 0}, 0.5e-3, 2500, 0);
    Simulation<2> sim(s, p);
    sim.step();                                 // tc = gap/(2u) = 2 ms > DT
    EXPECT_EQ(sim.stats().particleCollisions, 0);
    sim.step();
    sim.step();
    ASSERT_EQ(sim.stats().particleCollisions, 1);
    const double tc = gap/(2*u), T = 3e-3;
    // after the collision each moves back with speed u for T - tc
    EXPECT_NEAR(sim.particles().r[0][0], 0.010 - 0.5e-3 - u*(T - tc), 1e-15);
    EXPECT_NEAR(sim.particles().v[0][0], -u, 1e-15);
    EXPECT_NEAR(sim.particles().r[0][1], 0.010 + 0.5e-3 + u*(T - tc), 1e-15);
}

// Newton's cradle: a line of five touching spheres hit by a sixth; with e = 1 the
// momentum passes down the line and only the last one leaves, with the speed u.
TEST(Engine, NewtonsCradle)
{
    Settings s = box2D(0.05, 0.01);
    s.domain.dimension = 3;
    s.domain.hi = {0.05, 0.01, 0.01};
    const double R = 0.5e-3, u = 0.3;
    ParticleStore<3> p;
    p.add({0.010, 0.005, 0.005}, {u, 0, 0}, R, 2500, 0);
    for (int k = 0; k < 5; ++k) p.add({0.015 + 2*R*k, 0.005, 0.005}, {0, 0, 0}, R, 2500, 0);
    Simulation<3> sim(s, p);
    for (int k = 0; k < 30; ++k) sim.step();
    ASSERT_GE(sim.stats().particleCollisions, 5);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(sim.particles().v[0][k], 0.0, 1e-12) << "particle " << k;
    EXPECT_NEAR(sim.particles().v[0][5], u, 1e-12);
}

// Elastic periodic gas of 2,000 disks at phi = 0.5: energy constant to 1e-10 relative and
// momentum zero over a million collisions, no overlap at the end.
TEST(Engine, ElasticGasConservesEnergyOverAMillionCollisions)
{
    InitialFill fill;
    Settings s = periodicGas(2, 2000, 0.5, 1e-3, 1.0, 0.0, fill);
    auto sim = makeSimulation<2>(s, fill);
    const double E0 = sim.particles().kineticEnergy();
    while (sim.stats().collisions() < 1000000) sim.step();
    const double E1 = sim.particles().kineticEnergy();
    EXPECT_LT(std::abs(E1 - E0)/E0, 1e-10);
    const auto P = sim.particles().momentum();
    EXPECT_LT(std::hypot(P[0], P[1]), 1e-12*std::sqrt(E0*sim.particles().mass[0]));
    EXPECT_EQ(sim.stats().dissipation.total(), 0.0);
    EventEngine<2>& engine = eventEngineOf(sim.model());
    engine.rebuildLists(sim.time());
    EXPECT_NO_THROW(engine.checkNoOverlap());
    RecordProperty("collisions", std::to_string(sim.stats().collisions()));
}

// The trajectory does not depend on the neighbour-list size or rebuild interval,
// as long as lists are large enough: bit-identical final states.
TEST(Engine, TrajectoryIndependentOfNeighbourListSize)
{
    std::vector<std::vector<double>> finals;
    for (double skin : {0.05, 0.3, 1.0})
        for (double interval : {1e-3, 1e9})
        {
            InitialFill fill;
            Settings s = periodicGas(2, 400, 0.6, 1e-3, 0.9, 0.3, fill);
            s.neighbourList.skin = skin*1e-3;
            s.neighbourList.updateInterval = interval;
            auto sim = makeSimulation<2>(s, fill);
            for (int k = 0; k < 200; ++k) sim.step();
            EXPECT_GT(sim.stats().particleCollisions, 4000);
            std::vector<double> state;
            const auto& p = sim.particles();
            for (int d = 0; d < 2; ++d) { state.insert(state.end(), p.r[d].begin(), p.r[d].end());
                                          state.insert(state.end(), p.v[d].begin(), p.v[d].end()); }
            state.insert(state.end(), p.omega[0].begin(), p.omega[0].end());
            finals.push_back(state);
        }
    for (std::size_t k = 1; k < finals.size(); ++k) EXPECT_TRUE(finals[k] == finals[0]) << "run " << k;
}

// Without the safety rebuild, a list too small for the motion stops the run loudly.
TEST(Engine, TooSmallNeighbourListFailsLoudly)
{
    InitialFill fill;
    Settings s = periodicGas(2, 400, 0.3, 1e-3, 1.0, 0.0, fill);
    s.neighbourList.skin = 0.01e-3;
    s.neighbourList.rebuildOnSkinExit = false;
    auto sim = makeSimulation<2>(s, fill);
    try
    {
        for (int k = 0; k < 100; ++k) sim.step();
        FAIL() << "expected a neighbour-list error";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("neighbour list too small"), std::string::npos) << e.what();
    }
}

// Overlapping or out-of-domain initial particles and bad coefficients are refused.
TEST(Engine, BadInitialStateIsRefused)
{
    Settings s = box2D(0.02, 0.02);
    ParticleStore<2> p;
    p.add({0.010, 0.01}, {0, 0}, 0.5e-3, 2500, 0);
    p.add({0.0109, 0.01}, {0, 0}, 0.5e-3, 2500, 0);
    EXPECT_THROW(Simulation<2>(s, p), Error);
    ParticleStore<2> q;
    q.add({0.0002, 0.01}, {0, 0}, 0.5e-3, 2500, 0);
    EXPECT_THROW(Simulation<2>(s, q), Error);
    ParticleStore<2> ok;
    ok.add({0.01, 0.01}, {0, 0}, 0.5e-3, 2500, 0);
    s.particleParticle.e = 1.2;
    EXPECT_THROW(Simulation<2>(s, ok), Error);
    s.particleParticle.e = 0.9;
    s.particleWall.mu = -0.1;
    EXPECT_THROW(Simulation<2>(s, ok), Error);
    s.particleWall.mu = 0.1;
    s.neighbourList.skin = 0;
    EXPECT_THROW(Simulation<2>(s, ok), Error);
}

// A settling bed with e < 1 and friction under gravity comes to rest: MINCO keeps
// inelastic collapse from stalling the run and the collisions per step stay bounded
// (measured: about 36 per particle per step once at rest with DT = 1e-4 s, 10 layers).
TEST(Engine, SettlingBedComesToRest)
{
    const Settings s = settlingBox2D(0.9, 0.2, 0.33);
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    auto sim = makeSimulation<2>(s, fill);
    const auto E0 = sim.energies();
    long before = 0;
    for (int k = 0; k < 2500; ++k)                // 0.25 s
    {
        if (k == 2000) before = sim.stats().collisions();
        sim.step();
    }
    const auto& p = sim.particles();
    double vmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) vmax = std::max(vmax, std::hypot(p.v[0][i], p.v[1][i]));
    EXPECT_LT(vmax, 0.01);                         // at rest: jitter of order g DT = 1e-3 m/s
    EXPECT_LT(sim.energies().potential, E0.potential);
    const double perParticleStep = (sim.stats().collisions() - before)/(500.0*p.size());
    EXPECT_LT(perParticleStep, 100.0);
    EXPECT_LT(sim.stats().maxCollisionsInStep, 200*static_cast<long>(p.size()));
    std::printf("settling bed at rest: %.1f collisions per particle per step, max %ld in one step, vmax %.3g m/s\n",
                perParticleStep, static_cast<long>(sim.stats().maxCollisionsInStep), vmax);
}

// A row that fits exactly between two walls jams: with e < 1 the collisions between
// its members pile up without end. The run must stop loudly, not hang.
TEST(Engine, JammedRowStopsWithInelasticCollapseError)
{
    Settings s = box2D(0.008, 0.004);             // exactly 8 diameters wide
    s.particleParticle = {0.5, 0.0, 0.0};
    s.particleWall = {0.5, 0.0, 0.0};
    s.minco = 0;
    s.deltaT = 1e-3;
    s.maxCollisionsPerParticleStep = 1000;
    ParticleStore<2> p;
    for (int k = 0; k < 8; ++k) p.add({0.0005 + 0.001*k, 0.002}, {k == 0 ? 0.1 : 0.0, 0}, 0.5e-3, 2500, 0);
    Simulation<2> sim(s, p);
    try
    {
        for (int k = 0; k < 10; ++k) sim.step();
        FAIL() << "expected an inelastic-collapse error";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("inelastic collapse"), std::string::npos) << e.what();
    }
}
