// Binary hard-sphere collision model, eqs. 2.1-2.30: impulse, sticking/sliding, dissipation.
#pragma once
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dpm {

template<int D> using Vec = Eigen::Matrix<double, D, 1>;
template<int D> using AngVec = Eigen::Matrix<double, rotationComponents<D>, 1>;

//- Velocities and inertia of one collision partner. A wall is a body with
//  invMass = invInertia = 0 and zero velocity (infinite mass, section 2.1).
template<int D>
struct Body
{
    Vec<D> v = Vec<D>::Zero();
    AngVec<D> omega = AngVec<D>::Zero();
    double invMass = 0.0;
    double invInertia = 0.0;
    double radius = 0.0;
};

enum class ContactType { smooth, sticking, sliding };

//- Result of one collision: impulse on a (b gets -J) and the energy dissipated
//  in its normal (2.27) and tangential (2.28, 2.29) parts.
template<int D>
struct CollisionOutcome
{
    Vec<D> J = Vec<D>::Zero();
    double dissipatedNormal = 0.0;
    double dissipatedTangential = 0.0;
    ContactType type = ContactType::smooth;
};

//- Cross products that reduce to scalars/perpendiculars for disks in the x-y plane.
template<int D> AngVec<D> crossNJ(const Vec<D>& n, const Vec<D>& J);
template<int D> Vec<D> crossWN(const AngVec<D>& w, const Vec<D>& n);

template<> inline AngVec<2> crossNJ<2>(const Vec<2>& n, const Vec<2>& J)
{ return AngVec<2>(n[0]*J[1] - n[1]*J[0]); }
template<> inline AngVec<3> crossNJ<3>(const Vec<3>& n, const Vec<3>& J) { return n.cross(J); }
template<> inline Vec<2> crossWN<2>(const AngVec<2>& w, const Vec<2>& n)
{ return Vec<2>(-w[0]*n[1], w[0]*n[0]); }
template<> inline Vec<3> crossWN<3>(const AngVec<3>& w, const Vec<3>& n) { return w.cross(n); }

//- Relative velocity of the contact point, eq. 2.12 (rotation only when Rough).
template<int D, bool Rough>
Vec<D> contactVelocity(const Body<D>& a, const Body<D>& b, const Vec<D>& n)
{
    Vec<D> vab = a.v - b.v;
    if constexpr (Rough) vab -= crossWN<D>(a.radius*a.omega + b.radius*b.omega, n);
    return vab;
}

//- Impulse J of eqs. 2.20-2.25 for unit normal n pointing from b to a (eq. 2.1).
//  Smooth particles (Rough = false) get the normal impulse only.
template<int D, bool Rough>
CollisionOutcome<D> collisionImpulse(const Body<D>& a, const Body<D>& b, const Vec<D>& n,
                                     const CollisionCoefficients& c, double minco)
{
    CollisionOutcome<D> out;
    const Vec<D> vab0 = contactVelocity<D, Rough>(a, b, n);
    const double vn0 = vab0.dot(n);
    const double e = (-vn0 < minco) ? 1.0 : c.e;           // MINCO (section 2.1)
    const double B2 = a.invMass + b.invMass;               // eq. 2.16
    const double Jn = -(1.0 + e)*vn0/B2;                   // eq. 2.20
    out.J = Jn*n;
    out.dissipatedNormal = 0.5*vn0*vn0/B2*(1.0 - e*e);      // eq. 2.27
    if constexpr (Rough)
    {
        // eq. 2.15 written for any inertia: 7/2 B2 for solid spheres (I = 2/5 m R^2)
        const double B1 = B2 + a.radius*a.radius*a.invInertia + b.radius*b.radius*b.invInertia;
        const Vec<D> vt = vab0 - vn0*n;
        const double vt0 = vt.norm();
        if (vt0 == 0.0 || Jn <= 0.0) return out;
        const Vec<D> t = vt/vt0;                           // eq. 2.13
        double Jt;
        if (c.mu < (1.0 + c.beta0)*vt0/(Jn*B1))            // eq. 2.21: sliding
        {
            Jt = -c.mu*Jn;                                 // eq. 2.24
            // eq. 2.29 as printed has an overall minus sign; with Jn > 0 (eq. 2.20)
            // the energy lost, -Jt (vt0 + vt1)/2 with vt1 = vt0 + B1 Jt, is:
            out.dissipatedTangential = c.mu*Jn*(vt0 - 0.5*c.mu*B1*Jn);
            out.type = ContactType::sliding;
        }
        else                                               // eq. 2.22: sticking
        {
            Jt = -(1.0 + c.beta0)*vt0/B1;                  // eq. 2.23
            out.dissipatedTangential = 0.5*vt0*vt0/B1*(1.0 - c.beta0*c.beta0); // eq. 2.28
            out.type = ContactType::sticking;
        }
        out.J += Jt*t;                                     // eq. 2.25
    }
    return out;
}

//- Apply impulse J to a and -J to b, eqs. 2.2-2.5.
template<int D, bool Rough>
void applyImpulse(Body<D>& a, Body<D>& b, const Vec<D>& n, const Vec<D>& J)
{
    a.v += a.invMass*J;
    b.v -= b.invMass*J;
    if constexpr (Rough)
    {
        const AngVec<D> nJ = crossNJ<D>(n, J);
        a.omega -= a.radius*a.invInertia*nJ;
        b.omega -= b.radius*b.invInertia*nJ;
    }
}

//- Collide a with b (or a wall body): updates both, returns the outcome.
template<int D, bool Rough>
CollisionOutcome<D> collide(Body<D>& a, Body<D>& b, const Vec<D>& n,
                            const CollisionCoefficients& c, double minco)
{
    const CollisionOutcome<D> out = collisionImpulse<D, Rough>(a, b, n, c, minco);
    applyImpulse<D, Rough>(a, b, n, out.J);
    return out;
}

//- Check collision coefficients against the ranges of eqs. 2.17-2.19.
void checkCoefficients(const CollisionCoefficients& c, const std::string& where);

} // namespace dpm
