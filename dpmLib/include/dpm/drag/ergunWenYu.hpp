// Ergun below eps = 0.8, Wen-Yu above: the thesis's base drag (eqs. 2.35-2.38).
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Coefficients of ErgunWenYuDrag (keywords in brackets).
struct ErgunWenYuSettings
{
    double switchVoidage = 0.8;   // [switchVoidage] Ergun for eps < this, Wen-Yu for eps >= it; (0, 1)
    double n = 2.65;              // [n] Wen-Yu voidage exponent of eq. 2.36; finite
};

//- beta = 150 (1-eps)^2/eps mu/d^2 + 1.75 (1-eps) rho |u-v|/d        eps <  0.8 (2.35)
//  beta = 3/4 Cd(Re_p) eps (1-eps)/d rho |u-v| eps^-2.65            eps >= 0.8 (2.36)
//  with Schiller-Naumann Cd (2.37) and Re_p = eps rho |u-v| d/mu (2.38).
//  Ergun, S. (1952) Chem. Eng. Prog. 48, 89; Wen, C.Y., Yu, Y.H. (1966) Chem. Eng.
//  Prog. Symp. Ser. 62, 100; combined as in Gidaspow (1994) and the thesis, ch. 2.
//  The two branches do not meet: beta jumps at the switch (by about 30 % for the
//  Table 3.1 particles at 1 m/s slip). As eps -> 1 it tends to the isolated
//  Schiller-Naumann sphere.
class ErgunWenYuDrag final : public DragLaw
{
public:
    explicit ErgunWenYuDrag(const ErgunWenYuSettings& settings = {});
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "ErgunWenYu"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    const ErgunWenYuSettings& settings() const { return settings_; }

private:
    ErgunWenYuSettings settings_;
};

} // namespace dpm
