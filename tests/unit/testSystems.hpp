// Shared set-ups for engine tests: periodic gases, boxes with walls, hand-placed particles.
#pragma once
#include "dpm/models/simulation.hpp"

#include <cmath>

namespace dpmTest {

//- Periodic 2-D or 3-D box of N particles of diameter d at solids fraction phi.
inline dpm::Settings periodicGas(int D, long N, double phi, double d, double e, double mu,
                                 dpm::InitialFill& fill, double T = 1.0)
{
    dpm::Settings s;
    s.domain.dimension = D;
    const double R = 0.5*d;
    const double measure = N*(D == 2 ? M_PI*R*R : 4.0/3.0*M_PI*R*R*R)/phi;
    const double L = std::pow(measure, 1.0/D);
    for (int k = 0; k < D; ++k) { s.domain.lo[k] = 0; s.domain.hi[k] = L; s.domain.periodic[k] = true; }
    s.species[0].radius = R;
    s.species[0].density = 1000;
    s.particleParticle = {e, mu, 0.0};
    s.particleWall = {e, mu, 0.0};
    s.minco = 0;
    s.neighbourList.skin = 0.3*d;
    s.deltaT = 0.05*d/std::sqrt(T);
    fill.nParticles = N;
    fill.granularTemperature = T;
    fill.seed = 42;
    return s;
}

//- Closed 2-D box L x H with walls, 1 mm glass disks, no gravity yet.
inline dpm::Settings box2D(double L, double H)
{
    dpm::Settings s;
    s.domain.dimension = 2;
    s.domain.hi = {L, H, 0};
    s.species[0] = {"glass", 0.5e-3, 2500};
    s.neighbourList.skin = 0.5e-3;
    s.minco = 0;
    s.deltaT = 1e-3;
    return s;
}

//- The 2-D settling box of the engine, budget and restart tests: 1.05 x 2.1 cm (not a whole
//  number of diameters wide), gravity, DT = 1e-4 s, MINCO 1e-4 m/s, the same coefficients
//  for particle-particle and particle-wall collisions.
inline dpm::Settings settlingBox2D(double e, double mu, double beta0)
{
    dpm::Settings s = box2D(0.0105, 0.021);
    s.particleParticle = {e, mu, beta0};
    s.particleWall = {e, mu, beta0};
    s.minco = 1e-4;
    s.gravity = {0, -9.81, 0};
    s.deltaT = 1e-4;
    return s;
}

template<int D>
dpm::Simulation<D> makeSimulation(const dpm::Settings& s, const dpm::InitialFill& fill)
{
    return dpm::Simulation<D>(s, dpm::generateParticles<D>(s, fill, dpm::needsRotation(s)));
}

//- Granular temperature <|v|^2>/D (equal masses).
template<int D>
double temperature(const dpm::ParticleStore<D>& p)
{
    double s = 0;
    for (int d = 0; d < D; ++d) for (double v : p.v[d]) s += v*v;
    return s/(D*p.size());
}

//- Contact value g(sigma) of the pair distribution: Henderson's for disks,
//  (1 - 7 phi/16)/(1 - phi)^2, Carnahan-Starling's for spheres, (1 - phi/2)/(1 - phi)^3.
inline double contactValue(int D, double phi)
{
    return D == 2 ? (1.0 - 7.0*phi/16.0)/((1.0 - phi)*(1.0 - phi))
                  : (1.0 - 0.5*phi)/((1.0 - phi)*(1.0 - phi)*(1.0 - phi));
}

//- Enskog collision frequency per particle at granular temperature T (per-component
//  velocity variance) and number density n: omega = n g(sigma) S <|g|>, with the collision
//  "cross-section" S = 2 sigma (disks) or pi sigma^2 (spheres) and the Maxwellian mean
//  relative speed <|g|> = sqrt(pi T) (disks) or 4 sqrt(T/pi) (spheres). So
//  disks: 2 n sigma g sqrt(pi T); spheres: 4 n sigma^2 g sqrt(pi T).
inline double enskogFrequency(const dpm::Settings& s, long N, double phi, double T)
{
    const int D = s.domain.dimension;
    double volume = 1;
    for (int d = 0; d < D; ++d) volume *= s.domain.hi[d] - s.domain.lo[d];
    const double n = N/volume, sigma = 2.0*s.species[0].radius;
    const double g = contactValue(D, phi);
    return (D == 2 ? 2.0*n*sigma : 4.0*n*sigma*sigma)*g*std::sqrt(M_PI*T);
}

//- Four equal disks (spheres of 1 mm, 1000 kg/m^3) at (0.002, 0.005), (0.006, 0.003),
//  (0.012, 0.004), (0.018, 0.006) m moving at (1.3, 0), (0.7, 0), (0, -2.4), (0.5, -1.6) m/s:
//  the hand-set field of the flow-structure and Table A1 tests.
inline dpm::ParticleStore<2> fourHandSetDisks()
{
    dpm::ParticleStore<2> p;
    const double R = 0.5e-3, rho = 1000;
    p.add({0.002, 0.005}, {1.3, 0.0}, R, rho, 0);
    p.add({0.006, 0.003}, {0.7, 0.0}, R, rho, 0);
    p.add({0.012, 0.004}, {0.0, -2.4}, R, rho, 0);
    p.add({0.018, 0.006}, {0.5, -1.6}, R, rho, 0);
    return p;
}

//- The energy budget's closure (the integrator's error) of an inelastic (e 0.8) soft-sphere
//  gas of 400 disks at phi 0.4 after 0.05 s (500 DT of 1e-4 s), relative to the energy the
//  contacts dissipated, and that energy over the initial kinetic energy.
struct SoftGasClosure { double closure = 0, cooled = 0; };

inline SoftGasClosure softGasClosure(const dpm::SoftSphereSettings& ss, double mu)
{
    dpm::InitialFill fill;
    dpm::Settings s = periodicGas(2, 400, 0.4, 1e-3, 0.8, mu, fill, 0.01);
    s.particleModel = "softSphere";
    s.softSphere = ss;
    s.deltaT = 1e-4;
    dpm::Simulation<2> sim = makeSimulation<2>(s, fill);
    const auto e0 = sim.energies();
    for (int k = 0; k < 500; ++k) sim.step();
    const auto e1 = sim.energies();
    const double dissipated = sim.stats().dissipation.total();
    const double residual = (e1.kinetic + e1.rotational + e1.elastic + dissipated)
                          - (e0.kinetic + e0.rotational + e0.elastic);
    return {std::abs(residual)/dissipated, dissipated/e0.kinetic};
}

} // namespace dpmTest
