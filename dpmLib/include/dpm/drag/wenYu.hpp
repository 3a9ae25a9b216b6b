// Wen-Yu drag with a free voidage exponent (eqs. 4.2, 6.4); n = 0 is drag without group effect.
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Coefficients of WenYuDrag. The exponent is given either as n of eq. 6.4
//  [keyword n] or as alpha of eq. 4.2 [keyword alpha], alpha = n + 2 (alpha is the
//  exponent of Table 4.1's voidage function f(eps) = eps^-alpha of the total force).
//  Chapter 4 used alpha = 0 ... 8 (Wen-Yu: 4.7), chapter 6 n = 2.7 and n = 0.
struct WenYuSettings
{
    double n = 2.7;   // finite; 2.7 = Wen and Yu's 4.7 (the riser runs, ch. 6); eq. 2.36 rounds it to 2.65
};

//- beta = 3/4 Cd(Re_p) eps (1-eps)/d rho |u-v| eps^-n        (eq. 6.4; 4.2 with n = alpha - 2)
//  with Schiller-Naumann Cd (6.5) and Re_p = eps rho |u-v| d/mu (6.6).
//  Wen, C.Y., Yu, Y.H. (1966) Chem. Eng. Prog. Symp. Ser. 62, 100.
//  n = 0: no effect of neighbours (section 6.3): the total gas force on a particle of a
//  uniform suspension, drag / eps, is then the isolated-sphere Schiller-Naumann drag at
//  the slip |u - v| (with Re_p as above). Continuous in eps; Cd's 0.4 % jump at
//  Re_p = 1000 is the only discontinuity. Schiller-Naumann sphere as eps -> 1.
class WenYuDrag final : public DragLaw
{
public:
    explicit WenYuDrag(const WenYuSettings& settings = {});
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "WenYu"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    const WenYuSettings& settings() const { return settings_; }

private:
    WenYuSettings settings_;
};

} // namespace dpm
