// Di Felice drag with a Reynolds-dependent voidage exponent (Table 4.1, eq. 4.2).
#include "dpm/drag/diFelice.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <sstream>

namespace dpm {

DiFeliceDrag::DiFeliceDrag(const DiFeliceSettings& settings) : settings_(settings)
{
    std::ostringstream os;
    if (!std::isfinite(settings.alpha0))
        os << "drag law DiFelice: alpha0 = " << settings.alpha0 << " must be a finite number (Table 4.1: 4.7)";
    else if (!(settings.alphaDip >= 0.0 && std::isfinite(settings.alphaDip)))
        os << "drag law DiFelice: alphaDip = " << settings.alphaDip
           << " is outside its range [0, inf) (Table 4.1: 0.65)";
    if (!os.str().empty()) throw Error(os.str());
}

std::unique_ptr<DragLaw> DiFeliceDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("DiFelice", coeffs, {"alpha0", "alphaDip"});
    DiFeliceSettings s;
    s.alpha0 = coefficientOr(coeffs, "alpha0", s.alpha0);
    s.alphaDip = coefficientOr(coeffs, "alphaDip", s.alphaDip);
    return std::make_unique<DiFeliceDrag>(s);
}

double DiFeliceDrag::alpha(double Re) const
{
    if (!(Re > 0.0)) return settings_.alpha0;      // log10(0) = -inf: the dip has vanished
    const double x = 1.5 - std::log10(Re);
    return settings_.alpha0 - settings_.alphaDip*std::exp(-0.5*x*x);
}

double DiFeliceDrag::betaOverSolidsFraction(const DragState& s) const
{
    const double a = alpha(particleReynolds(s));
    return voidageFunctionBetaOverSolidsFraction(s, std::pow(s.voidFraction, 2.0 - a));
}

} // namespace dpm
