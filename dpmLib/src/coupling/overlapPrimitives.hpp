// Pieces of the exact circle-rectangle and sphere-box overlap primitives (private to coupling/).
#pragma once
#include <cmath>

namespace dpm {
namespace overlap {

inline double clampR(double x, double R) { return x < -R ? -R : (x > R ? R : x); }

// Half-chord integral g(t) = int_0^t sqrt(R^2 - s^2) ds = (t sqrt(R^2-t^2) + R^2 asin(t/R))/2,
// odd in t; asin(t/R) is taken as atan2(t, sqrt((R-t)(R+t))), exact at t = +-R.
// g(t) is the primitive at (t, R): the area of the disk inside [0, t] x [0, R].
inline double halfChordIntegral(double t, double R)
{
    const double h = std::sqrt((R - t)*(R + t));
    return 0.5*(t*h + R*R*std::atan2(t, h));
}

// Area of the disk |X| <= R inside [0, x] x [0, y] for 0 <= x, y <= R, given gx = g(x) and
// gy = g(y): x y when the corner (x, y) is inside the disk, else g(x) + g(y) - pi R^2/4
// (the quarter disk less the two parts beyond x and beyond y; eq. 2.45 rearranged).
inline double circlePrimitive0(double x, double y, double gx, double gy, double R)
{
    if (x*x + y*y <= R*R) return x*y;
    return gx + gy - 0.25*M_PI*R*R;
}

// Antiderivative over z of the disk-corner area (eq. 2.45 for the slice of radius
// r = sqrt(R^2 - z^2) cut by X > a, Y > b):
//   A(z) = a b - a sa/2 - b sb/2 + r^2 (pi/2 - asin(a/r) - asin(b/r))/2,
//   sa = sqrt(R^2 - a^2 - z^2), sb = sqrt(R^2 - b^2 - z^2).
// Term by term (v = R^2 z - z^3/3 is the antiderivative of r^2):
//   int sa dz = (z sa + (R^2-a^2) asin(z/sqrt(R^2-a^2)))/2,
//   int r^2 asin(a/r) dz = v asin(a/r) - int v d(asin(a/r)), by parts, where
//   v d(asin(a/r))/dz = a z^2 (R^2 - z^2/3)/(r^2 sa) splits into
//   a z^2/(3 sa) + (2/3) a R^2 (-1/sa + R^2/(r^2 sa)), and
//   int dz/(r^2 sa) = atan(a z/(R sa))/(R a).
// Collected, F(z) = a b z + pi v/4 + G(a, sa) + G(b, sb) with
//   G(a, s) = -a z s/3 - a (3R^2 - a^2) asin(z/sqrt(R^2-a^2))/6 - v asin(a/r)/2 + R^3 atan(a z/(R s))/3.
// Every arcsine is written as atan2 of its opposite and adjacent sides, which stays exact at
// the end points (s = 0, r = 0). Checked against 30-digit quadrature while deriving it.
struct CornerAntiderivative
{
    double R, R2, R3, a, b;

    double G(double t, double z, double s, double v) const
    {
        if (t == 0.0) return 0.0;
        return -t*z*s/3.0 - t*(3.0*R2 - t*t)/6.0*std::atan2(z, s) - 0.5*v*std::atan2(t, s)
               + R3/3.0*std::atan2(t*z, R*s);
    }
    double operator()(double z, double sa, double sb) const
    {
        const double v = z*(R2 - z*z/3.0);
        return a*b*z + 0.25*M_PI*v + G(a, z, sa, v) + G(b, z, sb, v);
    }
    // F(z_m) for a, b > 0: there sa = b, sb = a and asin(a/r) + asin(b/r) = pi/2, so the
    // v terms cancel: a b z/3 - (a (3R^2-a^2) atan2(z, b) + b (3R^2-b^2) atan2(z, a))/6
    // + R^3 (atan2(a z, R b) + atan2(b z, R a))/3.
    double upper(double z) const
    {
        return a*b*z/3.0 - (a*(3.0*R2 - a*a)*std::atan2(z, b) + b*(3.0*R2 - b*b)*std::atan2(z, a))/6.0
               + R3/3.0*(std::atan2(a*z, R*b) + std::atan2(b*z, R*a));
    }
};

inline double quarterCap(double t, double R) { return M_PI*(R - t)*(R - t)*(2.0*R + t)/12.0; }

inline double spherePrimitive0(double x, double y, double z, double R)
{
    return M_PI*R*R*R/6.0
         - sphereCornerVolume(x, 0, 0, R) - sphereCornerVolume(0, y, 0, R) - sphereCornerVolume(0, 0, z, R)
         + sphereCornerVolume(x, y, 0, R) + sphereCornerVolume(x, 0, z, R) + sphereCornerVolume(0, y, z, R)
         - sphereCornerVolume(x, y, z, R);
}

inline double signOf(double x) { return x < 0 ? -1.0 : 1.0; }

} // namespace overlap
} // namespace dpm
