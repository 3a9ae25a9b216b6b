// The void fraction: degenerate placements, eq. 2.48 on close packings, eq. 2.50, particle stores.
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/coupling/gridWeights.hpp"
#include "dpm/core/random.hpp"
#include "dpm/coupling/voidFraction.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numeric>
#include <vector>

using namespace dpm;

namespace {
const double pi = M_PI;
} // namespace


// Degenerate placements: centres on grid lines and vertices, circles tangent to lines, a
// circle inscribed in a cell, and centres a round-off away from all of these.
TEST(VoidFraction, DegeneratePlacementsStayExact)
{
    const FluidGrid<2> g2({0, 0}, {0.1, 0.4}, {20, 40});
    const FluidGrid<3> g3({0, 0, 0}, {0.02, 0.03, 0.02}, {8, 12, 5});
    VoidFractionField vf;
    const double hx = g2.h[0], hy = g2.h[1];
    for (double R : {0.25*hx, 0.5*hx, 0.3*hx})
        for (double ox : {0.0, R, -R, 0.5*hx, 1e-17, -1e-17})
            for (double oy : {0.0, R, -R, 0.5*hy, 1e-17})
                for (double eps : {0.0, 1e-15, -1e-15})
                {
                    const double cx = 5*hx + ox + eps, cy = 11*hy + oy - eps, A = pi*R*R;
                    computeVoidFraction<2>(g2, {std::vector<double>{cx}, std::vector<double>{cy}}, {R}, vf);
                    ASSERT_NEAR(std::accumulate(vf.solids.begin(), vf.solids.end(), 0.0), A, 1e-12*A);
                    for (std::size_t k = 0; k < vf.weights.cell.size(); ++k)
                    {
                        const auto ij = g2.ijk(vf.weights.cell[k]);
                        ASSERT_GT(vf.weights.fraction[k], 0.0);
                        ASSERT_NEAR(vf.solids[vf.weights.cell[k]],
                                    circleRectangleOverlap(cx, cy, R, ij[0]*hx, (ij[0] + 1)*hx, ij[1]*hy, (ij[1] + 1)*hy),
                                    1e-14*A);
                    }
                }
    const double h = g3.h[0];
    for (double R : {0.5*h, 0.3*h})
        for (double o : {0.0, R, -R, 0.5*h, 1e-17})
            for (double eps : {0.0, 1e-15})
            {
                const std::array<double, 3> c{3*h + o + eps, 4*h + o, 2*g3.h[2] - eps};
                const double V = 4.0/3.0*pi*R*R*R;
                computeVoidFraction<3>(g3, {std::vector<double>{c[0]}, std::vector<double>{c[1]}, std::vector<double>{c[2]}},
                                       {R}, vf);
                ASSERT_NEAR(std::accumulate(vf.solids.begin(), vf.solids.end(), 0.0), V, 1e-12*V);
                for (double f : vf.weights.fraction) ASSERT_GT(f, 0.0);
            }
    // A centre on a vertex: a quarter (eighth) in each of the 4 (8) cells.
    computeVoidFraction<2>(g2, {std::vector<double>{3*hx}, std::vector<double>{7*hy}}, {0.4*hx}, vf);
    ASSERT_EQ(vf.weights.cell.size(), 4u);
    for (double f : vf.weights.fraction) EXPECT_NEAR(f, 0.25, 1e-14);
    computeVoidFraction<3>(g3, {std::vector<double>{3*h}, std::vector<double>{5*h}, std::vector<double>{2*g3.h[2]}},
                           {0.4*h}, vf);
    ASSERT_EQ(vf.weights.cell.size(), 8u);
    for (double f : vf.weights.fraction) EXPECT_NEAR(f, 0.125, 1e-14);
}

// ---- Void fraction: eq. 2.48, close packings, eq. 2.50 ----------------------------------------

// Eq. 2.48: eps_3D = 1 - 2/sqrt(pi sqrt 3) (1 - eps_2D)^(3/2). The 2-D hexagonal close packing
// (solids area fraction pi/(2 sqrt 3) = 0.9069) becomes the FCC close packing, solids volume
// fraction pi/(3 sqrt 2) = 0.7405, i.e. eps_3D = 0.2595 ("0.26", section 3.5.1), exactly.
TEST(VoidFraction, Eq248MapsHexagonalToFccClosePacking)
{
    const double phi2DHex = pi/(2*std::sqrt(3.0)), phi3DFcc = pi/(3*std::sqrt(2.0));
    EXPECT_NEAR(voidFraction3DFrom2D(1 - phi2DHex), 1 - phi3DFcc, 1e-15);
    EXPECT_NEAR(voidFraction3DFrom2D(1 - phi2DHex), 0.2595, 1e-4);
    EXPECT_EQ(voidFraction3DFrom2D(1.0), 1.0);                          // no particles
    EXPECT_NEAR(voidFraction3DFrom2D(0.0), 1 - 2/std::sqrt(pi*std::sqrt(3.0)), 1e-15);
    EXPECT_NEAR(voidFraction3DFrom2D(-0.1), voidFraction3DFrom2D(0.0), 0.0); // clamped
}

// A periodic grid whose cells are the rectangular unit cells (d x d sqrt 3, two disks) of a
// hexagonal packing of touching disks: every cell holds exactly pi/(2 sqrt 3) solids, though
// the disks straddle cell faces and corners, so eq. 2.48 gives 0.2595 in every cell.
TEST(VoidFraction, HexagonalPackingOnAPeriodicGrid)
{
    const double dp = 1e-3, R = dp/2, hy = dp*std::sqrt(3.0);
    const int nx = 6, ny = 5;
    const FluidGrid<2> g({0, 0}, {nx*dp, ny*hy}, {nx, ny}, {true, true});
    std::array<std::vector<double>, 2> r;
    std::vector<double> radius;
    const double shift[2] = {0.3*dp, 0.17*dp};   // arbitrary offset of the lattice
    for (int j = 0; j < 2*ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            r[0].push_back(shift[0] + (i + 0.5*(j % 2))*dp);
            r[1].push_back(shift[1] + j*hy/2);
            radius.push_back(R);
        }
    VoidFractionField vf;
    computeVoidFraction(g, r, radius, vf);
    for (int c = 0; c < g.nCells(); ++c)
    {
        EXPECT_NEAR(vf.solidsFraction[c], pi/(2*std::sqrt(3.0)), 1e-12);
        EXPECT_NEAR(vf.eps[c], 1 - pi/(3*std::sqrt(2.0)), 1e-12);
    }
    // Particle volume in a 2-D cell of the virtual depth of eq. 2.50.
    std::vector<double> vol;
    particleVolumePerCell(vf.weights, radius, g.nCells(), vol);
    for (int c = 0; c < g.nCells(); ++c)
        EXPECT_NEAR(vol[c]/virtualCellVolume(g.h[0], g.h[1], dp),
                    2*sphereVolumeOfRadius(R)/(dp*hy*2*std::pow(3.0, -0.75)*dp), 1e-12);
}

// FCC on a periodic grid of cubic unit cells (4 spheres each): solids pi/(3 sqrt 2) everywhere.
TEST(VoidFraction, FccPackingOnAPeriodicGrid)
{
    const double a = 2e-3, R = a/(2*std::sqrt(2.0));
    const int n = 3;
    const FluidGrid<3> g({0, 0, 0}, {n*a, n*a, n*a}, {n, n, n}, {true, true, true});
    std::array<std::vector<double>, 3> r;
    std::vector<double> radius;
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                for (const auto& b : basis)
                {
                    r[0].push_back((i + b[0] + 0.11)*a);
                    r[1].push_back((j + b[1] + 0.23)*a);
                    r[2].push_back((k + b[2] + 0.37)*a);
                    radius.push_back(R);
                }
    VoidFractionField vf;
    computeVoidFraction(g, r, radius, vf);
    std::vector<double> vol;
    particleVolumePerCell(vf.weights, radius, g.nCells(), vol);
    for (int c = 0; c < g.nCells(); ++c)
    {
        EXPECT_NEAR(vf.eps[c], 1 - pi/(3*std::sqrt(2.0)), 1e-12);
        EXPECT_NEAR(vol[c], vf.solids[c], 1e-12*vf.solids[c]);
    }
}

// Eq. 2.50: V_cell = DX DY 2 3^(-3/4) Dp, depth 0.8774 Dp. It is the depth at which a single
// layer's volume fraction phi_2D (2/3) Dp/depth equals eq. 2.48 at phi_2D = pi/4.
TEST(VoidFraction, Eq250VirtualDepth)
{
    const double Dp = 0.949e-3;
    EXPECT_NEAR(virtualDepth(Dp), 0.877383*Dp, 1e-6*Dp);
    EXPECT_NEAR(virtualCellVolume(5e-3, 1e-2, Dp), 5e-3*1e-2*2*std::pow(3.0, -0.75)*Dp, 1e-20);
    const double phi2 = pi/4;
    EXPECT_NEAR(phi2*2.0/3.0*Dp/virtualDepth(Dp), 1 - voidFraction3DFrom2D(1 - phi2), 1e-14);
}

// Particles stored with lazy positions give the same result as explicit positions; a particle
// sticking out of a non-periodic grid keeps its whole area in the boundary cells.
TEST(VoidFraction, ParticleStoreAndBoundaryCells)
{
    const FluidGrid<2> g({0, 0}, {0.01, 0.02}, {4, 8});
    ParticleStore<2> p;
    Random rng(1);
    for (int i = 0; i < 50; ++i)
    {
        p.add({rng.uniform(0, 0.01), rng.uniform(0, 0.02)}, {rng.uniform(-1, 1), rng.uniform(-1, 1)},
              rng.uniform(0.2e-3, 1e-3), 1000, 0, rng.uniform(0, 1e-4));
    }
    const double T = 2e-4;
    std::array<std::vector<double>, 2> r;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < 2; ++d) r[d].push_back(p.positionAt(d, i, T));
    VoidFractionField a, b;
    computeVoidFractionAt(g, p, T, a);
    computeVoidFraction(g, r, p.radius, b);
    EXPECT_EQ(a.solids, b.solids);
    EXPECT_EQ(a.weights.cell, b.weights.cell);
    double total = 0;
    for (double R : p.radius) total += pi*R*R;
    EXPECT_NEAR(std::accumulate(a.solids.begin(), a.solids.end(), 0.0), total, 1e-12*total);
    EXPECT_THROW(computeVoidFraction<2>(g, {std::vector<double>{0.0}, std::vector<double>{}}, {1e-3}, a), Error);

    // Deposit by overlap: a particle count per cell that adds up to the number of particles.
    std::vector<double> count(g.nCells(), 0.0);
    a.weights.deposit(std::vector<double>(p.size(), 1.0), count);
    EXPECT_NEAR(std::accumulate(count.begin(), count.end(), 0.0), double(p.size()), 1e-12);

    // Interpolation stencils from the store equal those from explicit positions.
    GridWeights<2> wa, wb;
    wa.buildAt(g, p, T);
    wb.build(g, r);
    ASSERT_EQ(wa.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(wa[i].cell, wb[i].cell);
        EXPECT_EQ(wa[i].weight, wb[i].weight);
    }
}

