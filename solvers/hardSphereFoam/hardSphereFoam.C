/*---------------------------------------------------------------------------*\
Application
    hardSphereFoam

Description
    CFD-DEM solver for dense gas-fluidized beds: runs the hardSphere solver
    module (solvers/modules/hardSphere), the volume-averaged gas equations
    coupled every time step to hard-sphere particles (dpmLib), in foamRun's
    time loop. `foamRun` with `solver hardSphere;` in system/controlDict runs
    the same module the same way.

    -postProcess: the function objects of system/controlDict (or -func) on
    written times, with the fields those times hold (postProcessFields.H); no
    particle step.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOobjectList.H"
#include "runModule.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM solver: volume-averaged gas coupled to event-driven hard spheres"
        " (the hardSphere module of foamRun)"
    );
    argList::noParallel();

    #define NO_CONTROL
    #define CREATE_FIELDS postProcessFields.H
    #include "postProcess.H"
    #undef NO_CONTROL

    #include "setRootCaseLists.H"
    return runModule(args, "hardSphere");
}
