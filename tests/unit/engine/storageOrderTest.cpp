// Settings that change speed only: bit-identical trajectories for any sortInterval (the engine's Morton
// re-ordering of its storage) and any thread count (the re-prediction's merge of the threads' bests).
#include "../testSystems.hpp"
#include "dpm/models/hardSphere/hardSphereModel.hpp"

#include <gtest/gtest.h>

using namespace dpm;
using namespace dpmTest;

namespace {

//- After the steps, in the store's order: positions, velocities, angular velocities and the
//  TC model's memory; the counters and the dissipated energy.
struct Final
{
    std::vector<double> state;
    std::int64_t collisions = 0, tcElastic = 0, listBuilds = 0;
    double dissipated = 0;
};

template<int D>
Final finalState(const Settings& s, const InitialFill& fill, int steps)
{
    auto sim = makeSimulation<D>(s, fill);
    for (int k = 0; k < steps; ++k) sim.step();
    const auto& p = sim.particles();
    Final f;
    for (int d = 0; d < D; ++d) { f.state.insert(f.state.end(), p.r[d].begin(), p.r[d].end());
                                  f.state.insert(f.state.end(), p.v[d].begin(), p.v[d].end()); }
    for (const auto& w : p.omega) f.state.insert(f.state.end(), w.begin(), w.end());
    const auto& last = eventEngineOf(sim.model()).lastCollisionTimes();
    f.state.insert(f.state.end(), last.begin(), last.end());
    const auto& st = sim.stats();
    f.collisions = st.collisions();
    f.tcElastic = st.tcElasticCollisions;
    f.listBuilds = st.listBuilds;
    f.dissipated = st.dissipation.total();
    return f;
}

//- Every run bit for bit the first: state, counters, dissipated energy.
void expectSame(const std::vector<Final>& runs)
{
    for (std::size_t k = 1; k < runs.size(); ++k)
    {
        EXPECT_TRUE(runs[k].state == runs[0].state) << "run " << k;
        EXPECT_EQ(runs[k].collisions, runs[0].collisions) << "run " << k;
        EXPECT_EQ(runs[k].tcElastic, runs[0].tcElastic) << "run " << k;
        EXPECT_EQ(runs[k].dissipated, runs[0].dissipated) << "run " << k;
    }
}

//- Runs with sortInterval 0 (the store's order), 1 and 7: expected bit for bit the same.
template<int D>
void expectSameForAnyOrder(const Settings& base, const InitialFill& fill, int steps, std::int64_t minCollisions)
{
    std::vector<Final> runs;
    for (int interval : {0, 1, 7})
    {
        Settings s = base;
        s.neighbourList.sortInterval = interval;
        runs.push_back(finalState<D>(s, fill, steps));
    }
    ASSERT_GT(runs[0].collisions, minCollisions);       // the runs did collide
    EXPECT_GT(runs[0].dissipated, 0);
    // re-ordering remakes the lists: one build unsorted, one a step when sorting every step
    EXPECT_EQ(runs[0].listBuilds, 1);
    EXPECT_EQ(runs[1].listBuilds, steps);
    expectSame(runs);
}

//- Runs on 1, 2 and 3 threads (and 1 again, so that the tests after run on one): bit for bit the same.
template<int D>
void expectSameForAnyThreads(const Settings& base, const InitialFill& fill, int steps, std::int64_t minCollisions)
{
    std::vector<Final> runs;
    for (int threads : {1, 2, 3, 1})
    {
        Settings s = base;
        s.nThreads = threads;
        runs.push_back(finalState<D>(s, fill, steps));
    }
    ASSERT_GT(runs[0].collisions, minCollisions);
    expectSame(runs);
}

//- Rough inelastic disks (600 at 0.5) or spheres (800 at 0.3) in periodic boxes, the TC model on.
Settings roughGas(int D, InitialFill& fill)
{
    Settings s = D == 2 ? periodicGas(2, 600, 0.5, 1e-3, 0.9, 0.2, fill) : periodicGas(3, 800, 0.3, 1e-3, 0.9, 0.2, fill);
    s.tcContactDuration = 1e-5;
    return s;
}

} // namespace

// The re-prediction after each step's kick runs on the threads given; each thread's bests are merged
// by time, then partner, so the events and the trajectory do not depend on the count. A rough
// inelastic disk and sphere gases with the TC model, and the settling box (walls, gravity).
TEST(ThreadCount, TrajectoriesBitIdentical)
{
    InitialFill fill2, fill3;
    expectSameForAnyThreads<2>(roughGas(2, fill2), fill2, 60, 2000);
    expectSameForAnyThreads<3>(roughGas(3, fill3), fill3, 60, 2000);
    {
        InitialFill fill;
        fill.nParticles = 150;
        fill.granularTemperature = 0.01;
        fill.seed = 5;
        expectSameForAnyThreads<2>(settlingBox2D(0.8, 0.0, 0.0), fill, 400, 2000);
    }
}

// Rough inelastic disks and spheres in periodic boxes, the TC model on (its memory moves with
// the particles): re-ordered every step or every 7th, everything comes out bit for bit.
TEST(StorageOrder, PeriodicRoughGasesBitIdentical)
{
    InitialFill fill2, fill3;
    expectSameForAnyOrder<2>(roughGas(2, fill2), fill2, 60, 2000);
    expectSameForAnyOrder<3>(roughGas(3, fill3), fill3, 60, 2000);
}

// Walls and gravity: the settling box of the engine tests, smooth inelastic disks.
TEST(StorageOrder, SettlingBoxBitIdentical)
{
    InitialFill fill;
    fill.nParticles = 150;
    fill.granularTemperature = 0.01;
    fill.seed = 5;
    Settings s = settlingBox2D(0.8, 0.0, 0.0);
    expectSameForAnyOrder<2>(s, fill, 400, 2000);
}
