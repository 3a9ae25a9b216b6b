// Wen-Yu drag with a free voidage exponent (eqs. 4.2, 6.4).
#include "dpm/drag/wenYu.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <sstream>

namespace dpm {

WenYuDrag::WenYuDrag(const WenYuSettings& settings) : settings_(settings)
{
    if (!std::isfinite(settings.n))
    {
        std::ostringstream os;
        os << "drag law WenYu: n = " << settings.n << " must be a finite number (eq. 6.4; 0: no group effect)";
        throw Error(os.str());
    }
}

std::unique_ptr<DragLaw> WenYuDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("WenYu", coeffs, {"n", "alpha"});
    if (coeffs.count("n") && coeffs.count("alpha"))
        throw Error("drag law WenYu: give the voidage exponent as n (eq. 6.4) or as alpha "
                    "(eq. 4.2, alpha = n + 2), not both");
    WenYuSettings s;
    if (coeffs.count("alpha")) s.n = coeffs.at("alpha") - 2.0;
    s.n = coefficientOr(coeffs, "n", s.n);
    return std::make_unique<WenYuDrag>(s);
}

double WenYuDrag::betaOverSolidsFraction(const DragState& s) const
{
    return voidageFunctionBetaOverSolidsFraction(s, std::pow(s.voidFraction, -settings_.n));
}

} // namespace dpm
