// Beetstra-van der Hoef-Kuipers (2007) Lattice-Boltzmann drag for monodisperse spheres.
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Not in the thesis. Beetstra, R., van der Hoef, M.A., Kuipers, J.A.M. (2007) Drag
//  force of intermediate Reynolds number flow past mono- and bidisperse arrays of
//  spheres, AIChE J. 53, 489-501 (monodisperse form; its Stokes part is van der Hoef,
//  Beetstra and Kuipers (2005) J. Fluid Mech. 528, 233-254). With phi = 1 - eps and the
//  superficial Reynolds number Re = eps rho |u-v| d/mu (= Re_p of eq. 2.38):
//      F = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt(phi))
//        + 0.413 Re/(24 (1-phi)^2) (1/(1-phi) + 3 phi (1-phi) + 8.4 Re^-0.343)
//                                  / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2))
//  F is the drag without the mean-pressure-gradient part, over the Stokes drag
//  3 pi mu d eps |u-v| at the superficial slip (its dense limit 10 phi/(1-phi)^2 is
//  Carman-Kozeny's pressure drop times eps), so  beta = 18 mu eps (1 - eps) F / d^2.
//  This is OpenFOAM's Beetstra model (CdRe = 24 eps F, K = 3/4 phi CdRe mu/d^2).
//  (MFiX's "BVK" multiplies the same F by 18 mu eps^2 phi/d^2, a factor eps less;
//  that is inconsistent with the Carman-Kozeny limit and not followed here.)
//  The Re -> 0 limit of the inertial term is taken exactly (it vanishes like
//  Re^(1.157 + 2 phi)), so zero slip needs no special case. No coefficients.
//  Continuous in eps and Re. Single-particle limit (eps -> 1):
//  F -> 1 + 0.413 Re/24 (1 + 8.4 Re^-0.343)/(1 + Re^-0.5): Stokes as Re -> 0, within
//  about 16 % of Schiller-Naumann for Re <= 100 (its own fit, not Schiller-Naumann).
class BeetstraDrag final : public DragLaw
{
public:
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "Beetstra"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    //- The dimensionless drag F(phi, Re) with the superficial Re.
    static double normalisedForce(double phi, double Re);
};

} // namespace dpm
