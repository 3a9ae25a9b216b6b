// Table A1's columns (thesis appendix 1) on hand-set states and hand-set sample series.
#include "../testSystems.hpp"
#include "dpm/diagnostics/tableA1.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace dpm;

namespace {

// Four equal disks (spheres of 1 mm, 1000 kg/m^3) at (1.3, 0), (0.7, 0), (0, -2.4),
// (0.5, -1.6) m/s; mean velocity (0.625, -1).
ParticleStore<2> handSetParticles() { return dpmTest::fourHandSetDisks(); }

} // namespace

// Eq. 2.52 over the whole assembly: deviations from (0.625, -1) squared, x: 0.455625 +
// 0.005625 + 0.390625 + 0.015625 = 0.8675, y: 1 + 1 + 1.96 + 0.36 = 4.32; theta =
// 5.1875/(n = 2)/(N = 4) = 0.6484375, by hand. Equal to (E_kin - M V^2/2)/M in 2-D
// (5.375/4 - 0.6953125). Tolerance: round-off of a few sums.
TEST(TableA1, GlobalGranularTemperatureOfAHandSetField)
{
    const ParticleStore<2> p = handSetParticles();
    const double theta = globalGranularTemperature(p);
    EXPECT_NEAR(theta, 0.6484375, 1e-14);
    const double M = 4*p.mass[0];
    EXPECT_NEAR(theta, (p.kineticEnergy() - 0.5*M*(0.625*0.625 + 1.0))/M, 1e-13);
}

// Eq. 3.7's "Fr = E_gran/E_pot = theta/(g <h>)" holds exactly in 2-D when the assembly's
// mean velocity is zero (then theta = E_kin/M): fr = E_kin/E_pot with E_pot = M g <h>
// (floor at 0). Tolerance: round-off.
TEST(TableA1, FroudeIsKineticOverPotentialEnergyIn2DAtZeroMeanVelocity)
{
    ParticleStore<2> p = handSetParticles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.v[0][i] -= 0.625;
        p.v[1][i] += 1.0;
    }
    const double g = 9.81, M = 4*p.mass[0], h = (0.005 + 0.003 + 0.004 + 0.006)/4;
    const double Ekin = p.kineticEnergy(), Epot = M*g*h;
    TableA1Window w(0, 0, M*g, 0, g);
    w.add({0.0, Ekin, 0, Epot, 0, 0, globalGranularTemperature(p), h});
    const TableA1Row r = w.row();
    EXPECT_NEAR(r.fr, Ekin/Epot, 1e-13*Ekin/Epot);
    EXPECT_NEAR(r.E_kinToE_tot, Ekin/(Ekin + Epot), 1e-15);
}

// A hand-set series: the sample before the start (t = 0.5 < 1) is left out; the rates are
// the changes between the first and last sample in the window over 2 s: W_drg = (22 - 12)/2
// = 5 J/s, W_dsp = (8 - 2)/2 = 3 J/s; the energies are the means (2, 0.2, 11: E_tot = 13.2
// J); E_pot,mf = weight x <h_mf> = 50 x 0.06 = 3 J; fr = 0.6/(9.81 x 0.12), frMf =
// 0.6/(9.81 x (0.12 - 0.06)); with E_tot^0 = 7 J the two columns that add rates (over
// 1 s) to energies: 3/(5 + 7) and (3 + 13.2)/(11 - 3). Exact by hand; tolerance round-off.
TEST(TableA1, WindowMeansAndRatesOfAHandSetSeries)
{
    TableA1Window w(1.0, 0.06, 50.0, 0.0, 9.81);
    w.add({0.5, 100, 100, 100, 0, 0, 100, 100, 7.0});
    w.add({1.0, 1.0, 0.1, 10.0, 12.0, 2.0, 0.3, 0.10, 7.0});
    w.add({2.0, 2.0, 0.2, 11.0, 16.0, 5.0, 0.6, 0.12, 7.0});
    w.add({3.0, 3.0, 0.3, 12.0, 22.0, 8.0, 0.9, 0.14, 7.0});
    const TableA1Row r = w.row();
    EXPECT_EQ(r.samples, 3);
    EXPECT_NEAR(r.duration, 2.0, 1e-15);
    EXPECT_NEAR(r.W_drg, 5.0, 1e-14);
    EXPECT_NEAR(r.W_dsp, 3.0, 1e-14);
    EXPECT_NEAR(r.E_kin, 2.0, 1e-14);
    EXPECT_NEAR(r.E_rot, 0.2, 1e-14);
    EXPECT_NEAR(r.E_pot, 11.0, 1e-14);
    EXPECT_NEAR(r.E_tot, 13.2, 1e-13);
    EXPECT_NEAR(r.E_kinToE_tot, 2.0/13.2, 1e-14);
    EXPECT_NEAR(r.E_potToE_tot, 11.0/13.2, 1e-14);
    EXPECT_NEAR(r.E_rotToE_tot, 0.2/13.2, 1e-14);
    EXPECT_NEAR(r.E_kinRotToE_pot, 2.2/11.0, 1e-14);
    EXPECT_NEAR(r.E_pot_mf, 3.0, 1e-14);
    EXPECT_NEAR(r.E_kinRotToE_potMinusE_pot_mf, 2.2/8.0, 1e-14);
    EXPECT_NEAR(r.W_dspToW_drgPlusE_tot0, 3.0/(5.0 + 7.0), 1e-14);         // E_tot^0 = 7 J
    EXPECT_NEAR(r.W_dspPlusE_totToE_potMinusE_pot_mf, (3.0 + 13.2)/8.0, 1e-14);
    EXPECT_NEAR(r.theta, 0.6, 1e-14);
    EXPECT_NEAR(r.massCentre, 0.12, 1e-15);
    EXPECT_NEAR(r.fr, 0.6/(9.81*0.12), 1e-13);
    EXPECT_NEAR(r.frMf, 0.6/(9.81*0.06), 1e-13);
}

// A window the run never reached reports zeros, not NaN.
TEST(TableA1, EmptyWindowIsZero)
{
    const TableA1Window w(5.0, 0.06, 50.0, 0.0, 9.81);
    const TableA1Row r = w.row();
    EXPECT_EQ(r.samples, 0);
    EXPECT_EQ(r.W_drg, 0.0);
    EXPECT_EQ(r.fr, 0.0);
    EXPECT_NEAR(r.E_pot_mf, 3.0, 1e-14);
}

// <h_mf> of Table 3.1's bed: 16,000 disks of 0.949 mm (volume as spheres) over a bottom of
// 0.1 m x one diameter at eps_mf = 0.4: h = 0.5 N (pi/6) d^2 / (0.1 x 0.6) = 0.062880 m;
// E_pot,mf = M g h = 5.167 mJ (rho_p 1170 kg/m^3). Table A1 gives no formula: its columns
// (E_kin + E_rot)/E_pot and (E_kin + E_rot)/(E_pot - E_pot,mf) imply 5.10-5.17 mJ in every
// row of every block, and its two fr columns <h_mf> = 0.0623-0.0631 m (computed from the
// printed, rounded values: hence the 1.5% tolerance on the comparison with the table).
TEST(TableA1, MinimumFluidizationMassCentreOfTable31Bed)
{
    const double d = 0.949e-3, N = 16000, Vp = M_PI/6*d*d*d;
    const double h = massCentreAtMinimumFluidization(N*Vp, 0.1*d, 0.4);
    EXPECT_NEAR(h, 0.5*N*M_PI/6*d*d/(0.1*0.6), 1e-15);
    EXPECT_NEAR(h, 0.06288, 1e-5);
    const double Epotmf = N*1170*Vp*9.81*h;
    EXPECT_NEAR(Epotmf, 5.13e-3, 0.015*5.13e-3);    // Table A1's implied E_pot,mf
    EXPECT_NEAR(h, 0.0627, 0.015*0.0627);           // Table A1's implied <h_mf>
}

// Row chi, 1 bar of Table A1 through the window, to check the definitions against the
// table's own columns: samples that hold the table's means (E_tot = 8.835 mJ, E_kin/E_tot
// 7.75%, E_rot/E_tot 0.05%, W_drg 6.184 and W_dsp 6.176 mJ/s) and E_pot,mf = 5.11 mJ (from
// the table, MinimumFluidizationMassCentreOfTable31Bed) must give its printed (E_kin +
// E_rot)/E_pot = 8.45%, (E_kin + E_rot)/(E_pot - E_pot,mf) = 0.2273 and
// (W_dsp + ...)/(E_pot - E_pot,mf) = 4.942; with E_tot^0 = 6.59 mJ, W_dsp,t/(W_drg,t +
// E_tot^0) = 48.36%. Tolerance 1%: the table prints 3-4 digits, and E_pot,mf, E_tot^0
// are inferred from it.
TEST(TableA1, ReproducesRowChiOneBarFromItsOwnMeans)
{
    const double Etot = 8.835e-3, Ekin = 0.0775*Etot, Erot = 0.0005*Etot, Epot = Etot - Ekin - Erot;
    const double Mg = 0.0821811, hmf = 5.11e-3/Mg;
    TableA1Window w(0, hmf, Mg, 0, 9.81);
    w.add({0.0, Ekin, Erot, Epot, 0.0, 0.0, 0, Epot/Mg, 6.59e-3});
    w.add({1.0, Ekin, Erot, Epot, 6.184e-3, 6.176e-3, 0, Epot/Mg, 6.59e-3});
    const TableA1Row r = w.row();
    EXPECT_NEAR(r.E_kinRotToE_pot, 0.0845, 0.01*0.0845);
    EXPECT_NEAR(r.E_kinRotToE_potMinusE_pot_mf, 0.2273, 0.01*0.2273);
    EXPECT_NEAR(r.W_dspPlusE_totToE_potMinusE_pot_mf, 4.942, 0.01*4.942);
    EXPECT_NEAR(r.W_dspToW_drgPlusE_tot0, 0.4836, 0.01*0.4836);
}
