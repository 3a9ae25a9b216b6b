// Free-flight primitives: pair and wall collision times, neighbour-skin exit time.
#pragma once
#include <cmath>
#include <limits>

namespace dpm {

constexpr double never = std::numeric_limits<double>::infinity();

//- Relative overlap (1 - r^2/sigma^2) tolerated as round-off at contact.
constexpr double contactTolerance = 1e-9;

//- Time until two spheres with relative position r.r = rr, r.v = rv, v.v = vv
//  touch (eq. 2.31, in the cancellation-free form c / (-b + sqrt(b^2 - v^2 c))).
//  Returns `never` if they separate or miss, or if t >= c/(-2b), a lower bound
//  of the root, already exceeds `horizon` (rejects distant pairs without a square
//  root; a time beyond the horizon may still be returned otherwise). A pair already at contact within round-off and approaching gives 0.
//  A deeper overlap is reported through `overlapped`.
inline double pairCollisionTime(double rr, double rv, double vv, double sigma2,
                                double horizon, bool& overlapped)
{
    const double c = rr - sigma2;
    if (c < -contactTolerance*sigma2) overlapped = true;
    if (rv >= 0.0) return never;
    if (c <= 0.0) return 0.0;
    if (c > -2.0*rv*horizon) return never;
    const double disc = rv*rv - vv*c;
    if (disc < 0.0) return never;
    return c/(-rv + std::sqrt(disc));
}

//- Time until a particle at signed surface distance `gap` from a wall reaches it
//  while moving with normal speed `approach` (> 0 towards the wall), eq. 2.32.
inline double wallCollisionTime(double gap, double approach)
{
    if (approach <= 0.0) return never;
    return gap > 0.0 ? gap/approach : 0.0;
}

//- Time at which |d + v t| grows through `limit` (the later root: a lazily moved
//  particle may start outside and pass through the sphere before leaving it).
inline double exitTime(double dd, double dv, double vv, double limit2)
{
    if (vv == 0.0) return never;
    const double disc = dv*dv - vv*(dd - limit2);
    if (disc < 0.0) return 0.0;
    return (-dv + std::sqrt(disc))/vv;
}

} // namespace dpm
