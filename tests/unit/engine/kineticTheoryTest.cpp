// Kinetic theory of smooth hard disks and spheres, as checks of the event engine:
// the Enskog collision frequency of an elastic gas and Haff's cooling law of an
// inelastic one, in periodic boxes of a few thousand particles.
#include "../testSystems.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

using namespace dpm;
using namespace dpmTest;

namespace {

//- Simulation of the periodic gas from the seeded lattice fill.
template<int D>
Simulation<D> periodicSimulation(const Settings& s, const InitialFill& fill)
{
    return Simulation<D>(s, generateParticles<D>(s, fill, needsRotation(s)));
}

double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

//- Measured collision frequency 2 C/(N t) of an elastic gas over `measure` collisions per
//  particle after `equilibrate` ones (the lattice fill melting), relative to Enskog.
template<int D>
void checkEnskogFrequency(long N, double phi, double skin, double equilibrate, double measure)
{
    const auto t0 = std::chrono::steady_clock::now();
    const double d = 1e-3, T = 1.0;
    InitialFill fill;
    Settings s = periodicGas(D, N, phi, d, 1.0, 0.0, fill, T);
    s.nThreads = 1;
    s.neighbourList.skin = skin*d;
    const double omega = enskogFrequency(s, N, phi, T);
    s.deltaT = 0.5/omega;                                // ~1/2 collision per particle and step
    auto sim = periodicSimulation<D>(s, fill);
    const double E0 = sim.particles().kineticEnergy();
    while (sim.stats().particleCollisions < equilibrate*N/2) sim.step();
    const auto c0 = sim.stats().particleCollisions;
    const double ta = sim.time();
    const long steps = std::lround(measure/(s.deltaT*omega));
    for (long k = 0; k < steps; ++k) sim.step();
    const auto collisions = sim.stats().particleCollisions - c0;
    const double measured = 2.0*collisions/(N*(sim.time() - ta));
    const double ratio = measured/omega;
    const double E1 = sim.particles().kineticEnergy();
    EXPECT_NEAR(ratio, 1.0, 0.03) << "D = " << D << ", phi = " << phi << ", g(sigma) = "
                                  << contactValue(D, phi) << ", " << collisions << " collisions";
    EXPECT_LT(std::abs(E1 - E0)/E0, 1e-10);
    EXPECT_EQ(sim.stats().dissipation.total(), 0.0);
    EXPECT_EQ(sim.stats().wallCollisions, 0);
    const double seconds = secondsSince(t0);
    ::testing::Test::RecordProperty("omegaRatio", std::to_string(ratio));
    std::printf("Enskog D = %d, N = %ld, phi = %.2f: omega measured/theory = %.4f (%ld collisions,"
                " statistical error ~%.4f), |dE|/E = %.1e, %.2f s\n", D, N, phi, ratio,
                static_cast<long>(collisions), 1.0/std::sqrt(static_cast<double>(collisions)),
                std::abs(E1 - E0)/E0, seconds);
}

//- Freely cooling smooth inelastic disks, started from the Maxwellian fill at T0:
//  T(t)/T_Haff(t) within `tol` until T has dropped to `Tend` T0, and the kinetic energy
//  lost equal to the dissipation the engine books, step by step.
void checkHaff(long N, double phi, double e, double Tend, double tol)
{
    const auto t0 = std::chrono::steady_clock::now();
    constexpr int D = 2;
    const double d = 1e-3, T0 = 1.0;
    InitialFill fill;
    Settings s = periodicGas(D, N, phi, d, e, 0.0, fill, T0);
    s.nThreads = 1;
    s.neighbourList.skin = 1.0*d;
    const double omega0 = enskogFrequency(s, N, phi, T0);
    s.deltaT = 0.5/omega0;
    // Haff: T = T0/(1 + t/tau)^2 with 1/tau = (1 - e^2) omega0/(2 D). Per collision of a
    // Maxwellian gas the pair loses (1 - e^2) m T on average (normal relative speed
    // squared 4T in 2-D and 3-D, times (1 - e^2) m/4); N omega/2 collisions per unit time
    // and E = N D m T/2 give dT/dt = -(1 - e^2) omega T/D with omega = omega0 sqrt(T/T0).
    const double tau = 2.0*D/((1.0 - e*e)*omega0);
    auto sim = periodicSimulation<D>(s, fill);
    const double E0 = sim.particles().kineticEnergy();
    double T = temperature<D>(sim.particles());
    ASSERT_NEAR(T, T0, 1e-12);
    double worst = 0, tWorst = 0, worstBudget = 0;
    while (T > Tend*T0)
    {
        sim.step();
        T = temperature<D>(sim.particles());
        const double dev = T/(T0/std::pow(1.0 + sim.time()/tau, 2)) - 1.0;
        if (std::abs(dev) > std::abs(worst)) { worst = dev; tWorst = sim.time()/tau; }
        const double E = sim.particles().kineticEnergy();
        worstBudget = std::max(worstBudget, std::abs(E0 - E - sim.stats().dissipation.total())/E0);
        ASSERT_LT(sim.time(), 10*tau) << "T = " << T << " has not dropped to " << Tend << " T0";
    }
    EXPECT_LT(std::abs(worst), tol) << "phi = " << phi << ", e = " << e << ": T/T_Haff - 1 = "
                                    << worst << " at t = " << tWorst << " tau";
    EXPECT_LT(worstBudget, 1e-9);
    EXPECT_EQ(sim.stats().dissipation.particleTangential, 0.0);
    const double seconds = secondsSince(t0);
    ::testing::Test::RecordProperty("maxHaffDeviation", std::to_string(worst));
    std::printf("Haff N = %ld, phi = %.2f, e = %.2f: T/T_Haff - 1 at most %+.4f (at t = %.2f tau),"
                " down to T = %.2f T0 at t = %.2f tau, %.1f collisions per particle, energy budget"
                " %.1e, %.2f s\n", N, phi, e, worst, tWorst, T/T0, sim.time()/tau,
                2.0*sim.stats().particleCollisions/N, worstBudget, seconds);
}

} // namespace

// Elastic disks, e = 1: measured collision frequency 2 C/(N t) against Enskog's
// 2 n sigma g(sigma) sqrt(pi T) with Henderson's g (about 0.5 % too high at phi = 0.5),
// at a dilute and a dense fluid solids fraction; energy conserved.
TEST(KineticTheory, EnskogCollisionFrequencyOfDisks)
{
    checkEnskogFrequency<2>(2000, 0.05, 2.0, 20, 50);
    checkEnskogFrequency<2>(4000, 0.5, 0.3, 20, 50);
}

// Elastic spheres: Enskog's 4 n sigma^2 g(sigma) sqrt(pi T) with Carnahan-Starling's g.
TEST(KineticTheory, EnskogCollisionFrequencyOfSpheres)
{
    checkEnskogFrequency<3>(2000, 0.05, 1.0, 20, 50);
    checkEnskogFrequency<3>(2000, 0.4, 0.3, 20, 50);
}

// Haff's law, T = T0/(1 + t/tau)^2, for a freely cooling gas of smooth disks down to
// T0/4, with the Maxwellian fill at t = 0. Observed deviations are all positive (the gas
// cools a little slower than Haff with the Enskog frequency): the lattice start delays the
// first collisions, the velocity distribution turns slightly non-Maxwellian, and, growing
// with (1 - e^2), the density and T0/T, the shear modes of the homogeneous cooling state
// (in a box above the critical size) keep their energy and colliding pairs become
// correlated. With e = 0.9 at phi = 0.1-0.25 (N = 2000-4000) that gives +1-5 % by T0/4
// and +3-10 % by T0/10, so e = 0.95 is tested dilute and e = 0.98 at a moderate density.
// Over 8 seeds the largest deviation down to T0/4 was +1.5 % and +1.6 % (down to T0/10:
// +2.3 % and +2.4 %, too close to 3 % to test), hence 3 % to T0/4.
TEST(KineticTheory, HaffsLawDilute)
{
    checkHaff(8000, 0.05, 0.95, 0.25, 0.03);
}

TEST(KineticTheory, HaffsLawModerateDensity)
{
    checkHaff(4000, 0.15, 0.98, 0.25, 0.03);
}
