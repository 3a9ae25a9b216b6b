// The modified Happel voidage function of eq. 4.7 in the Wen-Yu form (eq. 4.2).
#include "dpm/drag/modifiedHappel.hpp"
#include "dpm/drag/dragCommon.hpp"

namespace dpm {

std::unique_ptr<DragLaw> ModifiedHappelDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("ModifiedHappel", coeffs, {});
    return std::make_unique<ModifiedHappelDrag>();
}

double ModifiedHappelDrag::voidageFunction(double eps)
{
    const double phi = 1.0 - eps;
    const double r = std::sqrt(phi);
    const double r3 = phi*r;                  // phi^(3/2)
    return (3.0 + 25.0*r3)/(3.0 - 4.5*r + 4.5*r3 - 3.0*phi*phi);
}

double ModifiedHappelDrag::betaOverSolidsFraction(const DragState& s) const
{
    const double eps = s.voidFraction;
    return voidageFunctionBetaOverSolidsFraction(s, eps*eps*voidageFunction(eps));
}

} // namespace dpm
