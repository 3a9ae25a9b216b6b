// Pieces shared by the drag laws: particle Reynolds number, Schiller-Naumann Cd, Ergun, voidage-function form.
#pragma once
#include "dpm/core/geometry.hpp"
#include "dpm/drag/dragLaw.hpp"

#include <cmath>
#include <string>

namespace dpm {

//- Particle Reynolds number of eq. 2.38, based on the superficial slip eps |u - v|:
//  Re_p = eps rho_g |u - v| d_p / mu_g.
inline double particleReynolds(const DragState& s)
{
    return s.voidFraction*s.gasDensity*s.slip*s.diameter/s.gasViscosity;
}

//- Cd Re of the Schiller-Naumann drag coefficient, eq. 2.37:
//  Cd = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above. Cd Re is finite at
//  Re = 0 (24: Stokes), so laws written with it need no special case at zero slip.
//  Cd itself jumps by 0.4 % at Re = 1000 (0.4383 below, 0.44 above), as in the thesis.
inline double schillerNaumannCdRe(double Re)
{
    return Re < 1000.0 ? 24.0*(1.0 + 0.15*std::pow(Re, 0.687)) : 0.44*Re;
}

//- Schiller-Naumann Cd of eq. 2.37 (infinite at Re = 0).
inline double schillerNaumannCd(double Re) { return schillerNaumannCdRe(Re)/Re; }

//- Drag coefficient F/v of one isolated sphere with Schiller-Naumann Cd:
//  F = Cd (pi/8) d^2 rho |w| w = (3 pi mu d) (Cd Re/24) w with Re = rho |w| d/mu.
inline double isolatedSphereForceCoefficient(double slip, double d, double rhoG, double muG)
{
    return 3.0*M_PI*muG*d*schillerNaumannCdRe(rhoG*slip*d/muG)/24.0;
}

//- Ergun (eq. 2.35) divided by (1 - eps):
//  beta/(1-eps) = 150 (1-eps) mu/(eps d^2) + 1.75 rho |u - v|/d.
inline double ergunBetaOverSolidsFraction(const DragState& s)
{
    const double d = s.diameter, eps = s.voidFraction;
    return 150.0*(1.0 - eps)*s.gasViscosity/(eps*d*d) + 1.75*s.gasDensity*s.slip/d;
}

//- The Wen-Yu family of eqs. 2.36, 4.2 and 6.4 divided by (1 - eps):
//      beta = 3/4 Cd(Re_p) eps (1-eps) rho |u - v| / d * g(eps)
//  so beta/(1-eps) = 3/4 (Cd Re_p) mu/d^2 g(eps). g is the voidage factor: eps^-n for
//  Wen-Yu (eq. 6.4), eps^(2 - alpha) for eq. 4.2, and eps^2 f(eps) for a Table 4.1
//  voidage function f of the total fluid force (see dragLaw.hpp for the factor eps).
inline double voidageFunctionBetaOverSolidsFraction(const DragState& s, double g)
{
    const double d = s.diameter;
    return 0.75*schillerNaumannCdRe(particleReynolds(s))*s.gasViscosity/(d*d)*g;
}

//- dpm::Error naming `law` unless eps in (0, 1], slip >= 0 and d, rho_g, mu_g > 0
//  (all finite).
void checkDragState(const DragState& s, const std::string& law);

} // namespace dpm
