// The thesis's "modified Happel" drag, less sensitive to voidage (eq. 4.7).
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Eq. 4.7 as printed, with phi = 1 - eps:
//      f(eps) = (3 + 25 phi^(3/2)) / (3 - 4.5 phi^(1/2) + 4.5 phi^(3/2) - 3 phi^2)
//  as the voidage function of the total force (like Happel's, Table 4.1), so by eq. 4.2
//      beta = 3/4 Cd(Re_p) eps (1-eps)/d rho |u-v| eps^2 f(eps),
//  Schiller-Naumann Cd, Re_p = eps rho |u-v| d/mu. Source: the thesis, eq. 4.7 (no
//  literature reference is given there). The printed numerator "3 + 25 phi^(3/2)" is
//  taken literally: it gives f(1) = 1, f -> inf as eps -> 0, less drag than Wen-Yu in
//  dense regions and more in dilute ones, as the thesis's text describes. No
//  coefficients. Continuous in eps; Cd's 0.4 % jump at Re_p = 1000 is the only
//  discontinuity. Schiller-Naumann sphere as eps -> 1.
class ModifiedHappelDrag final : public DragLaw
{
public:
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "ModifiedHappel"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    //- The voidage function f(eps) of eq. 4.7.
    static double voidageFunction(double eps);
};

} // namespace dpm
