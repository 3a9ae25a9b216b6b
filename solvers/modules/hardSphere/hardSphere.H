// The coupled CFD-DEM solver module: volume-averaged gas (PIMPLE) and hard-sphere particles (dpmLib), one DT per step.
#ifndef hardSphere_H
#define hardSphere_H

#include "solverModule.H"
#include "fvCFD.H"
#include "pimpleControl.H"
#include "gravityMeshObject.H"
#include "dpmCoupling.H"

#include <memory>

namespace Foam
{

/*---------------------------------------------------------------------------*\
Class
    Foam::hardSphere

Description
    CFD-DEM for dense gas-fluidized beds, `solver hardSphere;`: the
    volume-averaged gas equations (thesis eqs. 2.41-2.42, isothermal, Newtonian,
    no turbulence model) solved with PIMPLE, coupled every time step DT to a
    hard-sphere particle phase (dpmLib) that processes binary collisions event
    by event. The gas carries -eps grad(p), each particle -Vp grad(p) (eq.
    2.34); drag is semi-implicit, and the momentum the gas loses equals the
    momentum the particles gain in every step. Two forms, as twoPhaseEulerFoam's
    faceMomentum switch in PIMPLE: cell momentum (pU/, drag per cell on the cell
    velocity) or face momentum (pUf/, drag on the face velocities of a staggered
    grid, as the thesis's).

    The phases of a step:
        prePredictor        (first PIMPLE pass) particles -> gas: void fraction
                            (eqs. 2.44-2.48), drag coefficients, inlet velocity
        momentumPredictor   the form's UEqn.H
        pressureCorrector   the form's pEqn.H, PIMPLE's correctors
        postSolve           gas -> particles: forces of eq. 2.34, then the
                            collisions of this DT
        write               gas fields, then particle fields, cloud, state last

SourceFiles
    hardSphere.C hardSphereFields.C

\*---------------------------------------------------------------------------*/

class hardSphere : public solverModule
{
public:
    TypeName("hardSphere");

    explicit hardSphere(Time& runTime);

    bool loop() override { return pimple.loop(); }
    void prePredictor() override;
    void momentumPredictor() override;
    void pressureCorrector() override;
    void postSolve() override;
    void write() override;
    void stopped() override;
    void end(int signal) override;

private:
    // The names the form's UEqn.H and pEqn.H use, as OpenFOAM.org's modules keep them

    Time& runTime;
    autoPtr<fvMesh> meshPtr_;
    fvMesh& mesh;
    pimpleControl pimple;
    const meshObjects::gravity& g;  //- after the range check of every input file

    volVectorField U;               //- interstitial gas velocity
    volScalarField p;               //- pressure relative to the operating pressure
    surfaceScalarField phi;         //- interstitial face flux (read on a restart)
    label pRefCell = 0;
    scalar pRefValue = 0;
    const bool gasFieldsChecked_;   //- dimensions and ranges of U, p, phi; p's reference

    const Switch faceMomentum;      //- PIMPLE's faceMomentum: pUf/ (yes) or pU/
    std::unique_ptr<dpmCoupling> particlesPtr_;
    dpmCoupling& particles;

    const dimensionedScalar rho, nu;
    //- Gas density of the face form: rho = p0 M/(R T) + psi p, psi = M/(R T) with
    //  densityModel idealGas (constant/gasProperties), psi = 0 otherwise
    const dimensionedScalar psi, mu;
    const bool compressible;
    volScalarField rhoGas, nuGas;

    volScalarField alpha;           //- void fraction (read on a restart)
    const bool alphaSet_;           //- from the particles on a new start
    surfaceScalarField alphaf;
    surfaceScalarField alphaPhi;    //- superficial face flux (read on a restart)
    //- Drag per unit volume, sum over particles of Vp beta/(1 - eps) (eq. 2.34):
    //  implicit coefficient and explicit part, per cell (pU/) and per face (pUf/)
    volScalarField dragK;
    volVectorField dragKUp;
    surfaceScalarField dragKf, dragKUpf;

    //- The fields the coupling exchanges with the particles every step
    gasFields exchange;
    //- The momentum equation from momentumPredictor to pressureCorrector
    tmp<fvVectorMatrix> tUEqn;

    //- The constructor's steps, in the order of the members they make
    //- After the range check of every input file (1e400 would trap the parser)
    static const meshObjects::gravity& readGravity(const Time& runTime);
    static IOobject gasField(const word& name, const fvMesh& mesh, IOobject::readOption r);
    bool checkGasFields();
    bool setInitialVoidFraction();
};

} // End namespace Foam

#endif
