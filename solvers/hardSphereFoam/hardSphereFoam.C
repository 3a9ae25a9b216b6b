/*---------------------------------------------------------------------------*\
Application
    hardSphereFoam

Description
    CFD-DEM solver for dense gas-fluidized beds: the volume-averaged gas
    equations (thesis eqs. 2.41-2.42, isothermal, Newtonian, no turbulence
    model) solved with PIMPLE, coupled every time step DT to a hard-sphere
    particle phase (dpmLib) that processes binary collisions event by event.
    The gas carries -eps grad(p), each particle -Vp grad(p) (eq. 2.34); drag
    is semi-implicit, and the momentum the gas loses equals the momentum the
    particles gain in every step. Two forms, as twoPhaseEulerFoam's
    faceMomentum switch in PIMPLE: cell momentum (pU/, drag per cell on the
    cell velocity) or face momentum (pUf/, drag on the face velocities of a
    staggered grid, as the thesis's), which keeps dense cells next to dilute
    ones fluidized.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOobjectList.H"
#include "pimpleControl.H"
#include "wallFvPatch.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "dpmCoupling.H"
#include "dpmDictionary.H"
#include "restartPoint.H"
#include "stopSignal.H"
#include "logPrecision.H"

#include <cstdlib>

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM solver: volume-averaged gas coupled to event-driven hard spheres"
    );
    argList::noParallel();

    // -postProcess: the function objects of system/controlDict (or -func) on written times,
    // with the fields those times hold (postProcessFields.H); no particle step
    #define NO_CONTROL
    #define CREATE_FIELDS postProcessFields.H
    #include "postProcess.H"
    #undef NO_CONTROL

    #include "setRootCaseLists.H"
    // createTime.H, but never from an incomplete time directory (restartPoint.H)
    // a number beyond a double (1e400) would stop OpenFOAM's parser on a floating-point trap
    dpmDictionary::checkNumberRange(args.path()/"system"/"controlDict");
    autoPtr<Time> runTimePtr(restartPoint::createTime(args));
    Time& runTime = runTimePtr();
    restoreLogPrecision();
    if (!restartPoint::anythingToDo(runTime)) return 0;
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"

    // SIGTERM/SIGINT: finish the step, write a restart point and the summary, exit non-zero
    stopSignal::install();
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        restoreLogPrecision();      // a modified controlDict was re-read (runTimeModifiable)
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Particles -> gas: void fraction (eqs. 2.44-2.48) and the drag coefficients of
        // the momentum-exchange form the coupling was made with
        particles.voidFraction(alpha);
        particles.dragCoefficients(exchange);
        particles.setInletVelocity(alpha, U);

        while (pimple.loop())
        {
            // the gas equations of the form (twoPhaseEulerFoam's faceMomentum switch)
            if (faceMomentum)
            {
                #include "pUf/UEqn.H"

                while (pimple.correct())
                {
                    #include "pUf/pEqn.H"
                }
            }
            else
            {
                #include "pU/UEqn.H"

                while (pimple.correct())
                {
                    #include "pU/pEqn.H"
                }
            }
        }

        // Gas -> particles: forces of eq. 2.34, then the collisions of this DT
        particles.evolve(exchange);

        runTime.write();
        particles.write();
        runTime.printExecutionTime(Info);

        if (stopSignal::received())
        {
            if (!runTime.writeTime())
            {
                // this time as a restart point: particle fields, gas fields, the state last
                particles.prepareWrite();
                runTime.writeNow();
                particles.saveRestartPoint();
            }
            break;
        }
    }

    const int sig = stopSignal::received();
    particles.writeSummary(sig ? "signal" : "");
    if (sig)
    {
        Info<< "Stopped by " << stopSignal::name(sig) << " at t = " << runTime.timeName()
            << " s: wrote the restart point " << runTime.timePath() << " and the summary" << nl << endl;
        // not return: argList's destructor ends the process with status 0 (UPstream::exit)
        std::exit(128 + sig);
    }

    Info<< "End\n" << endl;

    return 0;
}
