/*---------------------------------------------------------------------------*\
Class
    Foam::dpmCoupling

Description
    Owns the hard-sphere particle phase (dpmLib) of hardSphereFoam and
    exchanges with the gas: void fraction (thesis eqs. 2.44-2.48), drag
    coefficients per cell (semi-implicit), the distributor inlet velocity,
    and, after the gas solve, the forces of eq. 2.34 on every particle
    followed by the collisions of the time step. Turns constant/dpmProperties
    and constant/gasProperties into plain dpmLib settings; refuses meshes that
    are not a uniform Cartesian blockMesh.

SourceFiles
    dpmCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef dpmCoupling_H
#define dpmCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"

#include <memory>

namespace Foam
{

class dpmCoupling
{
public:

    //- The dimension-specific particle phase (dpmLib types stay in dpmCoupling.C).
    class phase;

    //- faceMomentum: drag on the face velocities (pUf/) instead of the cell ones (pU/).
    dpmCoupling(const fvMesh& mesh, const uniformDimensionedVectorField& g, bool faceMomentum);
    ~dpmCoupling();

    //- Gas density at the operating pressure, rho = p0 M/(R T) (eq. 2.43), and viscosity.
    scalar gasDensity() const;
    scalar gasViscosity() const;
    //- d rho/d p: M/(R T) with densityModel idealGas, 0 for a constant density.
    scalar compressibility() const;
    scalar operatingPressure() const;
    //- The local gas density field (densityModel idealGas): drag laws see it at each particle.
    void setGasDensity(const volScalarField& rho);

    //- Gas void fraction per cell.
    void voidFraction(volScalarField& alpha);

    //- Drag per unit volume: K = sum Vp beta/(1 - eps) w / V and K Up (eq. 2.34).
    void dragCoefficients
    (
        const volVectorField& U,
        const volScalarField& alpha,
        volScalarField& K,
        volVectorField& KUp
    );

    //- Face-momentum form: the face void fraction alphaf (from the particles'
    //  staggered weights where volumes are consistent), and the drag per unit volume
    //  on the face-normal velocities, Kf = sum w Kp alphaf/eps_p / V and
    //  KUpf = sum w Kp Up.n / V; the gas velocity at a particle is the interpolated
    //  superficial face velocity (alphaPhi of the last step) over its void fraction.
    void faceDragCoefficients
    (
        const surfaceScalarField& alphaPhi,
        const volScalarField& alpha,
        surfaceScalarField& alphaf,
        surfaceScalarField& Kf,
        surfaceScalarField& KUpf
    );

    //- Distributor inlet: interstitial velocity = superficial velocity / eps.
    void setInletVelocity(const volScalarField& alpha, volVectorField& U) const;

    //- Forces of eq. 2.34 from the new gas fields, then the collisions of DT.
    void evolve(const volVectorField& U, const volScalarField& p, const surfaceScalarField& alphaPhi);

    //- Time series (bed pressure drop, momentum exchange) at every step.
    void write();

    //- postProcessing/summary.json.
    void writeSummary() const;

    //- Whether the run continues from <startTime>/uniform/dpmState.h5 (an exact restart).
    bool restarted() const;

private:

    std::unique_ptr<phase> phase_;
};

} // End namespace Foam

#endif
