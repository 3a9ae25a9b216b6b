// The softSphere contact law's coefficients: damping ratio from e, stiffness from overlap, contact time.
#include "dpm/models/softSphere/contactLaw.hpp"
#include "dpm/core/error.hpp"

#include <cmath>

namespace dpm {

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

ContactLaw::ContactLaw(double k, const CollisionCoefficients& c, double tangentialStiffnessRatio)
:
    kn(k), zeta(dampingRatio(c.e)), mu(c.mu)
{
    // the repulsive part of the contact, omega_d t: the force turns attractive (and the
    // Coulomb limit zero) once tan(omega_d t) = -2 zeta sqrt(1 - zeta^2)/(1 - 2 zeta^2)
    const double repulsive = M_PI - std::atan2(2.0*zeta*std::sqrt(1.0 - zeta*zeta), 1.0 - 2.0*zeta*zeta);
    const double turn = std::acos(-c.beta0)/repulsive;
    ktOverKn = tangentialStiffnessRatio > 0 ? tangentialStiffnessRatio : 2.0/7.0*(1.0 - zeta*zeta)*turn*turn;
}

double ContactLaw::dampingCoefficient(double mEff) const { return 2.0*zeta*std::sqrt(mEff*kn); }

double ContactLaw::contactTime(double mEff) const
{
    return M_PI/(std::sqrt(kn/mEff)*std::sqrt(1.0 - zeta*zeta));
}

} // namespace dpm
