// Area weighting (eqs. 2.39-2.40) and its transpose, and the staggered face stencils.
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

// ---- Area weighting and its transpose ---------------------------------------------------------

// Eqs. 2.39-2.40 (bilinear; trilinear in 3-D) reproduce a linear field exactly between the
// first and last rows of cell centres, and its value at the nearest centre row beyond them.
TEST(GridWeights, InterpolationIsExactForLinearFields)
{
    const FluidGrid<3> g({0, 0, 0}, {0.1, 0.4, 0.05}, {10, 20, 5});
    auto f = [](const std::array<double, 3>& x) { return 1.5 - 2.0*x[0] + 0.7*x[1] + 3.1*x[2]; };
    std::vector<double> field(g.nCells());
    for (int c = 0; c < g.nCells(); ++c) field[c] = f(g.centre(c));
    Random rng(2);
    for (int t = 0; t < 1000; ++t)
    {
        std::array<double, 3> x{};
        for (int d = 0; d < 3; ++d) x[d] = rng.uniform(g.lo[d] + 0.5*g.h[d], g.hi[d] - 0.5*g.h[d]);
        const auto s = interpolationStencil(g, x);
        EXPECT_NEAR(s.interpolate(field.data()), f(x), 1e-14);
        double wsum = 0;
        for (double w : s.weight) { EXPECT_GE(w, 0.0); wsum += w; }
        EXPECT_NEAR(wsum, 1.0, 1e-15);
    }
    // Between the wall and the first centre row in x (x < h/2): the first row's value.
    const std::array<double, 3> x{0.2*g.h[0], 0.123, 0.031};
    EXPECT_NEAR(interpolationStencil(g, x).interpolate(field.data()), f({0.5*g.h[0], x[1], x[2]}), 1e-14);
    const std::array<double, 3> y{0.05, g.hi[1] - 0.1*g.h[1], 0.031};
    EXPECT_NEAR(interpolationStencil(g, y).interpolate(field.data()), f({y[0], g.hi[1] - 0.5*g.h[1], y[2]}), 1e-14);

    // 2-D, vector field stored x y z per cell (OpenFOAM layout), component 1.
    const FluidGrid<2> g2({0, 0}, {0.1, 0.4}, {20, 40});
    std::vector<double> U(3*g2.nCells());
    for (int c = 0; c < g2.nCells(); ++c) { const auto xc = g2.centre(c); U[3*c + 1] = 4*xc[0] - 9*xc[1]; }
    const std::array<double, 2> p{0.0432, 0.2718};
    EXPECT_NEAR(interpolationStencil(g2, p).interpolate(U.data(), 3, 1), 4*p[0] - 9*p[1], 1e-14);
}

// Eq. 2.40 as printed: weights (DX - dx)(DY - dy)/(DX DY) etc. with dx, dy the offsets from the
// lower-left node.
TEST(GridWeights, MatchesEq240)
{
    const FluidGrid<2> g({0, 0}, {0.1, 0.4}, {20, 40});
    const double DX = g.h[0], DY = g.h[1];
    const int i = 7, j = 13;
    const double dx = 0.3*DX, dy = 0.8*DY;
    const auto s = interpolationStencil(g, {g.centre(0, i) + dx, g.centre(1, j) + dy});
    EXPECT_EQ(s.cell[0], g.index({i, j}));
    EXPECT_EQ(s.cell[1], g.index({i + 1, j}));
    EXPECT_EQ(s.cell[2], g.index({i, j + 1}));
    EXPECT_EQ(s.cell[3], g.index({i + 1, j + 1}));
    EXPECT_NEAR(s.weight[0], (DX - dx)*(DY - dy)/(DX*DY), 1e-14);
    EXPECT_NEAR(s.weight[1], dx*(DY - dy)/(DX*DY), 1e-14);
    EXPECT_NEAR(s.weight[2], (DX - dx)*dy/(DX*DY), 1e-14);
    EXPECT_NEAR(s.weight[3], dx*dy/(DX*DY), 1e-14);
}

// Spreading (eq. 2.49 distributed "using the area weighted averaging technique") is the
// transpose of interpolation: totals are conserved to round-off (Newton's third law) and
// sum_c spread(q)_c f_c = sum_p q_p interpolate(f)_p.
TEST(GridWeights, SpreadingConservesAndIsTheTranspose)
{
    const FluidGrid<3> g({0, 0, 0}, {0.02, 0.06, 0.01}, {4, 12, 2}, {true, false, false});
    Random rng(9);
    std::array<std::vector<double>, 3> r;
    std::vector<double> q, force;
    for (int p = 0; p < 5000; ++p)
    {
        for (int d = 0; d < 3; ++d) r[d].push_back(rng.uniform(g.lo[d], g.hi[d]));   // walls included
        q.push_back(rng.uniform(-1, 1));
        force.push_back(rng.uniform(-1e-6, 1e-6));
    }
    GridWeights<3> w;
    w.build(g, r);
    std::vector<double> field(g.nCells(), 0.0);
    w.spread(q, field.data());
    const double total = std::accumulate(q.begin(), q.end(), 0.0);
    double absTotal = 0;
    for (double v : q) absTotal += std::abs(v);
    EXPECT_NEAR(std::accumulate(field.begin(), field.end(), 0.0), total, 1e-14*absTotal);

    std::vector<double> f(g.nCells()), fp;
    for (double& v : f) v = rng.uniform(-1, 1);
    w.interpolate(f.data(), fp);
    double lhs = 0, rhs = 0;
    for (int c = 0; c < g.nCells(); ++c) lhs += field[c]*f[c];
    for (std::size_t p = 0; p < q.size(); ++p) rhs += q[p]*fp[p];
    EXPECT_NEAR(lhs, rhs, 1e-13*absTotal);

    // Reaction force per unit volume on the gas: integrated over the cells it is -sum F.
    std::vector<double> S(3*g.nCells(), 0.0);
    w.spreadReaction(force, g.cellVolume(), S.data(), 3, 2);
    double gasForce = 0, particleForce = 0, absForce = 0;
    for (int c = 0; c < g.nCells(); ++c) { gasForce += S[3*c + 2]*g.cellVolume(); EXPECT_EQ(S[3*c], 0.0); }
    for (double F : force) { particleForce += F; absForce += std::abs(F); }
    EXPECT_NEAR(gasForce, -particleForce, 1e-14*absForce);
    EXPECT_THROW(w.spreadReaction(force, 0.0, S.data()), Error);
    EXPECT_THROW(w.spread({1.0}, field.data()), Error);
}

// Periodic directions wrap: a point between the last and first centre rows uses both.
TEST(GridWeights, PeriodicWrap)
{
    const FluidGrid<2> g({0, 0}, {1, 1}, {4, 4}, {true, false});
    const auto s = interpolationStencil(g, {0.99, 0.5});
    // centres at 0.875 (cell 3) and 1.125 (cell 0, wrapped): f = (0.99 - 0.875)/0.25 = 0.46
    EXPECT_EQ(s.cell[0], g.index({3, 1}));
    EXPECT_EQ(s.cell[1], g.index({0, 1}));
    EXPECT_NEAR(s.weight[1]/(s.weight[0] + s.weight[1]), 0.46, 1e-14);
}

// Staggered (face) stencils: a linear field sampled at the internal faces normal to d
// (lo + (i + 1) h along d, cell centres across) is reproduced exactly between them; beyond
// the first/last internal face the value is clamped to it (nothing on boundary faces).
TEST(FaceWeights, InterpolationIsExactForLinearFieldsOnInternalFaces)
{
    const FluidGrid<2> g({0, 0}, {0.1, 0.4}, {20, 40});
    auto f = [](double x, double y) { return 0.3 + 5.0*x - 2.0*y; };
    for (int d = 0; d < 2; ++d)
    {
        const auto m = internalFaceCounts(g, d);
        EXPECT_EQ(m[d], g.n[d] - 1);
        EXPECT_EQ(m[1 - d], g.n[1 - d]);
        std::vector<double> field(m[0]*m[1]);
        for (int j = 0; j < m[1]; ++j)
            for (int i = 0; i < m[0]; ++i)
            {
                const double x = d == 0 ? (i + 1)*g.h[0] : (i + 0.5)*g.h[0];
                const double y = d == 1 ? (j + 1)*g.h[1] : (j + 0.5)*g.h[1];
                field[i + m[0]*j] = f(x, y);
            }
        Random rng(7 + d);
        for (int t = 0; t < 500; ++t)
        {
            std::array<double, 2> x{};
            for (int e = 0; e < 2; ++e)
            {
                const double lo = e == d ? g.h[e] : 0.5*g.h[e];
                x[e] = rng.uniform(lo, g.hi[e] - lo);
            }
            const auto st = faceStencil(g, x, d);
            EXPECT_NEAR(st.interpolate(field.data()), f(x[0], x[1]), 1e-14);
            double wsum = 0;
            for (int k = 0; k < st.size; ++k) { EXPECT_GE(st.weight[k], 0.0); wsum += st.weight[k]; }
            EXPECT_NEAR(wsum, 1.0, 1e-15);
        }
    }
    // a particle resting on the floor (y = r) takes the first internal y-face row's value
    const std::array<double, 2> floor{0.0437, 0.5e-3};
    std::vector<double> rows(20*39);
    for (int j = 0; j < 39; ++j) for (int i = 0; i < 20; ++i) rows[i + 20*j] = j;
    EXPECT_NEAR(faceStencil(g, floor, 1).interpolate(rows.data()), 0.0, 1e-15);
    const std::array<double, 2> lid{0.0437, 0.4 - 1e-4};
    EXPECT_NEAR(faceStencil(g, lid, 1).interpolate(rows.data()), 38.0, 1e-15);
    // periodic or single-cell directions have no such stencil
    EXPECT_THROW(faceStencil(FluidGrid<2>({0, 0}, {1, 1}, {4, 4}, {true, false}), floor, 0), Error);
    EXPECT_THROW(faceStencil(FluidGrid<2>({0, 0}, {1, 1}, {1, 4}), floor, 0), Error);
}
