// Coupling kernels: exact circle-cell and sphere-cell overlaps (eqs. 2.45-2.47), the 2-D to 3-D
// void fraction (2.48), virtual depth (2.50), area weighting (2.39, 2.40) and its transpose (2.49).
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

// ---- Independent references: Gauss-Legendre quadrature of exactly known slices -------------

struct GaussLegendre
{
    std::vector<double> x, w;   // on [0, 1]
    explicit GaussLegendre(int n)
    {
        for (int i = 0; i < n; ++i)
        {
            double z = std::cos(M_PI*(i + 0.75)/(n + 0.5)), dp = 0;
            for (int it = 0; it < 100; ++it)
            {
                double p0 = 1, p1 = z;
                for (int k = 2; k <= n; ++k) { const double p2 = ((2*k - 1)*z*p1 - (k - 1)*p0)/k; p0 = p1; p1 = p2; }
                dp = n*(z*p1 - p0)/(z*z - 1);
                const double dz = p1/dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            x.push_back(0.5*(1 - z));
            w.push_back(1.0/((1 - z*z)*dp*dp));
        }
    }
};

// Integral of f over [a, b] split at the given break points; each piece mapped through the
// smoothstep t -> 3t^2 - 2t^3, so square-root-type behaviour at the ends (tangencies) becomes
// smooth and the composite Gauss rule converges fast.
template<class F>
double integrate(F&& f, double a, double b, std::vector<double> breaks, int panels = 40)
{
    static const GaussLegendre gl(12);
    breaks.push_back(a);
    breaks.push_back(b);
    std::sort(breaks.begin(), breaks.end());
    double sum = 0;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
    {
        const double lo = std::max(a, breaks[k]), hi = std::min(b, breaks[k + 1]);
        if (!(hi > lo)) continue;
        for (int p = 0; p < panels; ++p)
            for (std::size_t q = 0; q < gl.x.size(); ++q)
            {
                const double t = (p + gl.x[q])/panels;
                const double s = lo + (hi - lo)*t*t*(3 - 2*t);
                sum += gl.w[q]/panels*(hi - lo)*6*t*(1 - t)*f(s);
            }
    }
    return sum;
}

// Area of the disk in [x0,x1] x [y0,y1] as the integral of chord lengths, x = cx + R sin(theta),
// split where a chord end crosses y0 or y1 (kinks).
double circleRectangleReference(double cx, double cy, double R, double x0, double x1, double y0, double y1)
{
    const double ta = std::asin(std::clamp((x0 - cx)/R, -1.0, 1.0));
    const double tb = std::asin(std::clamp((x1 - cx)/R, -1.0, 1.0));
    std::vector<double> br;
    for (double ye : {y0, y1})
        if (std::abs(ye - cy) < R)
        {
            const double t = std::acos(std::abs(ye - cy)/R);
            br.push_back(t);
            br.push_back(-t);
        }
    return integrate([&](double t)
    {
        const double h = R*std::cos(t);
        const double L = std::min(y1, cy + h) - std::max(y0, cy - h);
        return L > 0 ? L*R*std::cos(t) : 0.0;
    }, ta, tb, br);
}

// Volume of the ball in a box as the integral over z of the (exact, separately tested)
// circle-rectangle area of the slice, z = cz + R sin(theta), split where the slice radius
// R cos(theta) equals the distance to a box edge line or corner.
double sphereBoxReference(const std::array<double, 3>& c, double R,
                          const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
    const double ta = std::asin(std::clamp((lo[2] - c[2])/R, -1.0, 1.0));
    const double tb = std::asin(std::clamp((hi[2] - c[2])/R, -1.0, 1.0));
    std::vector<double> dist;
    for (double xe : {lo[0], hi[0]}) dist.push_back(std::abs(xe - c[0]));
    for (double ye : {lo[1], hi[1]}) dist.push_back(std::abs(ye - c[1]));
    for (double xe : {lo[0], hi[0]})
        for (double ye : {lo[1], hi[1]}) dist.push_back(std::hypot(xe - c[0], ye - c[1]));
    std::vector<double> br;
    for (double d : dist)
        if (d < R) { br.push_back(std::acos(d/R)); br.push_back(-std::acos(d/R)); }
    return integrate([&](double t)
    {
        const double r = R*std::cos(t);
        return circleRectangleOverlap(c[0], c[1], r, lo[0], hi[0], lo[1], hi[1])*R*std::cos(t);
    }, ta, tb, br);
}

const double pi = M_PI;

std::string sci(double x) { char b[32]; std::snprintf(b, sizeof b, "%.2e", x); return b; }

} // namespace

// ---- Fluid grid -------------------------------------------------------------------------------

TEST(FluidGrid, NumberingIsBlockMeshsXFastest)
{
    const FluidGrid<3> g({0, 0, 0}, {0.1, 0.4, 0.02}, {5, 8, 2});
    EXPECT_EQ(g.nCells(), 80);
    EXPECT_DOUBLE_EQ(g.cellVolume(), 0.02*0.05*0.01);
    EXPECT_EQ(g.index({1, 0, 0}), 1);
    EXPECT_EQ(g.index({0, 1, 0}), 5);
    EXPECT_EQ(g.index({0, 0, 1}), 40);
    for (int c = 0; c < g.nCells(); ++c) EXPECT_EQ(g.index(g.ijk(c)), c);
    EXPECT_EQ(g.cellOf({0.031, 0.26, 0.015}), g.index({1, 5, 1}));
    EXPECT_EQ(g.cellOf({0.1, 0.4, 0.02}), g.nCells() - 1);   // hi belongs to the last cell
    EXPECT_EQ(g.cellOf({-1e-9, 0.2, 0.01}), -1);
    const auto x = g.centre(g.index({4, 7, 1}));
    EXPECT_NEAR(x[0], 0.09, 1e-15);
    EXPECT_NEAR(x[1], 0.375, 1e-15);
    EXPECT_NEAR(x[2], 0.015, 1e-15);

    const FluidGrid<2> p({0, 0}, {1, 1}, {4, 4}, {true, false}, 0.01);
    EXPECT_EQ(p.cellOf({-0.1, 0.5}), p.index({3, 2}));       // periodic x wraps
    EXPECT_DOUBLE_EQ(p.cellVolume(), 1.0/16*0.01);
}

TEST(FluidGrid, ChecksMeshCentresAndBadInput)
{
    const FluidGrid<2> g({0, 0}, {0.1, 0.4}, {20, 40}, {}, 0.001);
    std::vector<double> xyz;
    for (int c = 0; c < g.nCells(); ++c) { const auto x = g.centre(c); xyz.insert(xyz.end(), {x[0], x[1], 0.0005}); }
    EXPECT_NO_THROW(g.checkCellCentres(xyz.data(), g.nCells(), 3));
    xyz[3*417 + 1] += 1e-4;    // a graded or distorted mesh
    try { g.checkCellCentres(xyz.data(), g.nCells(), 3); FAIL(); }
    catch (const Error& e) { EXPECT_NE(std::string(e.what()).find("Cell 417"), std::string::npos) << e.what(); }
    EXPECT_THROW(g.checkCellCentres(xyz.data(), g.nCells() - 1, 3), Error);
    EXPECT_THROW(FluidGrid<2>({0, 0}, {0, 1}, {2, 2}), Error);
    EXPECT_THROW(FluidGrid<2>({0, 0}, {1, 1}, {0, 2}), Error);
    EXPECT_THROW(FluidGrid<2>({0, 0}, {1, 1}, {2, 2}, {}, 0.0), Error);
}

// ---- Circle and rectangle ---------------------------------------------------------------------

TEST(CircleRectangle, AnalyticCases)
{
    const double R = 0.47e-3, cx = 0.0123, cy = 0.0456, A = pi*R*R, big = 1.0;
    // Inside: pi R^2.
    EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx - 2*R, cx + 3*R, cy - 1.5*R, cy + R), A, 1e-14*A);
    // Centre on an edge: half; on a corner: a quarter.
    EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx, cx + big, cy - big, cy + big), A/2, 1e-14*A);
    EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx - big, cx, cy, cy + big), A/4, 1e-14*A);
    // Outside: nothing.
    EXPECT_EQ(circleRectangleOverlap(cx, cy, R, cx + R, cx + big, cy - big, cy + big), 0.0);
    // Circular segment beyond a line at distance d (eq. 2.46): R^2 acos(d/R) - d sqrt(R^2 - d^2).
    for (double d : {0.0, 0.1*R, 0.5*R, -0.3*R, 0.999*R})
    {
        const double seg = R*R*std::acos(d/R) - d*std::sqrt(R*R - d*d);
        EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx - big, cx + big, cy + d, cy + big), seg, 1e-14*A) << d;
        EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx - big, cx - d, cy - big, cy + big), seg, 1e-14*A) << d;
    }
    // Corner beyond (delta1, delta2) with delta1^2 + delta2^2 < R^2: eq. 2.45 as printed.
    for (auto [d1, d2] : {std::pair{0.2*R, 0.3*R}, std::pair{0.6*R, 0.1*R}, std::pair{0.0, 0.5*R}})
    {
        const double s1 = std::sqrt(1 - d1*d1/(R*R)), s2 = std::sqrt(1 - d2*d2/(R*R));
        const double eq245 = d1*d2 - 0.5*R*(d1*s1 + d2*s2 - R*(std::acos(d1/R) - std::asin(d2/R)));
        EXPECT_NEAR(circleRectangleOverlap(cx, cy, R, cx + d1, cx + big, cy + d2, cy + big), eq245, 1e-14*A);
    }
}

TEST(CircleRectangle, RandomPlacementsAgainstQuadrature)
{
    Random rng(7);
    double worst = 0;
    for (int t = 0; t < 400; ++t)
    {
        const double R = rng.uniform(0.2, 1.5);
        const double x0 = rng.uniform(-1, 1), y0 = rng.uniform(-1, 1);
        const double x1 = x0 + rng.uniform(0.05, 2.0), y1 = y0 + rng.uniform(0.05, 2.0);
        const double cx = rng.uniform(-1.5, 2.5), cy = rng.uniform(-1.5, 2.5);
        const double exact = circleRectangleOverlap(cx, cy, R, x0, x1, y0, y1);
        const double ref = circleRectangleReference(cx, cy, R, x0, x1, y0, y1);
        ASSERT_NEAR(exact, ref, 1e-13*R*R) << t;
        worst = std::max(worst, std::abs(exact - ref)/(R*R));
    }
    RecordProperty("worstErrorOverR2", sci(worst));
}

// Eq. 2.47 generalised: the overlaps with all cells of a grid add up to pi R^2, also for
// circles spanning 4 cells (R of the order of the cell) and many cells (R > cell).
TEST(CircleRectangle, CellOverlapsSumToCircleArea)
{
    const FluidGrid<2> g({0, 0}, {0.1, 0.4}, {20, 40});
    Random rng(11);
    VoidFractionField vf;
    int spanning4 = 0;
    for (int t = 0; t < 2000; ++t)
    {
        // Near a grid vertex (spans 4 cells), anywhere, and larger than a cell.
        const bool atVertex = t < 500;
        const double R = atVertex ? rng.uniform(0.3e-3, 3e-3)
                       : t < 1000 ? rng.uniform(0.3e-3, 4.9e-3) : rng.uniform(5e-3, 30e-3);
        double cx = rng.uniform(R, 0.1 - R), cy = rng.uniform(R, 0.4 - R);
        if (atVertex)
        {
            cx = (1 + static_cast<int>(rng.below(g.n[0] - 1)))*g.h[0] + rng.uniform(-0.5, 0.5)*R;
            cy = (1 + static_cast<int>(rng.below(g.n[1] - 1)))*g.h[1] + rng.uniform(-0.5, 0.5)*R;
        }
        const double A = pi*R*R;
        double sum = 0;
        int touched = 0;
        for (int c = 0; c < g.nCells(); ++c)
        {
            const auto ij = g.ijk(c);
            const double a = circleRectangleOverlap(cx, cy, R, g.lo[0] + ij[0]*g.h[0], g.lo[0] + (ij[0] + 1)*g.h[0],
                                                    g.lo[1] + ij[1]*g.h[1], g.lo[1] + (ij[1] + 1)*g.h[1]);
            ASSERT_GE(a, 0.0);
            touched += a > 0;
            sum += a;
        }
        if (atVertex) { ASSERT_EQ(touched, 4); }
        spanning4 += touched == 4;
        ASSERT_NEAR(sum, A, 1e-12*A) << t;

        // The grid kernel gives the same per-cell areas and weights summing to 1.
        computeVoidFraction<2>(g, {std::vector<double>{cx}, std::vector<double>{cy}}, {R}, vf);
        ASSERT_NEAR(std::accumulate(vf.solids.begin(), vf.solids.end(), 0.0), A, 1e-12*A);
        double wsum = 0;
        for (std::size_t k = vf.weights.start[0]; k < vf.weights.start[1]; ++k)
        {
            const auto ij = g.ijk(vf.weights.cell[k]);
            const double a = circleRectangleOverlap(cx, cy, R, g.lo[0] + ij[0]*g.h[0], g.lo[0] + (ij[0] + 1)*g.h[0],
                                                    g.lo[1] + ij[1]*g.h[1], g.lo[1] + (ij[1] + 1)*g.h[1]);
            ASSERT_NEAR(vf.solids[vf.weights.cell[k]], a, 1e-14*A);
            wsum += vf.weights.fraction[k];
        }
        ASSERT_NEAR(wsum, 1.0, 1e-12);
    }
    EXPECT_GE(spanning4, 500);
}

// ---- Sphere and box ---------------------------------------------------------------------------

TEST(SphereBox, AnalyticCases)
{
    const double R = 0.5e-3, V = 4.0/3.0*pi*R*R*R, big = 1.0;
    const std::array<double, 3> c{0.011, 0.022, 0.033};
    auto box = [&](std::array<double, 3> lo, std::array<double, 3> hi)
    {
        for (int d = 0; d < 3; ++d) { lo[d] += c[d]; hi[d] += c[d]; }
        return sphereBoxOverlap(c, R, lo, hi);
    };
    EXPECT_NEAR(box({-2*R, -1.1*R, -R}, {R, 3*R, 1.5*R}), V, 1e-14*V);          // inside
    EXPECT_NEAR(box({0, -big, -big}, {big, big, big}), V/2, 1e-14*V);             // half
    EXPECT_NEAR(box({-big, 0, 0}, {big, big, big}), V/4, 1e-14*V);                // quarter
    EXPECT_NEAR(box({0, 0, 0}, {big, big, big}), V/8, 1e-14*V);                   // eighth at a corner
    EXPECT_NEAR(box({-big, -big, -big}, {0, 0, 0}), V/8, 1e-14*V);
    EXPECT_EQ(box({R, -big, -big}, {big, big, big}), 0.0);
    // Spherical cap beyond a plane at distance d: pi (R - d)^2 (2R + d)/3.
    for (double d : {0.1*R, 0.5*R, -0.4*R, 0.99*R})
    {
        const double cap = pi*(R - d)*(R - d)*(2*R + d)/3;
        EXPECT_NEAR(box({-big, -big, d}, {big, big, big}), cap, 1e-14*V) << d;
        EXPECT_NEAR(box({d, -big, -big}, {big, big, big}), cap, 1e-14*V) << d;
    }
    // Half of a cap, cut through the centre: a slab [0, big] in x and z > d.
    EXPECT_NEAR(box({0, -big, 0.3*R}, {big, big, big}), pi*0.49*R*R*2.3*R/6, 1e-14*V);
    // The corner volume is symmetric in its three arguments.
    const double a = 0.21*R, b = 0.37*R, cc = 0.55*R;
    const double ref = sphereCornerVolume(a, b, cc, R);
    EXPECT_GT(ref, 0);
    for (double v : {sphereCornerVolume(b, a, cc, R), sphereCornerVolume(cc, a, b, R), sphereCornerVolume(a, cc, b, R)})
        EXPECT_NEAR(v, ref, 1e-14*V);
}

TEST(SphereBox, RandomPlacementsAgainstQuadrature)
{
    Random rng(5);
    double worst = 0;
    for (int t = 0; t < 300; ++t)
    {
        const double R = rng.uniform(0.2, 1.5);
        std::array<double, 3> lo{}, hi{}, c{};
        for (int d = 0; d < 3; ++d)
        {
            lo[d] = rng.uniform(-1, 1);
            hi[d] = lo[d] + rng.uniform(0.05, 2.0);
            c[d] = rng.uniform(-1.2, 2.2);
        }
        const double exact = sphereBoxOverlap(c, R, lo, hi), ref = sphereBoxReference(c, R, lo, hi);
        ASSERT_NEAR(exact, ref, 1e-13*R*R*R) << t;
        worst = std::max(worst, std::abs(exact - ref)/(R*R*R));
    }
    RecordProperty("worstErrorOverR3", sci(worst));
}

TEST(SphereBox, CellOverlapsSumToSphereVolume)
{
    const FluidGrid<3> g({0, 0, 0}, {0.02, 0.03, 0.02}, {8, 12, 5});
    Random rng(3);
    VoidFractionField vf;
    int spanning8 = 0;
    for (int t = 0; t < 600; ++t)
    {
        // Near a grid vertex (spans 8 cells), anywhere, and larger than a cell.
        const bool atVertex = t < 200;
        const double R = atVertex ? rng.uniform(0.3e-3, 1.5e-3)
                       : t < 400 ? rng.uniform(0.3e-3, 2.4e-3) : rng.uniform(2.5e-3, 6e-3);
        std::array<double, 3> c{};
        for (int d = 0; d < 3; ++d)
            c[d] = atVertex ? g.lo[d] + (1 + static_cast<int>(rng.below(g.n[d] - 1)))*g.h[d] + rng.uniform(-0.5, 0.5)*R
                            : rng.uniform(g.lo[d] + R, g.hi[d] - R);
        const double V = 4.0/3.0*pi*R*R*R;
        double sum = 0;
        int touched = 0;
        for (int cell = 0; cell < g.nCells(); ++cell)
        {
            const auto ijk = g.ijk(cell);
            std::array<double, 3> lo{}, hi{};
            for (int d = 0; d < 3; ++d) { lo[d] = g.lo[d] + ijk[d]*g.h[d]; hi[d] = g.lo[d] + (ijk[d] + 1)*g.h[d]; }
            const double v = sphereBoxOverlap(c, R, lo, hi);
            ASSERT_GE(v, 0.0);
            touched += v > 0;
            sum += v;
        }
        if (atVertex) { ASSERT_EQ(touched, 8); }
        spanning8 += touched == 8;
        ASSERT_NEAR(sum, V, 1e-12*V) << t;

        computeVoidFraction<3>(g, {std::vector<double>{c[0]}, std::vector<double>{c[1]}, std::vector<double>{c[2]}},
                               {R}, vf);
        ASSERT_NEAR(std::accumulate(vf.solids.begin(), vf.solids.end(), 0.0), V, 1e-12*V);
        double wsum = 0;
        for (std::size_t k = 0; k < vf.weights.cell.size(); ++k)
        {
            const auto ijk = g.ijk(vf.weights.cell[k]);
            std::array<double, 3> lo{}, hi{};
            for (int d = 0; d < 3; ++d) { lo[d] = g.lo[d] + ijk[d]*g.h[d]; hi[d] = g.lo[d] + (ijk[d] + 1)*g.h[d]; }
            ASSERT_NEAR(vf.solids[vf.weights.cell[k]], sphereBoxOverlap(c, R, lo, hi), 1e-14*V);
            wsum += vf.weights.fraction[k];
        }
        ASSERT_NEAR(wsum, 1.0, 1e-12);
    }
    EXPECT_GE(spanning8, 200);
}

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
