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
#include "pimpleControl.H"
#include "wallFvPatch.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "dpmCoupling.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM solver: volume-averaged gas coupled to event-driven hard spheres"
    );
    argList::noParallel();

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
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
    }

    particles.writeSummary();

    Info<< "End\n" << endl;

    return 0;
}
