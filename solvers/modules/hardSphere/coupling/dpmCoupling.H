/*---------------------------------------------------------------------------*\
Class
    Foam::dpmCoupling

Description
    The particle phase of hardSphereFoam (dpmLib) as the time loop sees it: the
    void fraction (thesis eqs. 2.44-2.48), the drag coefficients of the momentum
    exchange (cell or face form, chosen once at construction), the inlet
    velocity, and after the gas solve the forces of eq. 2.34 on every particle
    followed by the particle model's step. Made by New() from
    constant/dpmProperties and constant/gasProperties for the dimension the case
    names; refuses meshes that are not a uniform Cartesian blockMesh.

SourceFiles
    dpmCoupling.C dpmCouplingOf.C restartState.C couplingSummary.C

\*---------------------------------------------------------------------------*/

#ifndef dpmCoupling_H
#define dpmCoupling_H

#include "fvMesh.H"
#include "uniformDimensionedFields.H"
#include "gasFields.H"
#include "gasProperties.H"

#include <memory>

namespace Foam
{

class dpmCoupling
{
public:

    //- faceMomentum: drag on the face velocities (pUf/) instead of the cell ones (pU/).
    static std::unique_ptr<dpmCoupling> New
    (
        const fvMesh& mesh, const uniformDimensionedVectorField& g, bool faceMomentum
    );
    virtual ~dpmCoupling() = default;

    //- The gas of constant/gasProperties (density at the operating pressure, eq. 2.43).
    virtual const gasProperties& gas() const = 0;
    scalar gasDensity() const { return gas().density; }
    scalar gasViscosity() const { return gas().viscosity; }
    //- d rho/d p: M/(R T) with densityModel idealGas, 0 for a constant density.
    scalar compressibility() const { return gas().compressibility(); }
    scalar operatingPressure() const { return gas().operatingPressure; }

    //- Gas void fraction per cell.
    virtual void voidFraction(volScalarField& alpha) = 0;

    //- Before the gas solve: the drag per unit volume of the momentum-exchange form
    //  (cell: dragK, dragKUp; face: alphaf, dragKf, dragKUpf), then alphaPhi = alphaf phi.
    virtual void dragCoefficients(gasFields& f) = 0;

    //- Inflow patches: interstitial velocity = superficial velocity / eps.
    virtual void setInletVelocity(const volScalarField& alpha, volVectorField& U) const = 0;

    //- Forces of eq. 2.34 from the new gas fields, then the particle step of DT.
    virtual void evolve(const gasFields& f) = 0;

    //- Opens the .dat series and the particle series (a restart cuts them at its time),
    //  once every setting, file and field has been checked.
    virtual void startOutput() = 0;

    //- Series rows, progress, and at write times the restart state.
    virtual void write() = 0;

    //- Before runTime.writeNow() at a time that is not a write time (a stop on a signal):
    //  the particle fields and the particle snapshot of this time.
    virtual void prepareWrite() = 0;

    //- After runTime.writeNow(): the cloud (lagrangian/), then <time>/uniform/dpmState.h5, last.
    virtual void saveRestartPoint() const = 0;

    //- postProcessing/summary.json and voidFractionProfile.dat; `stopped` (e.g. "signal")
    //  is written as the key "stopped" when not empty.
    virtual void writeSummary(const std::string& stopped = "") const = 0;

    //- Whether the run continues from <startTime>/uniform/dpmState.h5 (an exact restart).
    virtual bool restarted() const = 0;
};

} // End namespace Foam

#endif
