// Particles leaving and arriving between steps (Simulation::exchange): the energy budget closes to
// round-off with the flux terms, the rest keep their order and ids, a restart mid-exchange continues bit
// for bit, an overlapping arrival and the soft-sphere model are refused by name.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/diagnostics/energyBudget.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace dpm;
using namespace dpmTest;

namespace {

//- A hopper in the settling box: particles whose centre lies below 3 mm leave; one arrives at a free
//  spot near the top (the first of a row of candidate spots at least a diameter from every particle
//  and 1.01 radii from the walls) moving down at 0.1 m/s, spinning at 10 rad/s.
void hopperExchange(Simulation<2>& sim)
{
    const auto& p = sim.particles();
    const double T = sim.time(), R = sim.settings().species[0].radius, rho = sim.settings().species[0].density;
    std::vector<char> leave(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) leave[i] = p.positionAt(1, i, T) < 3e-3;
    ParticleStore<2> arrive;
    arrive.enableRotation(true);
    for (double x = 1.01*R; x < 0.0105 - 1.01*R; x += 0.3*R)
    {
        const double y = 0.019;
        bool free = true;
        for (std::size_t i = 0; i < p.size() && free; ++i)
            free = std::hypot(p.positionAt(0, i, T) - x, p.positionAt(1, i, T) - y) > 2.0*R*(1 + 1e-6);
        if (!free) continue;
        arrive.add({x, y}, {0.0, -0.1}, R, rho, 0, T);
        arrive.omega[0].back() = 10.0;
        break;
    }
    sim.exchange(leave, arrive);
}

} // namespace

// The hopper over 400 steps, an exchange every 10: the budget (eqs. 2.62 and 6.8) closes to
// round-off after each, with particles both leaving and arriving; the ids stay unique.
TEST(ParticleExchange, EnergyBudgetClosesWithTheFluxTerms)
{
    const Settings s = settlingBox2D(0.9, 0.2, 0.0);
    InitialFill fill;
    fill.nParticles = 60;
    fill.granularTemperature = 0.01;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    EnergyBudget<2> budget(sim);
    double worst = 0;
    for (int k = 1; k <= 400; ++k)
    {
        sim.step();
        if (k % 10 == 0) hopperExchange(sim);
        worst = std::max(worst, std::fabs(budget.now().closureError));
    }
    EXPECT_GT(sim.outflow().count, 5);          // particles reached the drain ...
    EXPECT_GT(sim.inflow().count, 20);          // ... and arrived (one an exchange, where a spot was free)
    EXPECT_LT(worst, 1e-12);                    // round-off (measured 2e-16; the potentials counted twice gave 0.39)
    const EnergyBudgetRow r = budget.now();
    EXPECT_DOUBLE_EQ(r.inflow, sim.inflow().energy());
    EXPECT_DOUBLE_EQ(r.outflow, sim.outflow().energy());
    std::vector<std::int64_t> ids = sim.particles().id;
    std::sort(ids.begin(), ids.end());
    EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
    EXPECT_EQ(ids.back(), 60 + sim.inflow().count - 1);     // the arrivals got 60, 61, ...
}

// Leaving keeps the others in their order; an arrival that overlaps a particle is refused.
TEST(ParticleExchange, OrderKeptAndOverlapRefused)
{
    const Settings s = settlingBox2D(0.9, 0.0, 0.0);
    InitialFill fill;
    fill.nParticles = 30;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    std::vector<char> leave(30, 0);
    leave[3] = leave[17] = 1;
    const std::vector<std::int64_t> before = sim.particles().id;
    const double x0 = sim.particles().r[0][0], y0 = sim.particles().r[1][0];
    sim.exchange(leave, ParticleStore<2>{});
    std::vector<std::int64_t> want;
    for (std::size_t i = 0; i < before.size(); ++i) if (!leave[i]) want.push_back(before[i]);
    EXPECT_EQ(sim.particles().id, want);
    ParticleStore<2> onTop;
    onTop.add({x0, y0}, {0, 0}, s.species[0].radius, s.species[0].density, 0, sim.time());
    EXPECT_THROW(sim.exchange(std::vector<char>(28, 0), onTop), Error);
}

// A restart between exchanges continues bit for bit: positions, velocities, flux sums, budget.
TEST(ParticleExchange, RestartContinuesBitIdentically)
{
    const Settings s = settlingBox2D(0.9, 0.2, 0.0);
    InitialFill fill;
    fill.nParticles = 60;
    fill.granularTemperature = 0.01;
    auto run = [](Simulation<2>& sim, int from, int to) {
        for (int k = from + 1; k <= to; ++k) { sim.step(); if (k % 10 == 0) hopperExchange(sim); }
    };
    Simulation<2> a = makeSimulation<2>(s, fill);
    EnergyBudget<2> budgetA(a);
    run(a, 0, 205);
    MemoryState state;
    a.save(state);
    budgetA.save(state);
    run(a, 205, 400);
    InitialFill other = fill;
    other.seed = 7;
    Simulation<2> b = makeSimulation<2>(s, other);
    EnergyBudget<2> budgetB(b);
    b.restore(state);
    budgetB.restore(state);
    run(b, 205, 400);
    for (int d = 0; d < 2; ++d)
    {
        EXPECT_EQ(a.particles().r[d], b.particles().r[d]);
        EXPECT_EQ(a.particles().v[d], b.particles().v[d]);
    }
    EXPECT_EQ(a.particles().id, b.particles().id);
    EXPECT_EQ(a.inflow().energy(), b.inflow().energy());
    EXPECT_EQ(a.outflow().count, b.outflow().count);
    EXPECT_EQ(budgetA.now().closureError, budgetB.now().closureError);
}

// The soft-sphere model cannot take particles in or out yet: refused, naming the model.
TEST(ParticleExchange, SoftSphereRefuses)
{
    Settings s = settlingBox2D(0.9, 0.0, 0.0);
    s.particleModel = "softSphere";
    InitialFill fill;
    fill.nParticles = 20;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    std::vector<char> leave(20, 0);
    leave[0] = 1;
    try { sim.exchange(leave, ParticleStore<2>{}); FAIL() << "no error"; }
    catch (const Error& e) { EXPECT_NE(std::string(e.what()).find("softSphere cannot take particles"), std::string::npos); }
}

namespace {

//- A 2 x 5 cm box without gas: a feed at the top (zone 3 diameters, 0.5 m/s down, 200 particles of
//  1 mm per second through the 2 cm x 1 mm face) and a drain at the floor (zone 2 diameters).
Settings hopper(double massFlux)
{
    Settings s = box2D(0.02, 0.05);
    s.gravity = {0, -9.81, 0};
    s.deltaT = 1e-4;
    s.particleParticle = s.particleWall = {0.9, 0.0, 0.0};
    FluxRuleSettings feed;
    feed.name = "top";
    feed.feed = true;
    feed.axis = 1;
    feed.hi = true;
    feed.zone = 3;
    feed.massFlux = massFlux;
    feed.velocity = {0, -0.5, 0};
    feed.depth = 1e-3;
    FluxRuleSettings drain;
    drain.name = "floor";
    drain.axis = 1;
    drain.hi = false;
    drain.zone = 2;
    s.fluxRules = {feed, drain};
    return s;
}

double particleMass(const Settings& s) { return s.species[0].density*4.0/3.0*M_PI*std::pow(s.species[0].radius, 3); }

} // namespace

// Steady hold-up against mass conservation: 200 particles/s, each present from its arrival until the
// first exchange after its centre falls below 2 mm: free fall from the zone's mid-height (4.75 cm) at
// 0.5 m/s, t = (sqrt(v0^2 + 2 g dh) - v0)/g = 58.0 ms, plus half an exchange interval (0.5 ms); the hold-up
// is 200 x 58.5 ms = 11.7 particles. Tolerance 5%: the arrivals are regular (one every 5 exchanges) and
// the mean over 0.2 s (3.4 transit times) is within one particle's share of that (measured 11.89).
TEST(ParticleFlux, SteadyHoldUpIsFeedRateTimesTransitTime)
{
    Settings s = hopper(0.0);
    const double rate = 200, area = 0.02*1e-3;
    s.fluxRules[0].massFlux = rate*particleMass(s)/area;
    ParticleStore<2> one;
    one.add({0.01, 0.025}, {0, 0}, s.species[0].radius, s.species[0].density, 0);
    Simulation<2> sim(s, one);
    EnergyBudget<2> budget(sim);
    double sum = 0, worst = 0;
    int samples = 0;
    for (int k = 1; k <= 3000; ++k)
    {
        sim.step();
        worst = std::max(worst, std::fabs(budget.now().closureError));
        if (k > 1000) { sum += static_cast<double>(sim.particles().size()); ++samples; }
    }
    const double g = 9.81, v0 = 0.5, dh = 0.0475 - 0.002;
    const double transit = (std::sqrt(v0*v0 + 2*g*dh) - v0)/g + 0.5e-3;
    EXPECT_NEAR(sum/samples, rate*transit, 0.05*rate*transit);
    std::printf("hold-up %.4f particles, expected %.4f\n", sum/samples, rate*transit);
    EXPECT_NEAR(sim.inflow().count, std::floor(rate*0.3 + 1e-9), 1.0);   // the carried fraction: one at most
    EXPECT_NEAR(sim.inflow().mass, sim.inflow().count*particleMass(s), 1e-15);
    EXPECT_LT(worst, 1e-12);
    EXPECT_LE(sim.stats().particleCollisions, 5);      // dilute: each falls nearly alone (measured 1)
}

// A flux whose particles per exchange cannot fit in the feed's zone is refused before the run, naming
// the numbers and the settings to change.
TEST(ParticleFlux, AFluxThatCannotFitIsRefused)
{
    const Settings s = hopper(1e5);
    try { Simulation<2> sim(s, ParticleStore<2>{}); FAIL() << "no error"; }
    catch (const Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("do not fit in its zone"), std::string::npos) << m;
        EXPECT_NE(m.find("raise zone"), std::string::npos) << m;
    }
}

// A restart in the middle of the feed continues bit for bit: the feed's carried fraction and its random
// stream are restart entries (flux.rule.top.state).
TEST(ParticleFlux, RestartMidFeedContinuesBitIdentically)
{
    Settings s = hopper(0.0);
    s.fluxRules[0].massFlux = 200*particleMass(s)/(0.02*1e-3);
    ParticleStore<2> one;
    one.add({0.01, 0.025}, {0, 0}, s.species[0].radius, s.species[0].density, 0);
    Simulation<2> a(s, one);
    for (int k = 0; k < 1234; ++k) a.step();
    MemoryState state;
    a.save(state);
    for (int k = 0; k < 1000; ++k) a.step();
    Simulation<2> b(s, one);
    b.restore(state);
    for (int k = 0; k < 1000; ++k) b.step();
    ASSERT_EQ(a.particles().size(), b.particles().size());
    for (int d = 0; d < 2; ++d) EXPECT_EQ(a.particles().r[d], b.particles().r[d]);
    EXPECT_EQ(a.particles().id, b.particles().id);
    EXPECT_EQ(a.inflow().count, b.inflow().count);
    EXPECT_GT(a.outflow().count, 20);       // 200/s over 0.22 s less the first transit: about 33 left
}

namespace {

//- The hopper of above with its feed recycling the floor's drain instead of a mass flux.
Settings recyclingHopper()
{
    Settings s = hopper(0.0);
    s.fluxRules[0].recycle = "floor";
    return s;
}

} // namespace

// A feed that recycles a drain keeps the count: 40 particles fall through the 5 cm box, each that reaches
// the floor's zone is fed back at the top at the same exchange (the zone is empty: every one fits), so
// the count is 40 after every step, what arrives is what left (count and mass, exactly: the same masses
// summed in the same order) and the budget closes to round-off.
TEST(ParticleFlux, ARecyclingFeedKeepsTheCountAndTheMass)
{
    const Settings s = recyclingHopper();
    InitialFill fill;
    fill.nParticles = 40;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    EnergyBudget<2> budget(sim);
    double worst = 0;
    std::size_t fewest = 40, most = 40;
    for (int k = 1; k <= 3000; ++k)
    {
        sim.step();
        fewest = std::min(fewest, sim.particles().size());
        most = std::max(most, sim.particles().size());
        worst = std::max(worst, std::fabs(budget.now().closureError));
    }
    EXPECT_EQ(fewest, 40u);
    EXPECT_EQ(most, 40u);
    EXPECT_GT(sim.outflow().count, 40);     // each fell 4.5 cm at least once in 0.3 s (free fall: 96 ms)
    EXPECT_EQ(sim.inflow().count, sim.outflow().count);
    EXPECT_EQ(sim.inflow().mass, sim.outflow().mass);
    EXPECT_LT(worst, 1e-12);
}

// A recycling feed names one of the case's drains; another name is refused with the drains listed.
TEST(ParticleFlux, RecyclingAnUnknownDrainIsRefused)
{
    Settings s = recyclingHopper();
    s.fluxRules[0].recycle = "lid";
    try { Simulation<2> sim(s, ParticleStore<2>{}); FAIL() << "no error"; }
    catch (const Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("recycle lid is not a drain of the case; its drains: floor"), std::string::npos) << m;
    }
}

namespace {

//- A 1.01 cm x 5 cm box without gravity: a square packing of 3 x 10 disks resting on the floor fills the
//  recycling feed's zone (3 diameters from the floor: no hole of a square packing holds a disk, nor the 0.1 mm left at the side), and n
//  disks in rows of ten near the lid rise in the lid's drain (zone 4 diameters) at 1 m/s.
Simulation<2> packedFeed(int n)
{
    Settings s = box2D(0.0101, 0.05);
    s.deltaT = 1e-4;
    FluxRuleSettings feed, drain;
    feed.name = "floor";
    feed.feed = true;
    feed.hi = false;
    feed.zone = 3;
    feed.recycle = "lid";
    drain.name = "lid";
    drain.zone = 4;
    s.fluxRules = {feed, drain};
    ParticleStore<2> p;
    const double R = s.species[0].radius, rho = s.species[0].density;
    for (int row = 0; row < 3; ++row)
        for (int c = 0; c < 10; ++c) p.add({R + 2*R*(1 + 1e-9)*c, R + 2*R*(1 + 1e-9)*row}, {0, 0}, R, rho, 0);
    for (int c = 0; c < n; ++c) p.add({R*(1 + 2*(c % 10)), 0.05 - 1.5*R - 2.5*R*(c/10)}, {0, 1.0}, R, rho, 0);
    return Simulation<2>(s, p);
}

} // namespace

// Where the recycling feed's zone is packed the drained particles are owed to the next exchange, kept in
// the restart state (sim.flux.rule.floor.state: carry, draws, then the particles owed of each species); owing
// more than max(10, 5% of those present: maxOwed's default) stops the run naming the count and the settings to change.
TEST(ParticleFlux, ARecyclingFeedWithoutRoomOwesThenStops)
{
    Simulation<2> few = packedFeed(5);
    for (int k = 0; k < 10; ++k) few.step();       // the first exchange: the five leave, none fits
    EXPECT_EQ(few.particles().size(), 30u);
    EXPECT_EQ(few.outflow().count, 5);
    EXPECT_EQ(few.inflow().count, 0);
    MemoryState state;
    few.save(state);
    EXPECT_EQ(state.get("sim.flux.rule.floor.state").at(2), 5.0);
    Simulation<2> again = packedFeed(0);
    again.restore(state);
    for (int k = 0; k < 10; ++k) again.step();     // still no room: still owed
    MemoryState later;
    again.save(later);
    EXPECT_EQ(later.get("sim.flux.rule.floor.state").at(2), 5.0);
    Simulation<2> ten = packedFeed(10);             // ten owed: at the limit, not beyond
    try { for (int k = 0; k < 20; ++k) ten.step(); }
    catch (const Error& e) { FAIL() << "ten owed is within the limit: " << e.what(); }
    Simulation<2> eleven = packedFeed(11);
    try { for (int k = 0; k < 10; ++k) eleven.step(); FAIL() << "no error"; }
    catch (const Error& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("11 drained particles found no free spot"), std::string::npos) << m;
        EXPECT_NE(m.find("raise zone"), std::string::npos) << m;
    }
}
