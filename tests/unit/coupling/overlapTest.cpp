// Exact particle-cell overlaps (circle-rectangle, sphere-box) against quadrature, and the fluid grid.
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
