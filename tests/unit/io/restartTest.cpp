// Exact restart: a run saved at a step boundary and restored continues bit-identically.
#include "../testSystems.hpp"
#include "dpm/diagnostics/energyBudget.hpp"
#include "dpm/core/error.hpp"
#include "dpm/io/stateFile.hpp"
#include "dpm/io/timeSeries.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace dpm;
using namespace dpmTest;

namespace {

std::string scratch(const char* name)
{
    return (std::filesystem::temp_directory_path()/name).string();
}

//- Rewrites a state file's format.version (-1: removes it, as in files of older builds).
void setFormatVersion(const std::string& file, std::int64_t version)
{
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    if (H5Lexists(f, "format.version", H5P_DEFAULT) > 0) H5Ldelete(f, "format.version", H5P_DEFAULT);
    if (version >= 0)
    {
        const hsize_t n = 1;
        const hid_t space = H5Screate_simple(1, &n, nullptr);
        const hid_t set = H5Dcreate2(f, "format.version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &version);
        H5Dclose(set);
        H5Sclose(space);
    }
    H5Fclose(f);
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

// A restart with another DT (a user's legitimate change between runs) continues from the saved
// time: each step then advances the clock by the new DT exactly (the clock once counted the saved
// steps with the new DT: a state saved at 0.03 s after 300 steps of 1e-4 s resumed at 0.06 s).
TEST(Restart, AnotherDeltaTContinuesFromTheSavedTime)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.3);
    InitialFill fill;
    fill.nParticles = 100;
    Simulation<2> a = makeSimulation<2>(s, fill);
    for (int k = 0; k < 300; ++k) a.step();
    const std::string file = scratch("dpmRestartDeltaT.h5");
    {
        StateWriter w(file);
        a.save(w);
        w.commit();
    }
    const double saved = a.time();
    s.deltaT = 2*s.deltaT;
    Simulation<2> b = makeSimulation<2>(s, fill);
    {
        const StateReader r(file);
        b.restore(r);
    }
    std::remove(file.c_str());
    EXPECT_EQ(b.time(), saved);
    for (int k = 0; k < 10; ++k) b.step();
    // 10 steps of the new DT from the saved time: to the last bit of the sum's rounding
    EXPECT_NEAR(b.time(), saved + 10*s.deltaT, 1e-12*saved);
    for (double t : b.particles().t) EXPECT_LE(t, b.time());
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

// A state is refused when it does not belong to the case: particles of another diameter
// (the species' diameter changed), or a later format version; a file without
// format.version (written before it existed) is version 0 and still loads.
TEST(Restart, ForeignSpeciesAndNewerFormatAreRefusedOlderFormatLoads)
{
    const Settings s = settlingBox2D(0.9, 0.2, 0.3);
    InitialFill fill;
    fill.nParticles = 50;
    Simulation<2> a = makeSimulation<2>(s, fill);
    for (int k = 0; k < 10; ++k) a.step();
    const std::string file = scratch("dpmRestartVersion.h5");
    {
        StateWriter w(file);
        a.save(w);
        w.commit();
    }
    auto message = [&](const Settings& settings)
    {
        Simulation<2> b = makeSimulation<2>(settings, fill);
        try { b.restore(StateReader(file)); }
        catch (const Error& e) { return std::string(e.what()); }
        return std::string("accepted");
    };
    EXPECT_EQ(StateReader(file).formatVersion(), stateFormatVersion);
    EXPECT_EQ(message(s), "accepted");
    Settings bigger = s;
    bigger.species[0].radius *= 1.01;
    const std::string species = message(bigger);
    EXPECT_NE(species.find("the state belongs to another case"), std::string::npos) << species;

    // without format.version (a file of an older build): version 0, loads
    setFormatVersion(file, -1);
    EXPECT_EQ(StateReader(file).formatVersion(), 0);
    EXPECT_EQ(message(s), "accepted");
    // a later format version is refused by name
    setFormatVersion(file, stateFormatVersion + 1);
    std::string newer;
    try { StateReader r(file); }
    catch (const Error& e) { newer = e.what(); }
    EXPECT_NE(newer.find("has format version " + std::to_string(stateFormatVersion + 1)), std::string::npos) << newer;
    std::remove(file.c_str());
}

// A time series restarted by a version with one more column: the rows up to the restart time
// stay, padded with nan, under the new header; later rows go; a header of other columns is refused.
TEST(Restart, TimeSeriesOfAnOlderVersionTakesTheNewColumns)
{
    const std::string path = ::testing::TempDir() + "/series.dat";
    {
        std::ofstream out(path);
        out << "# time a\n0.1 1\n0.2 2\n0.3 3\n";
    }
    {
        auto file = dpm::openTimeSeries(path, {"time", "a", "b"}, 0.2);
        dpm::writeTimeSeriesRow(file, {0.3, 4, 5});
    }
    std::ifstream in(path);
    std::stringstream all;
    all << in.rdbuf();
    EXPECT_EQ(all.str(), "# time a b\n0.1 1 nan\n0.2 2 nan\n0.3 4 5\n");
    EXPECT_THROW(dpm::openTimeSeries(path, {"time", "c"}, 0.2), dpm::Error);
}
