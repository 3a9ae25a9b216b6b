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
