// Di Felice drag: a Wen-Yu form whose voidage exponent depends on the Reynolds number (Table 4.1).
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Coefficients of DiFeliceDrag: alpha(Re) = alpha0 - alphaDip exp(-(1.5 - log10 Re)^2/2).
struct DiFeliceSettings
{
    double alpha0 = 4.7;     // [alpha0] exponent at low and high Re; finite
    double alphaDip = 0.65;  // [alphaDip] depth of the dip at Re = 10^1.5; >= 0, finite
};

//- Table 4.1 (Felice et al. 1994): total-force voidage function f(eps) = eps^-alpha,
//      alpha = 4.7 - 0.65 exp(-(1.5 - log10 Re_p)^2/2),
//  used in eq. 4.2:  beta = 3/4 Cd(Re_p) eps (1-eps)/d rho |u-v| eps^(2 - alpha)
//  with Schiller-Naumann Cd and Re_p = eps rho |u-v| d/mu (Table 4.1).
//  Di Felice, R. (1994) The voidage function for fluid-particle interaction systems,
//  Int. J. Multiphase Flow 20, 153-159. His exponent chi = 3.7 - 0.65 exp(...) is for the
//  drag without the mean-pressure-gradient buoyancy; the thesis's alpha = chi + 1 is the
//  same law written for the total force, which eq. 4.2 turns back into drag. Di Felice
//  used the Dallavalle Cd and fitted 2 < Re < 500 (thesis: "2 < Re_t < 500"); here Cd is
//  Schiller-Naumann as in Table 4.1 and the formula is applied at every Re (alpha -> 4.7
//  far outside that range). At Re_p = 0 alpha = alpha0. Continuous; Cd's 0.4 % jump at
//  Re_p = 1000 is the only discontinuity. Schiller-Naumann sphere as eps -> 1.
class DiFeliceDrag final : public DragLaw
{
public:
    explicit DiFeliceDrag(const DiFeliceSettings& settings = {});
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "DiFelice"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    //- The exponent alpha at particle Reynolds number Re_p.
    double alpha(double Re) const;
    const DiFeliceSettings& settings() const { return settings_; }

private:
    DiFeliceSettings settings_;
};

} // namespace dpm
