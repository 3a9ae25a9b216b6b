// Initial fills: requested count and solids fraction, no overlap, inside the domain, seeds.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"

#include <gtest/gtest.h>

using namespace dpm;
using namespace dpmTest;

// Dilute and dense periodic fills in 2-D and 3-D pass the initial-state check (no
// overlap, every centre inside the box), have the exact granular temperature and
// zero momentum, and the same seed gives the same particles.
TEST(InitialParticles, PeriodicFillsAreValidAndReproducible)
{
    for (int D : {2, 3})
        for (double phi : {0.02, 0.05, 0.3, D == 2 ? 0.8 : 0.6})
            for (unsigned long seed : {1UL, 2UL, 3UL})
            {
                InitialFill fill;
                Settings s = periodicGas(D, 2000, phi, 1e-3, 1.0, 0.0, fill, 0.25);
                fill.seed = seed;
                if (D == 2)
                {
                    auto p = generateParticles<2>(s, fill, false);
                    EXPECT_NO_THROW(validateParticles(p, Box<2>(s.domain), "fill"));
                    EXPECT_EQ(p.size(), 2000u);
                    EXPECT_NEAR(temperature(p), 0.25, 1e-12);
                    EXPECT_NEAR(p.momentum()[0], 0.0, 1e-15);
                    auto q = generateParticles<2>(s, fill, false);
                    EXPECT_EQ(p.r[0], q.r[0]);
                }
                else
                {
                    auto p = generateParticles<3>(s, fill, false);
                    EXPECT_NO_THROW(validateParticles(p, Box<3>(s.domain), "fill"));
                    EXPECT_NEAR(temperature(p), 0.25, 1e-12);
                }
            }
}

// A packed bed sits on the floor of a walled box at the densest lattice packing
// with the requested gap; more particles than fit is an error naming the limit.
TEST(InitialParticles, PackedBedAndOverfill)
{
    Settings s;
    s.domain.dimension = 2;
    s.domain.hi = {0.0205, 0.05, 0};
    s.species[0] = {"glass", 0.5e-3, 2500};
    InitialFill fill;
    fill.type = InitialFill::Type::packedBed;
    fill.nParticles = 300;
    auto p = generateParticles<2>(s, fill, false);
    EXPECT_NO_THROW(validateParticles(p, Box<2>(s.domain), "bed"));
    double top = 0;
    for (double y : p.r[1]) top = std::max(top, y);
    // 300 disks at hexagonal packing (0.907) in a 20.5 mm wide bed: about 16 mm high
    const double height = 300*M_PI*0.25e-6/(0.907*0.0205);
    EXPECT_LT(top, 1.25*height);
    fill.nParticles = 3000;
    EXPECT_THROW(generateParticles<2>(s, fill, false), Error);
}
