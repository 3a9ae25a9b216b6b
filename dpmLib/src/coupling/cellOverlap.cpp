// Exact circle-rectangle and sphere-box overlaps: the primitives and their differences over cell corners.
#include "dpm/coupling/voidFraction.hpp"
#include "overlapPrimitives.hpp"

#include <cmath>

namespace dpm {

using namespace overlap;

double circlePrimitive(double x, double y, double R)
{
    x = clampR(x, R);
    y = clampR(y, R);
    const double sign = signOf(x)*signOf(y), ax = std::abs(x), ay = std::abs(y);
    const bool xOut = ax >= R, yOut = ay >= R;
    if (xOut && yOut) return sign*0.25*M_PI*R*R;
    if (yOut) return sign*halfChordIntegral(ax, R);
    if (xOut) return sign*halfChordIntegral(ay, R);
    return sign*circlePrimitive0(ax, ay, halfChordIntegral(ax, R), halfChordIntegral(ay, R), R);
}

double circleRectangleOverlap(double cx, double cy, double R, double x0, double x1, double y0, double y1)
{
    const double a0 = x0 - cx, a1 = x1 - cx, b0 = y0 - cy, b1 = y1 - cy;
    const double A = (circlePrimitive(a1, b1, R) - circlePrimitive(a0, b1, R))
                   - (circlePrimitive(a1, b0, R) - circlePrimitive(a0, b0, R));
    return A > 0 ? A : 0.0;     // a sliver of round-off below zero is no overlap
}

double sphereCornerVolume(double a, double b, double c, double R)
{
    const double R2 = R*R;
    if (a*a + b*b + c*c >= R2) return 0.0;
    if (a == 0.0 && b == 0.0) return quarterCap(c, R);
    if (a == 0.0 && c == 0.0) return quarterCap(b, R);
    if (b == 0.0 && c == 0.0) return quarterCap(a, R);
    // Integrate over the direction whose argument is zero, if any (F(0) = 0).
    if (a == 0.0) std::swap(a, c);
    else if (b == 0.0) std::swap(b, c);
    const CornerAntiderivative F{R, R2, R2*R, a, b};
    const double zm = std::sqrt(R2 - a*a - b*b);
    const double upper = (a > 0 && b > 0) ? F.upper(zm) : F(zm, b, a);   // at z_m: sa = b, sb = a
    if (c == 0.0) return upper;
    return upper - F(c, std::sqrt(R2 - a*a - c*c), std::sqrt(R2 - b*b - c*c));
}

double spherePrimitive(double x, double y, double z, double R)
{
    x = clampR(x, R);
    y = clampR(y, R);
    z = clampR(z, R);
    return signOf(x)*signOf(y)*signOf(z)*spherePrimitive0(std::abs(x), std::abs(y), std::abs(z), R);
}

double sphereBoxOverlap(const std::array<double, 3>& c, double R,
                        const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
    // Nested differences (z, then y, then x): a box beyond the ball in any direction has
    // two equal clamped coordinates there and gets exactly zero.
    const double x0 = lo[0] - c[0], x1 = hi[0] - c[0], y0 = lo[1] - c[1], y1 = hi[1] - c[1];
    const double z0 = lo[2] - c[2], z1 = hi[2] - c[2];
    auto dz = [&](double x, double y) { return spherePrimitive(x, y, z1, R) - spherePrimitive(x, y, z0, R); };
    const double v = (dz(x1, y1) - dz(x1, y0)) - (dz(x0, y1) - dz(x0, y0));
    return v > 0 ? v : 0.0;
}

} // namespace dpm
