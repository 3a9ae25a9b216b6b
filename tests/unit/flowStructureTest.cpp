// Flow-structure measures on hand-set velocity fields: granular temperature, E_conv,
// E_gran, Froude numbers, solids fraction fluctuation.
#include "dpm/flowStructure.hpp"

#include <gtest/gtest.h>

using namespace dpm;

namespace {

// Two cells side by side (0.02 x 0.01 m, 2 x 1 cells): cell 0 holds two particles moving
// at (1 +- 0.3, 0), cell 1 two at (0, -2 +- 0.4) and (0.5, -2). Equal masses m.
ParticleStore<2> handSetParticles()
{
    ParticleStore<2> p;
    const double R = 0.5e-3, rho = 1000;
    p.add({0.002, 0.005}, {1.3, 0.0}, R, rho, 0);
    p.add({0.006, 0.003}, {0.7, 0.0}, R, rho, 0);
    p.add({0.012, 0.004}, {0.0, -2.4}, R, rho, 0);
    p.add({0.018, 0.006}, {0.5, -1.6}, R, rho, 0);
    return p;
}

} // namespace

// theta_c = <|v - v_c|^2>/2: cell 0: (0.3^2 + 0.3^2)/2/2 = 0.045; cell 1: mean (0.25, -2),
// deviations (-0.25, -0.4), (0.25, 0.4): (2 (0.0625 + 0.16))/2/2 = 0.11125 (eqs. 2.52-2.54).
TEST(FlowStructure, GranularTemperatureOfAHandSetField)
{
    const FluidGrid<2> grid({0, 0}, {0.02, 0.01}, {2, 1});
    const ParticleStore<2> p = handSetParticles();
    const CellMotion<2> c = cellMotion(grid, p);
    ASSERT_EQ(c.count[0], 2);
    ASSERT_EQ(c.count[1], 2);
    EXPECT_NEAR(c.meanVelocity[0][0], 1.0, 1e-14);
    EXPECT_NEAR(c.meanVelocity[0][1], 0.25, 1e-14);
    EXPECT_NEAR(c.meanVelocity[1][1], -2.0, 1e-14);
    EXPECT_NEAR(c.theta[0], 0.045, 1e-14);
    EXPECT_NEAR(c.theta[1], 0.11125, 1e-14);
    const double m = p.mass[0];
    const FlowStructure f = flowStructure(c, p, 1, 0.0, 9.81);
    EXPECT_NEAR(f.theta, 0.5*(0.045 + 0.11125), 1e-14);                 // equal cell masses
    EXPECT_NEAR(f.convective, 0.5*2*m*1.0 + 0.5*2*m*(0.0625 + 4.0), 1e-14*m);   // eq. 3.4
    EXPECT_NEAR(f.granular, 2*m*0.045 + 2*m*0.11125, 1e-14*m);           // eq. 3.5, D/2 = 1
    EXPECT_NEAR(f.convective + f.granular, p.kineticEnergy(), 1e-12*p.kineticEnergy());  // eq. 3.2
    EXPECT_NEAR(f.massCentre, 0.0045, 1e-15);                            // eq. 3.8
    EXPECT_NEAR(f.froude, f.theta/(9.81*0.0045), 1e-12);                 // eq. 3.7
}

// A bed at rest: no fluctuation, Froude numbers zero.
TEST(FlowStructure, FroudeOfABedAtRestIsZero)
{
    const FluidGrid<2> grid({0, 0}, {0.02, 0.01}, {2, 1});
    ParticleStore<2> p = handSetParticles();
    for (auto& v : p.v) std::fill(v.begin(), v.end(), 0.0);
    const FlowStructure f = flowStructure(cellMotion(grid, p), p, 1, 0.0, 9.81);
    EXPECT_EQ(f.theta, 0.0);
    EXPECT_EQ(f.froude, 0.0);
    EXPECT_EQ(f.granular, 0.0);
    EXPECT_EQ(dissipationFroude(0.0, 0.0, 0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(dissipationFroude(1.0, 0.5, 0.5, 4.0), 0.5);       // eq. 3.6
}

// Eq. 2.55 for cells at f_s = 0.2, 0.4, 0.6: mean 0.4, fluctuation (0.04 + 0 + 0.04)/3.
TEST(FlowStructure, SolidsFractionFluctuation)
{
    EXPECT_NEAR(solidsFractionFluctuation({0.8, 0.6, 0.4}), 0.08/3, 1e-15);
    EXPECT_EQ(solidsFractionFluctuation({0.5, 0.5}), 0.0);
}
