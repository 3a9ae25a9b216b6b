// The softSphere contact laws' coefficients: damping from e (linear: closed form; Hertz: solved once), contact times.
#include "dpm/models/softSphere/contactLaw.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace dpm {

NormalLaw normalLawByName(const std::string& name)
{
    if (name == "linear") return NormalLaw::linear;
    if (name == "hertz") return NormalLaw::hertz;
    throw Error("softSphereCoeffs: unknown normalLaw " + name + "; valid: linear, hertz");
}

double dampingRatio(double e)
{
    if (!(e > 0.0 && e <= 1.0))
        throw Error("softSphere needs a normal restitution e in (0, 1] (got " + std::to_string(e)
                    + "): e = 0 is a critically damped contact that never ends");
    const double l = std::log(e);
    return -l/std::sqrt(M_PI*M_PI + l*l);
}

double stiffnessForOverlap(double m, double d, double v, double maxOverlap)
{
    const double delta = maxOverlap*d;
    return 0.5*m*(v/delta)*(v/delta);
}

namespace {

//- The kt/kn of the linear law that turns a sticking contact's tangential velocity by -beta0.
double linearTangentialRatio(double zeta, double beta0)
{
    // the repulsive part of the contact, omega_d t: the force turns attractive (and the
    // Coulomb limit zero) once tan(omega_d t) = -2 zeta sqrt(1 - zeta^2)/(1 - 2 zeta^2)
    const double repulsive = M_PI - std::atan2(2.0*zeta*std::sqrt(1.0 - zeta*zeta), 1.0 - 2.0*zeta*zeta);
    const double turn = std::acos(-beta0)/repulsive;
    return 2.0/7.0*(1.0 - zeta*zeta)*turn*turn;
}

//- The dimensionless Hertz contact x'' = -x^(3/2) - alpha x^(1/4) x' from x = 0, x' = 1
//  (x in units of (m v^2/kh)^(2/5), time in (m/(kh sqrt v))^(2/5)), by RK4 until x
//  returns to 0: the restitution -x' and the duration there.
struct HertzImpact { double e = 0, tau = 0; };

HertzImpact hertzImpact(double alpha)
{
    auto acc = [alpha](double x, double u)
    {
        const double y = std::max(x, 0.0);
        return -y*std::sqrt(y) - alpha*std::sqrt(std::sqrt(y))*u;
    };
    const double h = 2e-4;
    double x = 0, u = 1, t = 0;
    for (long k = 0; k < 50000000L; ++k)
    {
        const double k1x = u, k1u = acc(x, u);
        const double k2x = u + 0.5*h*k1u, k2u = acc(x + 0.5*h*k1x, u + 0.5*h*k1u);
        const double k3x = u + 0.5*h*k2u, k3u = acc(x + 0.5*h*k2x, u + 0.5*h*k2u);
        const double k4x = u + h*k3u, k4u = acc(x + h*k3x, u + h*k3u);
        const double x1 = x + h/6*(k1x + 2*k2x + 2*k3x + k4x), u1 = u + h/6*(k1u + 2*k2u + 2*k3u + k4u);
        if (t > 0 && x1 <= 0)
        {
            const double f = x/(x - x1);          // the crossing, linearly between the steps
            return {-(u + f*(u1 - u)), t + f*h};
        }
        x = x1; u = u1; t += h;
    }
    return {0, t};                              // never ended: a contact that sticks
}

//- alpha for restitution e by bisection (e falls as alpha grows).
double hertzDamping(double e)
{
    if (e >= 1.0) return 0.0;
    double lo = 0, hi = 1;
    while (hertzImpact(hi).e > e)
    {
        hi *= 2;
        if (hi > 1e3) throw Error("softSphere normalLaw hertz: e = " + std::to_string(e) + " is below what its damping reaches");
    }
    for (int k = 0; k < 45; ++k)
    {
        const double mid = 0.5*(lo + hi);
        (hertzImpact(mid).e > e ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}

} // namespace

ContactLaw::ContactLaw(double k, const CollisionCoefficients& c, double tangentialStiffnessRatio)
:
    law(NormalLaw::linear), kn(k), zeta(dampingRatio(c.e)), mu(c.mu)
{
    ktOverKn = tangentialStiffnessRatio > 0 ? tangentialStiffnessRatio : linearTangentialRatio(zeta, c.beta0);
}

ContactLaw ContactLaw::hertz(double youngsModulus, double poissonRatio, const CollisionCoefficients& c,
                             double tangentialStiffnessRatio)
{
    if (!(youngsModulus > 0 && poissonRatio >= 0 && poissonRatio < 0.5))
        throw Error("softSphere normalLaw hertz needs youngsModulus > 0 and poissonRatio in [0, 0.5) in softSphereCoeffs");
    dampingRatio(c.e);                          // the same range check as the linear law's
    ContactLaw l;
    l.law = NormalLaw::hertz;
    l.mu = c.mu;
    l.eStar = youngsModulus/(2.0*(1.0 - poissonRatio*poissonRatio));
    l.alpha = hertzDamping(c.e);
    l.tau = hertzImpact(l.alpha).tau;
    l.ktOverKn = tangentialStiffnessRatio > 0 ? tangentialStiffnessRatio
                                              : 2.0*(1.0 - poissonRatio)/(2.0 - poissonRatio);
    return l;
}

double ContactLaw::contactTime(double mEff, double rEff, double v) const
{
    if (law == NormalLaw::linear) return M_PI/(std::sqrt(kn/mEff)*std::sqrt(1.0 - zeta*zeta));
    const double kh = 4.0/3.0*eStar*std::sqrt(rEff);
    return tau*std::pow(mEff/(kh*std::sqrt(v)), 0.4);
}

double ContactLaw::elasticMaxOverlap(double mEff, double rEff, double v) const
{
    if (law == NormalLaw::linear) return v*std::sqrt(mEff/kn);
    const double kh = 4.0/3.0*eStar*std::sqrt(rEff);
    return std::pow(1.25*mEff*v*v/kh, 0.4);
}

} // namespace dpm
