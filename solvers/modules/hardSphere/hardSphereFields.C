// The hardSphere module's construction: mesh, gas fields, gas properties and the particle phase, each checked as read.
#include "hardSphere.H"
#include "dpmDictionary.H"
#include "restartPoint.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

addSolverModule(hardSphere);

namespace
{

fvMesh* readMesh(Time& runTime)
{
    Info<< "Create mesh for time = " << runTime.timeName() << nl << endl;
    return new fvMesh(IOobject(fvMesh::defaultRegion, runTime.timeName(), runTime, IOobject::MUST_READ));
}

Switch readFaceMomentum(const pimpleControl& pimple)
{
    Info<< "Reading gas properties and particles\n" << endl;
    // Face momentum (pUf/) or cell momentum (pU/), as twoPhaseEulerFoam's PIMPLE switch
    return pimple.dict().getOrDefault<Switch>("faceMomentum", false);
}

//- A restart reads phi, alpha and alphaPhi of its time directory: restartPoint::createTime
//  made sure they are there (their constructors read only with READ_IF_PRESENT; MUST_READ
//  would ignore the file); a new run computes them
constexpr IOobject::readOption restartRead = IOobject::READ_IF_PRESENT;

} // End namespace


const meshObjects::gravity& hardSphere::readGravity(const Time& runTime)
{
    // a number beyond a double (1e400) would stop the parser on a floating-point exception
    for (const char* file : {"g", "dpmProperties", "gasProperties"})
    {
        dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/file);
    }
    for (const char* field : {"U", "p", "alpha", "phi", "alphaPhi"})     // those of the start time
    {
        if (isFile(runTime.timePath()/field)) dpmDictionary::checkNumberRange(runTime.timePath()/field);
    }
    Info<< "\nReading g" << endl;
    const meshObjects::gravity& g = meshObjects::gravity::New(runTime);
    dpmDictionary::checkAcceleration(g.value(), "gravity g", runTime.path()/runTime.constant()/"g");
    return g;
}


IOobject hardSphere::gasField(const word& name, const fvMesh& mesh, IOobject::readOption r)
{
    return IOobject(name, mesh.time().timeName(), mesh, r, IOobject::AUTO_WRITE);
}


bool hardSphere::checkGasFields()
{
    restartPoint::checkDimensions(U, dimVelocity, "the interstitial gas velocity (m/s)");
    restartPoint::checkDimensions(p, dimPressure, "the pressure relative to the operating pressure (Pa)");
    restartPoint::checkComponents(U, 1e15, "1e15", "m/s");
    restartPoint::checkDimensions(phi, dimVolume/dimTime, "the gas volume flux (m3/s)");
    setRefCell(p, pimple.dict(), pRefCell, pRefValue);
    mesh.setFluxRequired(p.name());
    return true;
}


bool hardSphere::setInitialVoidFraction()
{
    if (!particles.restarted()) particles.voidFraction(alpha);
    return true;
}


hardSphere::hardSphere(Time& time)
:
    solverModule(time),
    runTime(time),
    meshPtr_(readMesh(time)),
    mesh(meshPtr_()),
    pimple(mesh),
    g(readGravity(time)),
    U((Info<< "Reading field U (interstitial gas velocity)\n" << endl, gasField("U", mesh, IOobject::MUST_READ)), mesh),
    p((Info<< "Reading field p (pressure relative to the operating pressure, Pa)\n" << endl,
       gasField("p", mesh, IOobject::MUST_READ)), mesh),
    phi(gasField("phi", mesh, restartRead), fvc::flux(U)),
    gasFieldsChecked_(checkGasFields()),
    faceMomentum(readFaceMomentum(pimple)),
    particlesPtr_(dpmCoupling::New(mesh, g, faceMomentum)),
    particles(*particlesPtr_),
    rho("rho", dimDensity, particles.gasDensity()),
    nu("nu", dimViscosity, particles.gasViscosity()/particles.gasDensity()),
    psi("psi", dimDensity/dimPressure, particles.compressibility()),
    mu("mu", dimDynamicViscosity, particles.gasViscosity()),
    compressible(psi.value() > 0),
    rhoGas
    (
        IOobject
        (
            "rhoGas", runTime.timeName(), mesh, IOobject::NO_READ,
            compressible ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        rho + psi*p
    ),
    nuGas("nuGas", mu/rhoGas),
    // read on a restart: the first step's d(alpha)/dt needs the void fraction the last step used
    alpha
    (
        gasField("alpha", mesh, restartRead), mesh,
        dimensionedScalar("one", dimless, 1.0), zeroGradientFvPatchScalarField::typeName
    ),
    alphaSet_(setInitialVoidFraction()),
    alphaf("alphaf", fvc::interpolate(alpha)),
    // superficial flux; the face form's particles see the last one
    alphaPhi(gasField("alphaPhi", mesh, restartRead), alphaf*phi),
    dragK(IOobject("dragK", runTime.timeName(), mesh), mesh, dimensionedScalar(dimDensity/dimTime, Zero)),
    dragKUp
    (
        IOobject("dragKUp", runTime.timeName(), mesh), mesh,
        dimensionedVector(dimDensity*dimVelocity/dimTime, Zero)
    ),
    dragKf(IOobject("dragKf", runTime.timeName(), mesh), mesh, dimensionedScalar(dimDensity/dimTime, Zero)),
    dragKUpf
    (
        IOobject("dragKUpf", runTime.timeName(), mesh), mesh,
        dimensionedScalar(dimDensity*dimVelocity/dimTime, Zero)
    ),
    exchange{U, p, phi, alpha, alphaf, alphaPhi, dragK, dragKUp, dragKf, dragKUpf, rhoGas}
{
    rhoGas.oldTime();
    restartPoint::checkDimensions(alpha, dimless, "the gas void fraction");
    restartPoint::checkDimensions(alphaPhi, dimVolume/dimTime, "the superficial gas flux (m3/s)");
    dragKUpf.setOriented();     // a face-normal component, like a flux

    // Old-time levels from the start, so that a restarted run has the same d/dt terms in
    // its first step as an uninterrupted one
    alpha.oldTime();
    U.oldTime();
    phi.oldTime();

    // Every setting, file and field has been checked: only now the series are opened (a
    // restart cuts them at its time), so that a refused run leaves earlier output intact
    particles.startOutput();
}

} // End namespace Foam
