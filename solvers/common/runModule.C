// foamRun's time loop: Time, the selected module, its phases per step, the stop on a signal, the end.
#include "runModule.H"
#include "solverModule.H"
#include "restartPoint.H"
#include "dpmDictionary.H"
#include "stopSignal.H"
#include "logPrecision.H"
#include "IFstream.H"
#include "dictionary.H"

#include <cstdlib>

namespace Foam
{

word solverModuleName(const argList& args)
{
    const fileName file(args.path()/"system"/"controlDict");
    dpmDictionary::checkNumberRange(file);
    IFstream is(file);
    const dictionary controlDict(is);
    word name;
    if (!controlDict.readIfPresent("solver", name))
    {
        // the modules linked into this application
        FatalErrorInFunction
            << file << " names no solver module: add `solver <name>;` (as OpenFOAM.org's foamRun)"
            << " or give -solver <name>. Modules: " << solverModule::names() << exit(FatalError);
    }
    return name;
}


int runModule(const argList& args, const word& moduleName)
{
    // a number beyond a double (1e400) would stop OpenFOAM's parser on a floating-point trap
    dpmDictionary::checkNumberRange(args.path()/"system"/"controlDict");
    // createTime.H, but never from an incomplete time directory (restartPoint.H)
    autoPtr<Time> runTimePtr(restartPoint::createTime(args));
    Time& runTime = runTimePtr();
    restoreLogPrecision();
    if (!restartPoint::anythingToDo(runTime)) return 0;

    autoPtr<solverModule> modulePtr(solverModule::New(moduleName, runTime));
    solverModule& module = modulePtr();

    // SIGTERM/SIGINT: finish the step, make it a restart point where the module can,
    // write the summary, exit non-zero
    stopSignal::install();
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        module.preSolve();
        ++runTime;
        restoreLogPrecision();      // a modified controlDict was re-read (runTimeModifiable)
        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (module.loop())
        {
            module.prePredictor();
            module.momentumPredictor();
            module.pressureCorrector();
            module.postCorrector();
        }
        module.postSolve();

        module.write();
        runTime.printExecutionTime(Info);

        if (stopSignal::received())
        {
            module.stopped();
            break;
        }
    }

    const int sig = stopSignal::received();
    module.end(sig);
    if (sig)
    {
        // not return: argList's destructor ends the process with status 0 (UPstream::exit)
        std::exit(128 + sig);
    }
    Info<< "End\n" << endl;
    return 0;
}

} // End namespace Foam
