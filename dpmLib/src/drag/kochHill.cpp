// Koch-Hill Lattice-Boltzmann drag of Table 4.1.
#include "dpm/drag/kochHill.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <sstream>

namespace dpm {

KochHillDrag::KochHillDrag(const KochHillSettings& settings) : settings_(settings)
{
    if (!(settings.switchReynolds >= 0.0 && std::isfinite(settings.switchReynolds)))
    {
        std::ostringstream os;
        os << "drag law KochHill: switchReynolds = " << settings.switchReynolds
           << " is outside its range [0, inf) (0: where the branches meet; Table 4.1: 20)";
        throw Error(os.str());
    }
}

std::unique_ptr<DragLaw> KochHillDrag::create(const DragCoefficients& coeffs)
{
    checkCoefficientNames("KochHill", coeffs, {"switchReynolds"});
    KochHillSettings s;
    s.switchReynolds = coefficientOr(coeffs, "switchReynolds", s.switchReynolds);
    return std::make_unique<KochHillDrag>(s);
}

double KochHillDrag::normalisedForce(double phi, double Re) const
{
    double F0;
    if (phi >= 0.4)
    {
        const double e = 1.0 - phi;
        F0 = 10.0*phi/(e*e*e);
    }
    else
    {
        const double phiLnPhi = phi > 0.0 ? phi*std::log(phi) : 0.0;
        F0 = (1.0 + 3.0*std::sqrt(0.5*phi) + 135.0/64.0*phiLnPhi + 16.14*phi)
            /(1.0 + phi*(0.681 + phi*(-8.48 + 8.16*phi)));
    }
    const double e = 1.0 - phi;
    const double F1 = 0.110 + 5.10e-4*std::exp(11.6*phi);
    const double F3 = 0.0673 + 0.212*phi + 0.0232/(e*e*e*e*e);
    const double ReSwitch = settings_.switchReynolds > 0.0 ? settings_.switchReynolds : F3/F1;
    return Re <= ReSwitch ? F0 + F1*Re*Re : F0 + F3*Re;
}

double KochHillDrag::betaOverSolidsFraction(const DragState& s) const
{
    const double eps = s.voidFraction, d = s.diameter;
    const double F = normalisedForce(1.0 - eps, 0.5*particleReynolds(s));
    return 18.0*s.gasViscosity*eps*eps*F/(d*d);
}

} // namespace dpm
