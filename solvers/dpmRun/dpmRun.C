/*---------------------------------------------------------------------------*\
Application
    dpmRun

Description
    Particle-only hard-sphere run (no gas): granular gases, settling beds,
    periodic boxes. Runs the particles solver module (solvers/modules/particles)
    in foamRun's time loop: reads constant/dpmProperties and constant/g, takes
    deltaT, startTime and endTime from system/controlDict, and writes
    postProcessing/summary.json at the end. `foamRun` with `solver particles;`
    runs the same.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "runModule.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("Particle-only hard-sphere (event-driven) simulation (the particles module of foamRun)");
    argList::noParallel();

    #include "setRootCase.H"
    return runModule(args, "particles");
}
