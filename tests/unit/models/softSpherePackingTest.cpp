// The softSphere model's settled packing against the hard-sphere model's on the same fill, as the stiffness grows.
#include "../testSystems.hpp"
#include "dpm/models/softSphere/softSphereModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dpm;
using namespace dpmTest;

namespace {

//- The mass centre's height above the floor of 150 disks (1 mm) settled in a box 10.5 mm
//  wide, 0.2 s after the fill (granular temperature by then below 1e-6 (m/s)^2), with
//  the hardSphere model (maxOverlap 0) or softSphere with that target overlap at 0.5 m/s.
double settledHeight(double maxOverlap)
{
    Settings s = settlingBox2D(0.9, 0.2, 0.0);
    if (maxOverlap > 0)
    {
        s.particleModel = "softSphere";
        s.softSphere.maxOverlap = maxOverlap;
        s.softSphere.impactVelocity = 0.5;
    }
    InitialFill fill;
    fill.nParticles = 150;
    Simulation<2> sim = makeSimulation<2>(s, fill);
    for (int k = 0; k < 2000; ++k) sim.step();
    EXPECT_LT(temperature(sim.particles()), 1e-6) << "maxOverlap " << maxOverlap;
    double h = 0;
    for (double y : sim.particles().r[1]) h += y;
    return h/sim.particles().size();
}

} // namespace

// As kn grows (target overlap 4%, 1%, 0.25% of d at 0.5 m/s: kn x 16 each) the settled
// bed's height approaches the hard-sphere bed's from the same fill. The soft bed sits
// lower by its overlaps (resting overlaps, m g/kn per layer below, grow with depth) and
// packs differently where the fill's cascade differs; the stiff case is within 3% of the
// hard one (issue 12), and the gap shrinks as the stiffness grows (at 1% and 0.25% it is
// below the 4% case's). Measured: soft/hard 0.9950, 1.0011, 0.9999 at 4%, 1%, 0.25%: the
// gap falls about as the overlap (0.5%, 0.11%, 0.01%), and the fill's different cascades
// leave a scatter of about 0.1% on top.
TEST(SoftSpherePacking, SettledHeightApproachesTheHardSphereBed)
{
    const double hard = settledHeight(0);
    const double soft4 = settledHeight(0.04), soft1 = settledHeight(0.01), soft025 = settledHeight(0.0025);
    std::printf("settled mass centre: hard %.6g m; soft 4%%: %.6g, 1%%: %.6g, 0.25%%: %.6g (ratios %.4f %.4f %.4f)\n",
                hard, soft4, soft1, soft025, soft4/hard, soft1/hard, soft025/hard);
    EXPECT_NEAR(soft025/hard, 1.0, 0.03);
    EXPECT_LT(std::abs(soft1/hard - 1), std::abs(soft4/hard - 1));
    EXPECT_LT(std::abs(soft025/hard - 1), std::abs(soft4/hard - 1));
}
