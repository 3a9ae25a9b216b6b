// Ideal-gas density, Ergun pressure gradient, u_mf against Table 3.1, single-particle terminal velocity.
#include "dpm/drag/dragCommon.hpp"
#include "dpm/drag/ergunWenYu.hpp"
#include "dpm/core/error.hpp"
#include "dpm/closures/fluidization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace dpm;

namespace {

const double muG = 1.8e-5;   // Pa s, section 2.3.2.2

//- Table 3.1: 0.949 mm, 1170 kg/m^3 (ion exchange resin) in air at pressure p (Pa).
GasParticleSystem table31(double p)
{
    GasParticleSystem s;
    s.particleDiameter = 0.949e-3;
    s.particleDensity = 1170.0;
    s.gasDensity = idealGasDensity(p);
    s.gasViscosity = muG;
    s.gravity = 9.81;
    return s;
}

//- Relative residual of the single-particle force balance at velocity u:
//  (Schiller-Naumann drag - buoyant weight)/buoyant weight.
double forceBalanceResidual(const GasParticleSystem& s, double u)
{
    const double d = s.particleDiameter;
    const double drag = isolatedSphereForceCoefficient(u, d, s.gasDensity, s.gasViscosity)*u;
    const double weight = sphereVolumeOfDiameter(d)*(s.particleDensity - s.gasDensity)*s.gravity;
    return (drag - weight)/weight;
}

} // namespace

// Eq. 2.43: rho = M p/(R T) = 28.8e-3*1e5/(8.314*293) = 1.18226503919127 kg/m^3 at 1 bar.
TEST(IdealGas, DensityOfAirAtOneBar)
{
    EXPECT_NEAR(idealGasDensity(1e5), 1.18226503919127, 1e-13);
    EXPECT_NEAR(idealGasDensity(21e5)/idealGasDensity(1e5), 21.0, 1e-13);
    EXPECT_NEAR(idealGasDensity(1e5, 28.0e-3, 300.0), 28.0e-3*1e5/(8.314*300.0), 1e-13);
    EXPECT_THROW(idealGasDensity(0.0), Error);
    EXPECT_THROW(idealGasDensity(1e5, -1.0), Error);
    EXPECT_THROW(idealGasDensity(1e5, 28.8e-3, 0.0), Error);
}

// Ergun (1952) by hand, eps 0.4, U 0.3 m/s, 1 bar:
//   150*0.36/0.064*1.8e-5*0.3/0.949e-3^2 + 1.75*0.6/0.064*1.18226503919*0.09/0.949e-3 = 6898.62449920928 Pa/m
TEST(Ergun, FixedBedPressureGradient)
{
    const double rho = idealGasDensity(1e5), d = 0.949e-3;
    EXPECT_NEAR(ergunPressureGradient(0.4, 0.3, d, rho, muG), 6898.62449920928, 1e-12*6898.6);
    // Odd in U: the gradient opposes the flow.
    EXPECT_DOUBLE_EQ(ergunPressureGradient(0.4, -0.3, d, rho, muG), -ergunPressureGradient(0.4, 0.3, d, rho, muG));
    EXPECT_EQ(ergunPressureGradient(0.4, 0.0, d, rho, muG), 0.0);
    // Same law as eq. 2.35: a uniform bed's gas balance (2.42, steady) eps (-dp/dz) = beta (u - v)
    // with interstitial slip u - v = U/eps.
    DragState s;
    s.diameter = d;
    s.gasDensity = rho;
    s.gasViscosity = muG;
    for (double eps : {0.36, 0.4, 0.5, 0.7})
        for (double U : {0.01, 0.3, 2.0})
        {
            s.voidFraction = eps;
            s.slip = U/eps;
            const double beta = (1 - eps)*ergunBetaOverSolidsFraction(s);
            EXPECT_NEAR(eps*ergunPressureGradient(eps, U, d, rho, muG)/(beta*s.slip), 1.0, 1e-14);
        }
    EXPECT_THROW(ergunPressureGradient(1.0, 0.3, d, rho, muG), Error);
    EXPECT_THROW(ergunPressureGradient(0.4, 0.3, 0.0, rho, muG), Error);
    EXPECT_THROW(ergunPressureGradient(0.4, NAN, d, rho, muG), Error);
}

// Table 3.1 lists u_mf "calculated according to the force balance principle based on Ergun
// equation" at eps_mf = 0.4 (Table 3.1, porosity at incipient fluidization). The values are
// not reproduced to the rounding the table shows: with the gas the thesis states (air, M =
// 28.8e-3 kg/mol, T = 293 K, mu = 1.8e-5 Pa s, g = 9.81) the computed u_mf is 0.55 % below
// the table at 1 bar and 1.7-1.8 % below at 10-50 bar, except 21 bar, 2.1 % above (that
// entry breaks the table's own trend). No single choice of the stated constants matches all
// eight; the tolerance is therefore 2.5 %, and the exact values are pinned separately.
TEST(MinimumFluidization, TableThreeOneAtEveryPressure)
{
    const std::vector<std::pair<double, double>> table{   // (bar, u_mf m/s), Table 3.1
        {1, 0.3010}, {10, 0.1486}, {21, 0.1050}, {25, 0.1010},
        {30, 0.0932}, {35, 0.0868}, {40, 0.0816}, {50, 0.0734}};
    double last = INFINITY;
    for (const auto& [bar, umfTable] : table)
    {
        const double umf = minimumFluidizationVelocity(table31(bar*1e5), 0.4);
        EXPECT_NEAR(umf/umfTable, 1.0, 0.025) << bar << " bar: computed " << umf << ", Table 3.1 " << umfTable;
        EXPECT_LT(umf, last) << "u_mf must fall with pressure";
        last = umf;
    }
}

// The exact roots of the Ergun quadratic (independently evaluated), and the force balance
// they satisfy: Ergun gradient at (0.4, u_mf) = buoyant weight (1 - 0.4)(rho_p - rho_g) g.
TEST(MinimumFluidization, ExactRootOfTheErgunBalance)
{
    const std::vector<std::pair<double, double>> computed{
        {1, 0.299348648222973}, {10, 0.145976034522397}, {21, 0.107201792673114},
        {25, 0.0992969249649942}, {30, 0.0915095360978967}, {35, 0.0852967222935202},
        {40, 0.0801813320765331}, {50, 0.0721627498624585}};
    for (const auto& [bar, expected] : computed)
    {
        const GasParticleSystem s = table31(bar*1e5);
        const double umf = minimumFluidizationVelocity(s, 0.4);
        EXPECT_NEAR(umf, expected, 1e-12*expected) << bar << " bar";
        const double grad = ergunPressureGradient(0.4, umf, s.particleDiameter, s.gasDensity, s.gasViscosity);
        EXPECT_NEAR(grad/buoyantWeightGradient(s, 0.4), 1.0, 1e-13) << bar << " bar";
        // ... which is the base drag law's particle force balance at eps_mf: by eq. 2.34 with
        // the bed's pressure gradient, beta (u - v)/(eps (1 - eps)) = (rho_p - rho_g) g.
        DragState st;
        st.voidFraction = 0.4;
        st.slip = umf/0.4;
        st.diameter = s.particleDiameter;
        st.gasDensity = s.gasDensity;
        st.gasViscosity = s.gasViscosity;
        const double beta = ErgunWenYuDrag().beta(st);
        EXPECT_NEAR(beta*st.slip/(0.4*0.6)/((s.particleDensity - s.gasDensity)*s.gravity), 1.0, 1e-13);
    }
    EXPECT_THROW(minimumFluidizationVelocity(table31(1e5), 1.0), Error);
    GasParticleSystem floating = table31(1e5);
    floating.particleDensity = 1.0;   // lighter than the gas
    EXPECT_THROW(minimumFluidizationVelocity(floating, 0.4), Error);
}

// The terminal velocity satisfies the Schiller-Naumann force balance to 1e-10 (here: to
// rounding) across the Stokes, intermediate and Newton regimes and at 1-50 bar.
TEST(TerminalVelocity, ForceBalanceHolds)
{
    std::vector<GasParticleSystem> cases;
    for (double bar : {1.0, 10.0, 21.0, 50.0}) cases.push_back(table31(bar*1e5));
    GasParticleSystem riser;                 // Table 6.1: 500 um glass, 2600 kg/m^3, 1.2 bar
    riser.particleDiameter = 500e-6;
    riser.particleDensity = 2600.0;
    riser.gasDensity = idealGasDensity(1.2e5);
    riser.gasViscosity = muG;
    cases.push_back(riser);
    GasParticleSystem fine = table31(1e5);
    fine.particleDiameter = 10e-6;
    cases.push_back(fine);
    double last = INFINITY;
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        const double u = terminalVelocity(cases[i]);
        EXPECT_LT(std::fabs(forceBalanceResidual(cases[i], u)), 1e-10) << "case " << i << " u_t " << u;
        if (i < 4) { EXPECT_LT(u, last); last = u; }   // denser gas, slower fall
    }
    // Table 3.1 particles at 1 bar: u_t = 4.10400 m/s (Re_t = 255.8).
    EXPECT_NEAR(terminalVelocity(table31(1e5)), 4.10400390270976, 1e-9);
}

// Stokes limit: u_t -> u_Stokes = (rho_p - rho_g) g d^2/(18 mu); to first order
// 1 - u_t/u_Stokes = 0.15 Re^0.687 (eq. 2.37).
TEST(TerminalVelocity, StokesLimit)
{
    GasParticleSystem s = table31(1e5);
    for (double d : {1e-7, 1e-6, 1e-5})
    {
        s.particleDiameter = d;
        const double uStokes = (s.particleDensity - s.gasDensity)*s.gravity*d*d/(18*muG);
        const double u = terminalVelocity(s);
        const double Re = s.gasDensity*u*d/muG;
        EXPECT_NEAR(1 - u/uStokes, 0.15*std::pow(Re, 0.687), 0.02*0.15*std::pow(Re, 0.687)) << "d " << d;
        if (d == 1e-7) { EXPECT_NEAR(u/uStokes, 1.0, 1e-6); }
        EXPECT_LT(std::fabs(forceBalanceResidual(s, u)), 1e-10);
    }
}

// Newton regime (Re > 1000, Cd = 0.44): u_t = sqrt(4/3 (rho_p - rho_g) g d/(0.44 rho_g)).
// 5 mm steel (7800 kg/m^3) in air at 1 bar: 31.3126264922141 m/s, Re = 10283.
TEST(TerminalVelocity, NewtonRegime)
{
    GasParticleSystem s = table31(1e5);
    s.particleDiameter = 5e-3;
    s.particleDensity = 7800.0;
    const double exact = std::sqrt(4.0/3.0*(s.particleDensity - s.gasDensity)*s.gravity
                                   *s.particleDiameter/(0.44*s.gasDensity));
    EXPECT_NEAR(terminalVelocity(s), exact, 1e-12*exact);
    EXPECT_NEAR(exact, 31.3126264922141, 1e-9);
}

// A weight that falls inside Cd's jump at Re = 1000 has no exact root: the velocity at
// Re = 1000 is returned. 2 mm, rho_p = 1151.29246375532 kg/m^3 puts u_Stokes halfway
// between (Cd Re/24) u at Re = 1000- and 1000+.
TEST(TerminalVelocity, InsideTheSchillerNaumannJump)
{
    GasParticleSystem s = table31(1e5);
    s.particleDiameter = 2e-3;
    s.particleDensity = 1151.29246375532;
    const double u1000 = 1000*muG/(s.gasDensity*s.particleDiameter);
    EXPECT_NEAR(terminalVelocity(s), u1000, 1e-12*u1000);
}

TEST(TerminalVelocity, BadInput)
{
    GasParticleSystem s = table31(1e5);
    s.particleDensity = 1.0;
    EXPECT_THROW(terminalVelocity(s), Error);
    s = table31(1e5);
    s.particleDiameter = -1e-3;
    EXPECT_THROW(terminalVelocity(s), Error);
    s = table31(1e5);
    s.gravity = 0;
    EXPECT_THROW(terminalVelocity(s), Error);
}

// Layered Ergun: a uniform bed of n layers is n h times Ergun's gradient, and its u_mf
// (weight per area of that bed) is minimumFluidizationVelocity; cells in parallel pass more
// than their mean void fraction would (Ergun's resistance is convex in eps); an empty layer
// passes freely.
TEST(LayeredErgun, UniformBedParallelCellsAndEmptyLayers)
{
    const GasParticleSystem s = table31(1e5);
    const double eps = 0.42, h = 0.01, u = 0.2;
    const std::vector<double> uniform(5*4, eps);     // 5 layers of 4 cells
    const double dp = layeredErgunPressureDrop(uniform, 5, h, s, u);
    EXPECT_NEAR(dp, 5*h*ergunPressureGradient(eps, u, s.particleDiameter, s.gasDensity, s.gasViscosity),
                1e-9*dp);
    const double weight = buoyantWeightGradient(s, eps)*5*h;
    EXPECT_NEAR(layeredMinimumFluidizationVelocity(uniform, 5, h, s, weight, 10.0),
                minimumFluidizationVelocity(s, eps), 1e-9);
    std::vector<double> mixed = uniform;
    for (int k = 0; k < 5; ++k) { mixed[4*k] = eps - 0.05; mixed[4*k + 1] = eps + 0.05; }
    EXPECT_LT(layeredErgunPressureDrop(mixed, 5, h, s, u), dp);
    std::vector<double> withEmpty = uniform;
    withEmpty[4*4 + 2] = 1.0;                        // top layer has an empty cell
    EXPECT_NEAR(layeredErgunPressureDrop(withEmpty, 5, h, s, u), 0.8*dp, 1e-9*dp);
    EXPECT_EQ(layeredMinimumFluidizationVelocity(uniform, 5, h, s, 1e9, 10.0), 0.0);
    EXPECT_THROW(layeredErgunPressureDrop(std::vector<double>(7, eps), 5, h, s, u), Error);
}
