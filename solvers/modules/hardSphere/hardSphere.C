// The hardSphere module's phases of a time step: particles -> gas, the form's UEqn and pEqn, gas -> particles, the write.
#include "hardSphere.H"
#include "wallFvPatch.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "stopSignal.H"

namespace Foam
{

void hardSphere::prePredictor()
{
    if (!pimple.firstIter()) return;
    // Particles -> gas: void fraction (eqs. 2.44-2.48) and the drag coefficients of the
    // momentum-exchange form the coupling was made with
    particles.voidFraction(alpha);
    particles.dragCoefficients(exchange);
    particles.setInletVelocity(alpha, U);
}


void hardSphere::momentumPredictor()
{
    // the gas equations of the form (twoPhaseEulerFoam's faceMomentum switch)
    if (faceMomentum)
    {
        #include "pUf/UEqn.H"
    }
    else
    {
        #include "pU/UEqn.H"
    }
}


void hardSphere::pressureCorrector()
{
    fvVectorMatrix& UEqn = tUEqn.ref();
    if (faceMomentum)
    {
        while (pimple.correct())
        {
            #include "pUf/pEqn.H"
        }
    }
    else
    {
        #include "pU/rAU.H"
        while (pimple.correct())
        {
            #include "pU/pEqn.H"
        }
    }
    tUEqn.clear();
}


void hardSphere::postSolve()
{
    // Gas -> particles: forces of eq. 2.34, then the collisions of this DT
    particles.evolve(exchange);
}


void hardSphere::write()
{
    runTime.write();
    particles.write();
}


void hardSphere::stopped()
{
    if (runTime.writeTime()) return;
    // this time as a restart point: particle fields, gas fields, the state last
    particles.prepareWrite();
    runTime.writeNow();
    particles.saveRestartPoint();
}


void hardSphere::end(int signal)
{
    particles.writeSummary(signal ? "signal" : "");
    if (signal)
    {
        Info<< "Stopped by " << stopSignal::name(signal) << " at t = " << runTime.timeName()
            << " s: wrote the restart point " << runTime.timePath() << " and the summary" << nl << endl;
    }
}

} // End namespace Foam
