// The coupling sub-dictionary of constant/dpmProperties, read into plain structs, and the named tolerances.
#ifndef couplingSettings_H
#define couplingSettings_H

#include "fvMesh.H"
#include "Function1.H"

#include "dpm/drag/dragLaw.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{

//- An inflow patch (the distributor or a jet nozzle): its superficial velocity is a
//  Function1 of time (constant, table, ramp ...) times scale (u_mf for uMfMultiple, else 1).
struct inflowSettings
{
    label patch = -1;
    std::shared_ptr<Function1<scalar>> superficial;
    bool uMfMultiple = false;
    scalar fixedEps = -1;       //- fixedVoidFraction of the first cell row (-1: none)
    //- The velocity comes from 0/U's interstitialInletVelocity, which sets the patch itself.
    bool fromBoundaryCondition = false;
};

struct couplingSettings
{
    word dragModel;
    std::shared_ptr<const dpm::DragLaw> drag;    //- the law dragModel names, with its <model>Coeffs
    scalar minVoidFraction = 0.1;
    //- The drag laws see eps at most this (1 - 1e-9: a lone particle's eps < 1)
    scalar maxVoidFractionForDrag = 1.0 - 1e-9;
    scalar minimumFluidizationVoidFraction = 0.4;
    scalar statisticsStartTime = 0;
    bool frozenParticles = false;
    bool virtualDepthVoidFraction = false;    //- voidFraction2D virtualDepth (else hoomans)
    //- particleVoidFraction cell: the drag law sees the void fraction of the particle's
    //  cell (else interpolated from the cell centres by the particle's weights)
    bool cellVoidFractionAtParticle = false;
    //- particleGasVelocity interstitial (face form): the gas velocity at a particle is the
    //  interpolation of the interstitial face velocities (eq. 2.39 on the staggered grid);
    //  else superficial: the interpolated superficial face velocity over the particle's eps
    bool interstitialGasVelocityAtParticle = false;
    label outletPatch = -1;
    std::vector<inflowSettings> inflows;      //- the inlet first (if any), then the jets

    //- The patch of the first inflow (the distributor), -1 for a closed box.
    label inletPatch() const { return inletGiven ? inflows[0].patch : -1; }
    bool inletGiven = false;

    static couplingSettings read(const dictionary& coupling, const fvMesh& mesh);
};

//- Tolerances and brackets of the coupling, each named once.
namespace couplingTolerances
{
    //- A cyclic patch whose unit normal has |n_d| above this makes direction d periodic.
    constexpr scalar cyclicNormal = 0.999;
    //- Relative deviation of a cell volume from cell 0's beyond which the mesh is not uniform.
    constexpr scalar cellVolume = 1e-6;
    //- Upper bracket of the layered-Ergun u_mf bisection, in terminal velocities.
    constexpr scalar layeredUmfBracket = 10;
}

//- Whether time t has reached `when`: t + DT/2 >= when (times are multiples of DT up to
//  rounding, so half a step separates "this step" from the next).
inline bool reached(scalar t, scalar when, scalar deltaT) { return t + 0.5*deltaT >= when; }

} // End namespace Foam

#endif
