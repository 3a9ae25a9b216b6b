/*---------------------------------------------------------------------------*\
Application
    foamRun

Description
    Runs the solver module that the case's system/controlDict names with
    `solver <name>;` (or -solver <name>), as OpenFOAM.org's foamRun (v11+):
    hardSphere (gas and hard spheres, what hardSphereFoam runs) or particles
    (particles without gas, what dpmRun runs). Written for OpenFOAM v1912,
    which has no foamRun; the module's phases are in solvers/common/solverModule.H.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "runModule.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("Runs the solver module named by `solver` in system/controlDict (OpenFOAM.org's foamRun)");
    argList::addOption("solver", "name", "the solver module, instead of controlDict's `solver` entry");
    argList::noParallel();

    #include "setRootCaseLists.H"
    const word name = args.found("solver") ? args.get<word>("solver") : solverModuleName(args);
    return runModule(args, name);
}
