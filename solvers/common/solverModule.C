// Run-time selection of solver modules by name (linked in, or from lib<name>.so as OpenFOAM.org's foamRun loads them).
#include "solverModule.H"
#include "dlLibraryTable.H"
#include "error.H"

namespace Foam
{

defineTypeNameAndDebug(solverModule, 0);
defineRunTimeSelectionTable(solverModule, time);


wordList solverModule::names()
{
    return timeConstructorTablePtr_ ? timeConstructorTablePtr_->sortedToc() : wordList();
}


autoPtr<solverModule> solverModule::New(const word& name, Time& runTime)
{
    if (!timeConstructorTablePtr_ || !timeConstructorTablePtr_->found(name))
    {
        // as OpenFOAM.org's foamRun: a module not linked in may be a library of its name
        runTime.libs().open("lib" + name + ".so", false);
    }
    if (!timeConstructorTablePtr_ || !timeConstructorTablePtr_->found(name))
    {
        FatalErrorInFunction
            << "unknown solver module " << name << " (solver in system/controlDict, or -solver)."
            << " Valid modules: " << names() << exit(FatalError);
    }
    Info<< "Selecting solver module " << name << nl << endl;
    auto cstrIter = timeConstructorTablePtr_->cfind(name);
    return autoPtr<solverModule>(cstrIter()(runTime));
}


bool solverModule::loop()
{
    passDone_ = !passDone_;
    return passDone_;
}

} // End namespace Foam
