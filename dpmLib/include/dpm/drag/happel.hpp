// Happel's cell-model drag (Table 4.1).
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Table 4.1 (Happel 1958, cell model), with phi = 1 - eps:
//      f(eps) = (3 + 2 phi^(5/3)) / (3 - 4.5 phi^(1/3) + 4.5 phi^(5/3) - 3 phi^2)
//  as the voidage function of the total force, F = Cd (pi/8) d^2 rho eps^2 |u-v| (u-v) f,
//  so by eq. 4.2:  beta = 3/4 Cd(Re_p) eps (1-eps)/d rho |u-v| eps^2 f(eps),
//  Schiller-Naumann Cd, Re_p = eps rho |u-v| d/mu.
//  Happel, J. (1958) Viscous flow in multiparticle systems: slow motion of fluids
//  relative to beds of spherical particles, AIChE J. 4, 197-201 (his gamma = phi^(1/3)).
//  Happel derived f for creeping flow; the thesis multiplies it by the Schiller-Naumann
//  Cd at every Re, and so does this class. No coefficients. Continuous in eps (f -> inf
//  as eps -> 0); Cd's 0.4 % jump at Re_p = 1000 is the only discontinuity.
//  f(1) = 1: Schiller-Naumann sphere as eps -> 1.
class HappelDrag final : public DragLaw
{
public:
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "Happel"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    //- Happel's voidage function f(eps).
    static double voidageFunction(double eps);
};

} // namespace dpm
