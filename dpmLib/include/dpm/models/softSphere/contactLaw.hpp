// The softSphere contact law: linear spring-dashpot with damping from e, tangential spring from beta0.
#pragma once
#include "dpm/core/settings.hpp"

namespace dpm {

//- A linear spring-dashpot contact of effective mass m (m_i m_j/(m_i + m_j); a wall: m_i):
//      F_n = kn delta - gamma_n v_n,   gamma_n = 2 zeta sqrt(m kn),
//  with zeta = -ln e / sqrt(pi^2 + ln^2 e), so that a binary impact ends with exactly
//  the normal restitution e (the force is not clipped at zero: the small attraction at the
//  end of a damped linear contact is part of that relation) after the contact time
//  tc = pi / (omega_0 sqrt(1 - zeta^2)), omega_0 = sqrt(kn/m). The tangential spring
//  kt xi (Cundall-Strack, xi the elastic tangential displacement, Coulomb limit mu F_n)
//  has kt/kn = 2/7 (1 - zeta^2) (arccos(-beta0)/phi)^2, phi = pi - atan2(2 zeta
//  sqrt(1 - zeta^2), 1 - 2 zeta^2) the repulsive part of the contact in units of 1/omega_d
//  (after it the force is attractive and the Coulomb limit zero): a sticking contact of
//  solid spheres (tangential mass 2/7 m) then turns its tangential velocity by -beta0,
//  the beta0 of eq. 2.19 (undamped tangential spring). MINCO has no counterpart: the soft
//  contact itself is smooth at low speeds.
struct ContactLaw
{
    double kn = 0, zeta = 0, ktOverKn = 0, mu = 0;

    ContactLaw() = default;
    ContactLaw(double kn, const CollisionCoefficients& c, double tangentialStiffnessRatio);
    double dampingCoefficient(double mEff) const;
    double contactTime(double mEff) const;
    double kt() const { return ktOverKn*kn; }
};

//- zeta of a linear spring-dashpot with normal restitution e in (0, 1].
double dampingRatio(double e);

//- kn giving a head-on elastic impact of two particles of mass m and diameter d at
//  normal speed v a maximum overlap of maxOverlap d: kn = (m/2) (v/(maxOverlap d))^2.
double stiffnessForOverlap(double m, double d, double v, double maxOverlap);

} // namespace dpm
