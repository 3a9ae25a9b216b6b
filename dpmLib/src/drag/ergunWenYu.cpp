// Ergun / Wen-Yu drag switched at a void fraction (eqs. 2.35-2.38).
#include "dpm/drag/ergunWenYu.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <sstream>

namespace dpm {

ErgunWenYuDrag::ErgunWenYuDrag(const ErgunWenYuSettings& settings) : settings_(settings)
{
    std::ostringstream os;
    if (!(settings.switchVoidage > 0.0 && settings.switchVoidage < 1.0))
        os << "drag law ErgunWenYu: switchVoidage = " << settings.switchVoidage
           << " is outside its range (0, 1) (the thesis uses 0.8)";
    else if (!std::isfinite(settings.n))
        os << "drag law ErgunWenYu: n = " << settings.n << " must be a finite number (eq. 2.36: 2.65)";
    if (!os.str().empty()) throw Error(os.str());
}

std::unique_ptr<DragLaw> ErgunWenYuDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("ErgunWenYu", coeffs, {"switchVoidage", "n"});
    ErgunWenYuSettings s;
    s.switchVoidage = coefficientOr(coeffs, "switchVoidage", s.switchVoidage);
    s.n = coefficientOr(coeffs, "n", s.n);
    return std::make_unique<ErgunWenYuDrag>(s);
}

double ErgunWenYuDrag::betaOverSolidsFraction(const DragState& s) const
{
    if (s.voidFraction < settings_.switchVoidage) return ergunBetaOverSolidsFraction(s);
    return voidageFunctionBetaOverSolidsFraction(s, std::pow(s.voidFraction, -settings_.n));
}

} // namespace dpm
