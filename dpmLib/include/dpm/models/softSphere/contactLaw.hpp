// The softSphere contact laws: linear or Hertz spring with damping from e, Cundall-Strack tangential spring.
#pragma once
#include "dpm/core/settings.hpp"

#include <cmath>
#include <string>

namespace dpm {

//- The normal spring of a contact, chosen by softSphereCoeffs' `normalLaw`.
enum class NormalLaw { linear, hertz };

//- The law of that name; an unknown name is a dpm::Error listing the valid ones.
NormalLaw normalLawByName(const std::string& name);

//- A contact of effective mass m (m_i m_j/(m_i + m_j); a wall: m_i) and effective radius
//  R (R_i R_j/(R_i + R_j); a wall: R_i), overlap delta and normal approach speed v_n:
//  linear:  F_n = kn delta - gamma_n v_n,   gamma_n = 2 zeta sqrt(m kn),
//           zeta = -ln e / sqrt(pi^2 + ln^2 e), contact time pi/(omega_0 sqrt(1 - zeta^2));
//  hertz:   F_n = kh delta^(3/2) - alpha sqrt(m kh) delta^(1/4) v_n,  kh = 4/3 E* sqrt(R),
//           E* = E/(2 (1 - nu^2)) (particles and walls of the same material; Tsuji et al.
//           1992's damping form, whose restitution depends on alpha alone: alpha(e) is solved
//           once from the dimensionless contact x'' = -x^(3/2) - alpha x^(1/4) x').
//  Both end a binary impact with exactly the normal restitution e (the force is not clipped
//  at zero: the slight attraction at the end of a damped contact is part of that relation).
//  The tangential spring kt xi (Cundall-Strack, xi the elastic tangential displacement,
//  Coulomb limit mu F_n) has kt = ktOverKn times the normal stiffness dF_n/d delta: linear
//  kt/kn = 2/7 (1 - zeta^2) (arccos(-beta0)/phi)^2, phi = pi - atan2(2 zeta sqrt(1 - zeta^2),
//  1 - 2 zeta^2) the repulsive part of the contact in units of 1/omega_d (a sticking contact
//  of solid spheres then turns its tangential velocity by -beta0, eq. 2.19); hertz: Mindlin's
//  2 (1 - nu)/(2 - nu) (kt = 8 G* sqrt(R delta)), its displacement rescaled as kt changes so
//  that the spring's energy is kept (springScale). MINCO has no counterpart: a soft contact is
//  smooth at low speeds.
struct ContactLaw
{
    NormalLaw law = NormalLaw::linear;
    double kn = 0;                  // linear: N/m
    double eStar = 0, alpha = 0;    // hertz: E* (Pa) and the damping factor of e
    double tau = 0;                 // hertz: contact time in units of (m/(kh sqrt v))^(2/5)
    double zeta = 0, ktOverKn = 0, mu = 0;

    //- The normal force on the approaching side, its damping coefficient (dissipation
    //  damping v_n^2 per unit time) and the normal stiffness dF_n/d delta.
    struct Normal { double force = 0, damping = 0, stiffness = 0; };

    ContactLaw() = default;
    //- Linear, normal stiffness kn.
    ContactLaw(double kn, const CollisionCoefficients& c, double tangentialStiffnessRatio);
    //- Hertz, Young's modulus E and Poisson ratio nu.
    static ContactLaw hertz(double youngsModulus, double poissonRatio, const CollisionCoefficients& c,
                            double tangentialStiffnessRatio);

    Normal normal(double delta, double vn, double mEff, double rEff) const
    {
        if (law == NormalLaw::linear)
        {
            const double gamma = 2.0*zeta*std::sqrt(mEff*kn);
            return {kn*delta - gamma*vn, gamma, kn};
        }
        const double kh = 4.0/3.0*eStar*std::sqrt(rEff), root = std::sqrt(delta);
        const double c = alpha*std::sqrt(mEff*kh*root);
        return {kh*delta*root - c*vn, c, 1.5*kh*root};
    }
    //- What the tangential spring holds is g xi (xi its displacement), g = 1 (linear) or
    //  sqrt(kt) (hertz): the Hertz spring's energy q^2/2 then stays when kt follows the
    //  overlap, and its force -sqrt(kt) q grows with the normal load as sqrt(kt).
    double springScale(double kt) const { return law == NormalLaw::linear ? 1.0 : std::sqrt(kt); }
    //- The tangential spring's energy from what it holds (springScale).
    double springEnergy(double kt, double q2) const { return law == NormalLaw::linear ? 0.5*kt*q2 : 0.5*q2; }
    //- The energy of the normal spring at overlap delta.
    double elasticEnergy(double delta, double rEff) const
    {
        if (law == NormalLaw::linear) return 0.5*kn*delta*delta;
        return 0.4*4.0/3.0*eStar*std::sqrt(rEff)*delta*delta*std::sqrt(delta);
    }
    //- The duration of a head-on impact at normal speed v (linear: any v).
    double contactTime(double mEff, double rEff, double v) const;
    //- The largest overlap of an elastic head-on impact at normal speed v.
    double elasticMaxOverlap(double mEff, double rEff, double v) const;
};

//- zeta of a linear spring-dashpot with normal restitution e in (0, 1].
double dampingRatio(double e);

//- kn giving a head-on elastic impact of two particles of mass m and diameter d at
//  normal speed v a maximum overlap of maxOverlap d: kn = (m/2) (v/(maxOverlap d))^2.
double stiffnessForOverlap(double m, double d, double v, double maxOverlap);

} // namespace dpm
