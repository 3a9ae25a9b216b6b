// Exact restart: a run saved at a step boundary and restored continues bit-identically.
#include "../testSystems.hpp"
#include "dpm/diagnostics/energyBudget.hpp"
#include "dpm/core/error.hpp"
#include "dpm/io/stateFile.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

using namespace dpm;
using namespace dpmTest;

namespace {

std::string scratch(const char* name)
{
    return (std::filesystem::temp_directory_path()/name).string();
}

} // namespace

// Run 300 steps, save, run 300 more; a second simulation restored from the file runs the
// same 300: positions, velocities, spins, clock, collision counts, dissipation and the
// energy budget agree exactly (not to a tolerance).
TEST(Restart, ContinuesBitIdentically)
{
    const Settings s = settlingBox2D(0.9, 0.2, 0.3);
    InitialFill fill;
    fill.nParticles = 100;
    fill.granularTemperature = 0.01;
    Simulation<2> a = makeSimulation<2>(s, fill);
    EnergyBudget<2> budgetA(a);
    for (int k = 0; k < 300; ++k) a.step();
    const std::string file = scratch("dpmRestartTest.h5");
    {
        StateWriter w(file);
        a.save(w);
        budgetA.save(w);
        w.commit();
    }
    for (int k = 0; k < 300; ++k) a.step();

    InitialFill other = fill;
    other.seed = 99;                                  // another start, overwritten by the restore
    Simulation<2> b = makeSimulation<2>(s, other);
    EnergyBudget<2> budgetB(b);
    {
        const StateReader r(file);
        b.restore(r);
        budgetB.restore(r);
    }
    for (int k = 0; k < 300; ++k) b.step();
    std::remove(file.c_str());

    const auto& pa = a.particles();
    const auto& pb = b.particles();
    EXPECT_EQ(a.time(), b.time());
    for (int d = 0; d < 2; ++d)
    {
        EXPECT_EQ(pa.r[d], pb.r[d]);
        EXPECT_EQ(pa.v[d], pb.v[d]);
    }
    EXPECT_EQ(pa.omega[0], pb.omega[0]);
    EXPECT_EQ(a.stats().collisions(), b.stats().collisions());
    EXPECT_EQ(a.stats().dissipation.total(), b.stats().dissipation.total());
    EXPECT_EQ(budgetA.now().closureError, budgetB.now().closureError);
    EXPECT_EQ(budgetA.now().fDsp, budgetB.now().fDsp);
    EXPECT_GT(a.stats().collisions(), 10000);
}

// A state file missing an entry is refused naming the entry; one saved by another
// particle model (no sim.model.hardSphere marker) is refused naming the model.
TEST(Restart, IncompleteOrForeignStateIsRefused)
{
    const std::string file = scratch("dpmRestartBad.h5");
    auto refusal = [&](bool withModel)
    {
        {
            StateWriter w(file);
            w.put("sim.clock.time", 0.0);
            if (withModel) w.putInts("sim.model.hardSphere", {1});
            w.commit();
        }
        Simulation<2> sim = makeSimulation<2>(settlingBox2D(0.9, 0.2, 0.3), InitialFill{});
        try
        {
            sim.restore(StateReader(file));
        }
        catch (const Error& e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    const std::string missing = refusal(true), foreign = refusal(false);
    EXPECT_NE(missing.find("has no entry sim.radius"), std::string::npos) << missing;
    EXPECT_NE(foreign.find("was not saved by particleModel hardSphere"), std::string::npos) << foreign;
    std::remove(file.c_str());
    EXPECT_THROW(StateReader(scratch("noSuchDpmState.h5")), Error);
}
