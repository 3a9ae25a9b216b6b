// The particle-model seam: selection by name, the default, refusal of unknown names, force roles.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/models/hardSphere/hardSphereModel.hpp"

#include <gtest/gtest.h>

using namespace dpm;

// The default is the thesis's model; it is the one Simulation runs.
TEST(ParticleModel, DefaultIsHardSphere)
{
    const Settings s;
    EXPECT_EQ(s.particleModel, "hardSphere");
    Simulation<2> sim = dpmTest::makeSimulation<2>(dpmTest::settlingBox2D(0.9, 0.2, 0.3), InitialFill{});
    EXPECT_EQ(sim.model().type(), "hardSphere");
    EXPECT_NO_THROW(eventEngineOf(sim.model()).checkNoOverlap());
}

// An unknown name is refused with every valid name in the message.
TEST(ParticleModel, UnknownNameListsTheValidOnes)
{
    Settings s = dpmTest::settlingBox2D(0.9, 0.2, 0.3);
    s.particleModel = "softSpheres";
    ParticleStore<2> p;
    try
    {
        makeParticleModel<2>(p, s, 0.0);
        FAIL() << "accepted particleModel softSpheres";
    }
    catch (const Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("Unknown particleModel softSpheres"), std::string::npos) << what;
        for (const std::string& name : particleModelNames())
            EXPECT_NE(what.find(name), std::string::npos) << what;
    }
}

// Each force role at most once: a second drag force is refused by its role's name.
TEST(ParticleModel, ForceRolesAreUnique)
{
    Simulation<2> sim = dpmTest::makeSimulation<2>(dpmTest::settlingBox2D(0.9, 0.2, 0.3), InitialFill{});
    sim.addForce(std::make_unique<ParticleAcceleration<2>>(ForceRole::drag));
    EXPECT_THROW(sim.addForce(std::make_unique<ParticleAcceleration<2>>(ForceRole::drag)), Error);
    EXPECT_EQ(roleName(ForceRole::pressureGradient), "pressureGradient");
    const auto roles = sim.forceRoles();
    EXPECT_EQ(roles.front(), ForceRole::gravity);    // settlingBox2D has gravity, applied first
    EXPECT_EQ(roles.back(), ForceRole::drag);
}

// A model switch at a restart: a hardSphere state continues as softSphere (hard spheres never
// overlap, so the soft contacts start afresh) with the particles, clock and collision counts
// carried over, and its energy budget intact: kinetic + potential + dissipated energy after
// 200 soft steps equal the start's plus gravity's work within the soft integrator's error
// (1% of the dissipated energy here). The reverse is refused by name: soft contacts overlap.
TEST(ParticleModel, HardSphereStateContinuesAsSoftSphere)
{
    Settings s = dpmTest::settlingBox2D(0.9, 0.2, 0.0);
    InitialFill fill;
    fill.nParticles = 100;
    Simulation<2> hard = dpmTest::makeSimulation<2>(s, fill);
    for (int k = 0; k < 100; ++k) hard.step();
    MemoryState saved;
    hard.save(saved);
    EXPECT_EQ(savedParticleModel(saved), "hardSphere");
    Settings soft = s;
    soft.particleModel = "softSphere";
    soft.softSphere.impactVelocity = 0.5;
    Simulation<2> b = dpmTest::makeSimulation<2>(soft, fill);
    b.restore(saved);
    EXPECT_EQ(b.time(), hard.time());
    EXPECT_EQ(b.stats().particleCollisions, hard.stats().particleCollisions);
    EXPECT_EQ(b.particles().r[1], hard.particles().r[1]);
    const auto e0 = b.energies();
    const double d0 = b.stats().dissipation.total();
    for (int k = 0; k < 200; ++k) b.step();
    const auto e1 = b.energies();
    const double dissipated = b.stats().dissipation.total() - d0;
    EXPECT_GT(dissipated, 0.0);
    const double before = e0.kinetic + e0.rotational + e0.potential + e0.elastic;
    const double after = e1.kinetic + e1.rotational + e1.potential + e1.elastic + dissipated;
    EXPECT_NEAR((after - before)/dissipated, 0.0, 0.01);
    MemoryState softState;
    b.save(softState);
    Simulation<2> back = dpmTest::makeSimulation<2>(s, fill);
    try
    {
        back.restore(softState);
        FAIL() << "a hardSphere run took a softSphere state";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("(saved by particleModel softSphere)"), std::string::npos) << e.what();
    }
}
