// Happel's cell-model voidage function in the Wen-Yu form (Table 4.1, eq. 4.2).
#include "dpm/drag/happel.hpp"
#include "dpm/drag/dragCommon.hpp"

namespace dpm {

std::unique_ptr<DragLaw> HappelDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("Happel", coeffs, {});
    return std::make_unique<HappelDrag>();
}

double HappelDrag::voidageFunction(double eps)
{
    const double phi = 1.0 - eps;
    const double g = std::cbrt(phi);          // Happel's gamma
    const double g5 = g*g*g*g*g;
    return (3.0 + 2.0*g5)/(3.0 - 4.5*g + 4.5*g5 - 3.0*phi*phi);
}

double HappelDrag::betaOverSolidsFraction(const DragState& s) const
{
    const double eps = s.voidFraction;
    return voidageFunctionBetaOverSolidsFraction(s, eps*eps*voidageFunction(eps));
}

} // namespace dpm
