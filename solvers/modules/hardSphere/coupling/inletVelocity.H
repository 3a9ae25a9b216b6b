// The inflow patches (distributor, jets): interstitial inlet velocity = superficial velocity / eps.
#ifndef inletVelocity_H
#define inletVelocity_H

#include "couplingSettings.H"
#include "volFields.H"
#include "surfaceFields.H"

#include "dpm/io/summary.hpp"

namespace Foam
{

class inletVelocity
{
public:
    //- uMf scales the inflows given as uMfMultiple.
    inletVelocity(const fvMesh& mesh, const couplingSettings& coupling, double uMf);

    //- The first inflow's superficial velocity at time t (the distributor's; 0 if none).
    double superficial(double t) const;

    //- U on each inflow patch: -n u_s(t)/eps, eps the fixed or the adjacent cell's.
    void set(const volScalarField& alpha, volVectorField& U) const;

    //- superficialInflow_<patch>: the superficial volume flow, sum of eps U.S over the faces.
    void addTo(dpm::Summary& s, const volVectorField& U, const std::vector<double>& eps) const;

private:
    const fvMesh& mesh_;
    const couplingSettings& coupling_;
    std::vector<double> scale_;
    double at(std::size_t k, double t) const { return scale_[k]*coupling_.inflows[k].superficial->value(t); }
};

} // End namespace Foam

#endif
