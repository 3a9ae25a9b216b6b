// Koch-Hill drag from Lattice-Boltzmann simulations (Table 4.1).
#pragma once
#include "dpm/drag/dragLaw.hpp"

namespace dpm {

//- Coefficients of KochHillDrag.
struct KochHillSettings
{
    //- [switchReynolds] Re (radius-based, see below) at which F0 + F1 Re^2 gives way to
    //  F0 + F3 Re. 0 (default): where the two branches meet, Re* = F3/F1, so F is
    //  continuous in Re (the construction of Benyahia et al. 2006). A positive value
    //  switches there instead; Table 4.1 prints 20, which makes F jump by a factor of
    //  up to about 10 at Re = 20 (e.g. 47.5 -> 5.4 at phi = 0.1). >= 0, finite.
    double switchReynolds = 0.0;
};

//- Table 4.1 (Koch and Hill 1999, 2001; Hill, Koch and Ladd 2001), phi = 1 - eps,
//  Re = eps (d/2) rho |u-v|/mu = Re_p/2:
//      F  = F0(phi) + F1(phi) Re^2   (Re below the switch),  F0(phi) + F3(phi) Re (above)
//      F0 = (1 + 3 sqrt(phi/2) + 135/64 phi ln phi + 16.14 phi)
//           / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3)              phi < 0.4
//      F0 = 10 phi/(1 - phi)^3                                       phi >= 0.4
//      F1 = 0.110 + 5.10e-4 exp(11.6 phi),   F3 = 0.0673 + 0.212 phi + 0.0232/(1 - phi)^5.
//  F is the total fluid force per particle over the Stokes drag 3 pi mu d eps |u-v| at
//  the superficial slip (its dense limit 10 phi/(1-phi)^3 is Carman-Kozeny's pressure
//  drop), so the drag of eq. 2.34, without the mean-pressure-gradient part, is eps times
//  it:  beta = 18 mu eps^2 (1 - eps) F / d^2  (as in Benyahia, Syamlal and O'Brien 2006).
//  Hill, R.J., Koch, D.L., Ladd, A.J.C. (2001) J. Fluid Mech. 448, 213-241 and 243-278;
//  Koch, D.L., Hill, R.J. (2001) Annu. Rev. Fluid Mech. 33, 619-647;
//  Benyahia, S., Syamlal, M., O'Brien, T.J. (2006) Powder Technol. 162, 166-174.
//  F0's two branches differ by 1 % at phi = 0.4 (18.33 vs 18.52): beta jumps there.
//  Single-particle limit (eps -> 1): F -> 1 + 0.1105 Re^2 or 1 + 0.0905 Re, i.e. Stokes
//  as Re -> 0, but not Schiller-Naumann at finite Re (about 20 % off at Re_p = 100).
class KochHillDrag final : public DragLaw
{
public:
    explicit KochHillDrag(const KochHillSettings& settings = {});
    static std::unique_ptr<DragLaw> create(const DragCoefficients& coeffs);
    std::string name() const override { return "KochHill"; }
    double betaOverSolidsFraction(const DragState& s) const override;
    //- The dimensionless force F(phi, Re) with Re = Re_p/2.
    double normalisedForce(double phi, double Re) const;
    const KochHillSettings& settings() const { return settings_; }

private:
    KochHillSettings settings_;
};

} // namespace dpm
