// Gas fields, gas properties and the particle phase (the coupling class).
// a number beyond a double (1e400) would stop the parser on a floating-point exception
for (const char* file : {"g", "dpmProperties", "gasProperties"})
{
    dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/file);
}
for (const char* field : {"U", "p", "alpha", "phi", "alphaPhi"})     // those of the start time
{
    if (isFile(runTime.timePath()/field)) dpmDictionary::checkNumberRange(runTime.timePath()/field);
}
#include "readGravitationalAcceleration.H"
dpmDictionary::checkAcceleration(g.value(), "gravity g", runTime.path()/runTime.constant()/"g");

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field p (pressure relative to the operating pressure, Pa)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
restartPoint::checkDimensions(U, dimVelocity, "the interstitial gas velocity (m/s)");
restartPoint::checkDimensions(p, dimPressure, "the pressure relative to the operating pressure (Pa)");
restartPoint::checkComponents(U, 1e15, "1e15", "m/s");

// A restart reads phi, alpha and alphaPhi of its time directory: restartPoint::createTime
// made sure they are there (these constructors read only with READ_IF_PRESENT; MUST_READ
// would ignore the file); a new run computes them
const IOobject::readOption restartRead = IOobject::READ_IF_PRESENT;
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, restartRead, IOobject::AUTO_WRITE),
    fvc::flux(U)
);
restartPoint::checkDimensions(phi, dimVolume/dimTime, "the gas volume flux (m3/s)");

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

Info<< "Reading gas properties and particles\n" << endl;
// Face momentum (pUf/) or cell momentum (pU/), as twoPhaseEulerFoam's PIMPLE switch
const Switch faceMomentum(pimple.dict().getOrDefault<Switch>("faceMomentum", false));
std::unique_ptr<dpmCoupling> particlesPtr(dpmCoupling::New(mesh, g, faceMomentum));
dpmCoupling& particles = *particlesPtr;

const dimensionedScalar rho("rho", dimDensity, particles.gasDensity());
const dimensionedScalar nu("nu", dimViscosity, particles.gasViscosity()/particles.gasDensity());

// Gas density of the face form: rho = p0 M/(R T) + psi p, psi = M/(R T) with densityModel
// idealGas (constant/gasProperties), psi = 0 (a uniform field) otherwise
const dimensionedScalar psi("psi", dimDensity/dimPressure, particles.compressibility());
const dimensionedScalar mu("mu", dimDynamicViscosity, particles.gasViscosity());
const bool compressible = psi.value() > 0;
volScalarField rhoGas
(
    IOobject
    (
        "rhoGas", runTime.timeName(), mesh, IOobject::NO_READ,
        compressible ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    rho + psi*p
);
volScalarField nuGas("nuGas", mu/rhoGas);
rhoGas.oldTime();

// Read on a restart: the first step's d(alpha)/dt needs the void fraction the last step used
volScalarField alpha
(
    IOobject("alpha", runTime.timeName(), mesh, restartRead, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
if (!particles.restarted())
{
    particles.voidFraction(alpha);
}

surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
// Superficial flux; read on a restart (the face form's particles see the last one)
surfaceScalarField alphaPhi
(
    IOobject("alphaPhi", runTime.timeName(), mesh, restartRead, IOobject::AUTO_WRITE),
    alphaf*phi
);
restartPoint::checkDimensions(alpha, dimless, "the gas void fraction");
restartPoint::checkDimensions(alphaPhi, dimVolume/dimTime, "the superficial gas flux (m3/s)");

// Drag per unit volume, sum over particles of Vp beta/(1 - eps) (eq. 2.34):
// implicit coefficient K and explicit part K Up, both divided by rho below.
volScalarField dragK
(
    IOobject("dragK", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero)
);
volVectorField dragKUp
(
    IOobject("dragKUp", runTime.timeName(), mesh),
    mesh,
    dimensionedVector(dimDensity*dimVelocity/dimTime, Zero)
);

// Face-momentum form: the same drag per unit volume on the face-normal velocities,
// implicit coefficient Kf and explicit part Kf Up.n (pUf/pEqn.H)
surfaceScalarField dragKf
(
    IOobject("dragKf", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero)
);
surfaceScalarField dragKUpf
(
    IOobject("dragKUpf", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimDensity*dimVelocity/dimTime, Zero)
);
dragKUpf.setOriented();     // a face-normal component, like a flux

// The fields the coupling exchanges with the particles every step
gasFields exchange{U, p, phi, alpha, alphaf, alphaPhi, dragK, dragKUp, dragKf, dragKUpf, rhoGas};

// Old-time levels from the start, so that a restarted run has the same d/dt terms in its
// first step as an uninterrupted one
alpha.oldTime();
U.oldTime();
phi.oldTime();

// Every setting, file and field has been checked: only now the series are opened (a
// restart cuts them at its time), so that a refused run leaves earlier output intact
particles.startOutput();
