// Beetstra-van der Hoef-Kuipers (2007) monodisperse drag.
#include "dpm/drag/beetstra.hpp"
#include "dpm/drag/dragCommon.hpp"

namespace dpm {

std::unique_ptr<DragLaw> BeetstraDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("Beetstra", coeffs, {});
    return std::make_unique<BeetstraDrag>();
}

double BeetstraDrag::normalisedForce(double phi, double Re)
{
    const double e = 1.0 - phi;
    const double stokes = 10.0*phi/(e*e) + e*e*(1.0 + 1.5*std::sqrt(phi));
    if (!(Re > 0.0)) return stokes;
    // 0.413 Re/(24 e^2) (1/e + 3 phi e + 8.4 Re^-0.343)/(1 + 10^(3 phi) Re^-(1+4 phi)/2),
    // numerator and denominator multiplied by r = Re^((1+4 phi)/2) so that nothing
    // overflows as Re -> 0.
    const double r = std::pow(Re, 0.5*(1.0 + 4.0*phi));
    const double inertial = 0.413/(24.0*e*e)
                          *(Re*(1.0/e + 3.0*phi*e) + 8.4*std::pow(Re, 1.0 - 0.343))
                          *r/(r + std::pow(10.0, 3.0*phi));
    return stokes + inertial;
}

double BeetstraDrag::betaOverSolidsFraction(const DragState& s) const
{
    const double eps = s.voidFraction, d = s.diameter;
    return 18.0*s.gasViscosity*eps*normalisedForce(1.0 - eps, particleReynolds(s))/(d*d);
}

} // namespace dpm
