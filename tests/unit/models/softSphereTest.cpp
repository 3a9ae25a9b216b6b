// The softSphere model: binary impacts against the linear spring-dashpot's analytic e and contact time,
// oblique impacts against the hard-sphere collision law, a settling bed's floor force, energy closure, restart.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/engine/collision.hpp"
#include "dpm/models/softSphere/softSphereModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace dpm;
using namespace dpmTest;

namespace {

//- Two 1 mm glass disks (or spheres) in a large closed box, no gravity, softSphere.
Settings pairBox(int D, double e, double mu, double beta0, int stepsPerContact)
{
    Settings s = box2D(0.02, 0.02);
    s.domain.dimension = D;
    s.domain.hi = {0.02, 0.02, D == 3 ? 0.02 : 0.0};
    s.particleModel = "softSphere";
    s.particleParticle = {e, mu, beta0};
    s.particleWall = {e, mu, beta0};
    s.softSphere.stepsPerContact = stepsPerContact;
    s.softSphere.maxOverlap = 0.01;
    s.softSphere.impactVelocity = 1.0;
    return s;
}

template<int D>
ParticleStore<D> twoParticles(const Settings& s, double u, bool rotating)
{
    ParticleStore<D> p;
    p.enableRotation(rotating);
    std::array<double, D> a{}, b{}, va{}, vb{};
    for (int d = 0; d < D; ++d) a[d] = b[d] = 0.01;
    a[0] = 0.01 - 0.51e-3;
    b[0] = 0.01 + 0.51e-3;
    va[0] = 0.5*u;
    vb[0] = -0.5*u;
    p.add(a, va, 0.5e-3, 2500, 0);
    p.add(b, vb, 0.5e-3, 2500, 0);
    return p;
}

//- Restitution and contact time of a head-on impact at relative speed u, measured with
//  DT a sub-step (the contact resolved to tc/steps).
template<int D>
std::pair<double, double> headOn(double e, int steps)
{
    Settings s = pairBox(D, e, 0, 0, steps);
    const double u = 1.0;
    ParticleStore<D> p0 = twoParticles<D>(s, u, false);
    s.deltaT = 1.0;
    const double tc = SoftSphereModel<D>(p0, s, 0).contactTime();
    s.deltaT = tc/steps;
    Simulation<D> sim(s, twoParticles<D>(s, u, false));
    double first = -1, last = -1;
    for (int k = 0; k < 50*steps; ++k)
    {
        sim.step();
        const auto& p = sim.particles();
        double r2 = 0;
        for (int d = 0; d < D; ++d) r2 += (p.r[d][1] - p.r[d][0])*(p.r[d][1] - p.r[d][0]);
        if (std::sqrt(r2) < 1e-3) { if (first < 0) first = sim.time(); last = sim.time(); }
        else if (first >= 0) break;
    }
    const auto& p = sim.particles();
    return {(p.v[0][1] - p.v[0][0])/u, (last - first + s.deltaT)/tc};
}

} // namespace

// e = -v'_n/v_n of the linear spring-dashpot (contactLaw.hpp: zeta from e) within 0.5%, and
// the contact time pi/(omega_0 sqrt(1 - zeta^2)) within 1% (resolved to tc/400).
TEST(SoftSphere, HeadOnRestitutionAndContactTime)
{
    for (double e : {0.5, 0.7, 0.9, 1.0})
    {
        const auto [e2, t2] = headOn<2>(e, 400);
        EXPECT_NEAR(e2/e, 1.0, 0.005) << "2-D e = " << e;
        EXPECT_NEAR(t2, 1.0, 0.01) << "2-D e = " << e;
        const auto [e3, t3] = headOn<3>(e, 400);
        EXPECT_NEAR(e3/e, 1.0, 0.005) << "3-D e = " << e;
    }
    // Fewer sub-steps: the error is second order in the sub-step (measured at e = 0.5: 1.0%
    // low at the default 20, 0.24% at 40, 0.06% at 80), so 40 per contact keep 0.5%.
    for (double e : {0.5, 0.7, 0.9}) EXPECT_NEAR(headOn<2>(e, 40).first/e, 1.0, 0.005) << "40 steps, e = " << e;
    const double at20 = 1.0 - headOn<2>(0.5, 20).first/0.5, at40 = 1.0 - headOn<2>(0.5, 40).first/0.5;
    EXPECT_LT(at20, 0.015);
    EXPECT_NEAR(at20/at40, 4.0, 1.0);
}

namespace {

//- A rough sphere hitting the floor of a box at speed 1 m/s and angle theta from the
//  normal; returns the tangential contact velocity after / before (soft, 400 sub-steps
//  per contact) and the hard-sphere collision law's (eqs. 2.17-2.30) for the same impact.
std::pair<double, double> oblique(double theta, double mu, double beta0)
{
    Settings s = pairBox(3, 0.9, mu, beta0, 400);
    s.minco = 0;
    ParticleStore<3> p;
    p.enableRotation(true);
    p.add({0.01, 0.01, 0.5e-3 + 1e-6}, {std::sin(theta), 0, -std::cos(theta)}, 0.5e-3, 2500, 0);
    ParticleStore<3> probe = p;
    s.deltaT = 1.0;
    const double tc = SoftSphereModel<3>(probe, s, 0).contactTime();
    s.deltaT = tc/40;
    Simulation<3> sim(s, p);
    for (int k = 0; k < 200; ++k) sim.step();
    const auto& q = sim.particles();
    // contact point velocity along x: v_x - (omega x R n)_x with n = +z: v_x - R omega_y
    const double vt0 = std::sin(theta), vt1 = q.v[0][0] - 0.5e-3*q.omega[1][0];
    Body<3> a, wall;
    a.v << std::sin(theta), 0, -std::cos(theta);
    a.invMass = p.invMass[0];
    a.invInertia = 1.0/p.inertia[0];
    a.radius = 0.5e-3;
    const Vec<3> n(0, 0, 1);
    collide<3, true>(a, wall, n, s.particleWall, 0.0);
    const double hard = (a.v[0] - 0.5e-3*a.omega[1])/vt0;
    return {vt1/vt0, hard};
}

} // namespace

// Sticking impacts (steep, mu large) turn the tangential contact velocity to -beta0 as
// eq. 2.23 does, by the tangential stiffness of contactLaw.hpp (an undamped spring over the
// repulsive part of the contact): within 0.005 at mu = 10 (integration error, measured
// 0.001-0.002); at mu = 1 within 0.02 (measured 0.008-0.012), because the normal force falls
// to zero at the end of a soft contact and the spring slips there. Sliding ones (grazing,
// mu small) lose mu (1 + e) v_n B1 (eq. 2.24) as the hard-sphere law does.
TEST(SoftSphere, ObliqueImpactsStickOrSlideAsEq217to230)
{
    for (double beta0 : {0.0, 0.4})
    {
        const auto [soft, hard] = oblique(0.2, 10.0, beta0);
        EXPECT_NEAR(hard, -beta0, 1e-12);
        EXPECT_NEAR(soft, hard, 0.005) << "sticking, mu 10, beta0 = " << beta0;
        EXPECT_NEAR(oblique(0.2, 1.0, beta0).first, hard, 0.02) << "sticking, mu 1, beta0 = " << beta0;
    }
    const auto [soft, hard] = oblique(1.2, 0.1, 0.0);
    EXPECT_GT(hard, 0.0);                        // still sliding at the end: not sticking
    EXPECT_NEAR(soft, hard, 0.02) << "sliding";
}

// A 2-D settling bed of 150 disks comes to rest: the floor carries the weight within 1% over
// the last 0.05 s (momentum budget: the walls' impulse rate), the largest overlap stays
// below twice the target of 1% of a diameter set for impacts at 0.5 m/s (the fill falls
// from at most 2 cm: sqrt(2 g h) = 0.63 m/s, and rest overlaps are smaller).
TEST(SoftSphere, SettlingBedRestsOnTheFloor)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.0);
    s.particleWall.mu = 0;           // frictionless walls: the side walls carry nothing vertical
    s.particleModel = "softSphere";
    s.softSphere.impactVelocity = 0.5;
    InitialFill fill;
    fill.nParticles = 150;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    for (int k = 0; k < 3000; ++k) sim.step();
    const double before = sim.stats().wallImpulse[2][1];
    const double t0 = sim.time();
    for (int k = 0; k < 500; ++k) sim.step();
    double weight = 0;
    for (double m : sim.particles().mass) weight += m*9.81;
    const double floorForce = (sim.stats().wallImpulse[2][1] - before)/(sim.time() - t0);
    EXPECT_NEAR(floorForce/weight, 1.0, 0.01);
    EXPECT_LT(temperature(sim.particles()), 1e-6);
    double maxOverlap = -1;
    for (const auto& [name, value] : sim.model().figures()) if (name == "maxOverlapFraction") maxOverlap = value;
    EXPECT_GT(maxOverlap, 0.0);
    EXPECT_LT(maxOverlap, 0.02);
}

namespace {

//- The energy budget's closure of an inelastic rough (mu 0.3) linear soft-sphere gas at
//  `steps` sub-steps per contact (testSystems.hpp).
double closureOfGas(int steps)
{
    SoftSphereSettings ss;
    ss.stepsPerContact = steps;
    ss.impactVelocity = 0.3;
    const SoftGasClosure c = softGasClosure(ss, 0.3);
    EXPECT_GT(c.cooled, 0.1);                    // the gas has cooled noticeably
    return c.closure;
}

} // namespace

// Kinetic + rotational + spring energy + dissipation (dashpots, Coulomb sliding) is conserved
// but for the integrator's error, which falls as the sub-step squared: doubling the
// sub-steps per contact cuts it by 4 (between 2.5 and 6: the error's own scatter).
TEST(SoftSphere, EnergyClosesToTheIntegratorErrorSecondOrder)
{
    const double coarse = closureOfGas(20), fine = closureOfGas(40);
    EXPECT_LT(coarse, 0.05);
    EXPECT_GT(coarse/fine, 2.5);
    EXPECT_LT(coarse/fine, 6.0);
}

// A restart in the middle of a settling bed (contacts and their tangential springs alive)
// continues bit-identically: positions, velocities and spins equal after 200 more steps.
TEST(SoftSphere, RestartIsBitIdentical)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.0);
    s.particleModel = "softSphere";
    s.softSphere.impactVelocity = 0.5;
    InitialFill fill;
    fill.nParticles = 100;
    Simulation<2> a = makeSimulation<2>(s, fill);
    for (int k = 0; k < 300; ++k) a.step();
    MemoryState saved;
    a.save(saved);
    Simulation<2> b = makeSimulation<2>(s, fill);
    b.restore(saved);
    for (int k = 0; k < 200; ++k) { a.step(); b.step(); }
    for (int d = 0; d < 2; ++d)
    {
        EXPECT_EQ(a.particles().r[d], b.particles().r[d]);
        EXPECT_EQ(a.particles().v[d], b.particles().v[d]);
    }
    EXPECT_EQ(a.particles().omega[0], b.particles().omega[0]);
    EXPECT_EQ(a.stats().dissipation.total(), b.stats().dissipation.total());
    EXPECT_GT(a.stats().particleCollisions, 100);
}

// A contact law too soft for the impacts stops the run naming the overlap and the setting.
TEST(SoftSphere, TooSoftStopsWithTheOverlap)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.0);
    s.particleModel = "softSphere";
    s.softSphere.kn = 1e-3;          // N/m: a disk of 1.3 mg falling 1 cm sinks a diameter
    InitialFill fill;
    fill.nParticles = 50;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    try
    {
        for (int k = 0; k < 5000; ++k) sim.step();
        FAIL() << "a far too soft contact ran on";
    }
    catch (const Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("overlapLimit"), std::string::npos) << what;
        EXPECT_NE(what.find("raise kn"), std::string::npos) << what;
    }
}

namespace {

//- Contacts begun per particle and unit time, 2 C/(N t), of an elastic periodic soft-disk
//  gas (phi 0.3, T = 1 (m/s)^2) relative to Enskog's hard-disk collision frequency, with kn
//  set for an overlap `overlap` (of a diameter) at the mean relative speed sqrt(pi T).
double softEnskogRatio(double overlap)
{
    const long N = 1000;
    const double phi = 0.3, d = 1e-3, T = 1.0;
    InitialFill fill;
    Settings s = periodicGas(2, N, phi, d, 1.0, 0.0, fill, T);
    s.particleModel = "softSphere";
    s.softSphere.maxOverlap = overlap;
    s.softSphere.impactVelocity = std::sqrt(M_PI*T);
    const double omega = enskogFrequency(s, N, phi, T);
    s.deltaT = 0.5/omega;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    while (sim.stats().particleCollisions < 5*N) sim.step();     // the lattice melts
    const auto c0 = sim.stats().particleCollisions;
    const double ta = sim.time();
    for (int k = 0; k < 40; ++k) sim.step();                       // ~ 20 contacts per particle
    return 2.0*(sim.stats().particleCollisions - c0)/(N*(sim.time() - ta))/omega;
}

} // namespace

// As the contacts stiffen, the soft gas's contact frequency approaches the hard-sphere
// (Enskog) collision frequency: within 3% at an overlap of 0.2% of a diameter (statistical
// error of 2e4 contacts 0.7%, Henderson's g(sigma) about 0.5%); at 2% overlap it lies below
// (the particles' effective diameter shrinks with the overlap). Measured: 0.9452 at 2%,
// 1.0009 at 0.2%: the deficit falls about linearly with the overlap, 2.7 times it.
TEST(SoftSphere, EnskogFrequencyApproachedAsStiffnessGrows)
{
    const double soft = softEnskogRatio(0.02), stiff = softEnskogRatio(0.002);
    std::printf("softSphere Enskog ratio: overlap 2%% %.4f, 0.2%% %.4f\n", soft, stiff);
    EXPECT_NEAR(stiff, 1.0, 0.03);
    EXPECT_NEAR((1.0 - soft)/0.02, 2.7, 1.0);    // the rate, per unit overlap fraction
}

namespace {

//- Freely cooling smooth soft disks (e = 0.9, phi 0.3, T0 = 1 (m/s)^2): T/T_Haff - 1 when the
//  gas has cooled to about T0/3, T_Haff = T0/(1 + t/tau)^2 with 1/tau = (1 - e^2) omega0/(2 D)
//  as in kineticTheoryTest (Enskog's omega0 at T0).
double haffDeviation(const std::string& model, double overlap)
{
    const long N = 1000;
    const double phi = 0.3, d = 1e-3, T0 = 1.0, e = 0.9;
    InitialFill fill;
    Settings s = periodicGas(2, N, phi, d, e, 0.0, fill, T0);
    s.particleModel = model;
    s.softSphere.maxOverlap = overlap;
    s.softSphere.impactVelocity = std::sqrt(M_PI*T0);
    const double omega0 = enskogFrequency(s, N, phi, T0);
    s.deltaT = 0.5/omega0;
    const double tau = 2.0*2/((1.0 - e*e)*omega0);
    Simulation<2> sim = makeSimulation<2>(s, fill);
    double T = T0;
    while (T > T0/3) { sim.step(); T = temperature<2>(sim.particles()); }
    return T/(T0/std::pow(1.0 + sim.time()/tau, 2)) - 1.0;
}

} // namespace

// The cooling of an inelastic gas approaches the hard-sphere model's as the contacts stiffen:
// T/T_Haff at T0/3 within 0.03 of the event-driven engine's on the same fill at 0.2% overlap;
// softer contacts cool more slowly (fewer contacts, see the Enskog test). Both lie some
// percent above Haff's law itself at this density and N (velocity correlations of a cooling
// gas). Measured: hardSphere 0.0594; softSphere 0.0757 at 2% overlap, 0.0575 at 0.2%.
TEST(SoftSphere, HaffCoolingApproachedAsStiffnessGrows)
{
    const double hard = haffDeviation("hardSphere", 0), soft = haffDeviation("softSphere", 0.02);
    const double stiff = haffDeviation("softSphere", 0.002);
    std::printf("T/T_Haff - 1 at T0/3: hardSphere %.4f, softSphere overlap 2%% %.4f, 0.2%% %.4f\n", hard, soft, stiff);
    EXPECT_NEAR(stiff, hard, 0.03);
    EXPECT_GT(soft, stiff);
}

// One thread or two: the pairs are computed in parallel and summed in list order, the
// particle loops are independent, so the trajectories are bit-identical (a gas of 6,000
// disks: loops that long run in parallel).
TEST(SoftSphere, OneAndTwoThreadsAreBitIdentical)
{
    auto run = [](int threads)
    {
        InitialFill fill;
        Settings s = periodicGas(2, 6000, 0.5, 1e-3, 0.9, 0.2, fill, 0.01);
        s.particleModel = "softSphere";
        s.softSphere.impactVelocity = 0.2;
        s.deltaT = 1e-4;
        s.nThreads = threads;
        Simulation<2> sim = makeSimulation<2>(s, fill);
        for (int k = 0; k < 10; ++k) sim.step();
        return std::make_pair(sim.particles().v, sim.stats().dissipation.total());
    };
    const auto one = run(1), two = run(2);
    EXPECT_EQ(one.first[0], two.first[0]);
    EXPECT_EQ(one.first[1], two.first[1]);
    EXPECT_EQ(one.second, two.second);
    EXPECT_GT(one.second, 0.0);
}
