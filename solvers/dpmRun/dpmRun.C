/*---------------------------------------------------------------------------*\
Application
    dpmRun

Description
    Particle-only hard-sphere run (no gas): granular gases, settling beds,
    periodic boxes. Reads constant/dpmProperties and constant/g, takes deltaT,
    startTime and endTime from system/controlDict, and writes
    postProcessing/summary.json at the end.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "dimensionedVector.H"
#include "uniformDimensionedFields.H"

#include "dpmDictionary.H"
#include "stopSignal.H"
#include "progressMeter.H"
#include "logPrecision.H"

#include <cstdlib>
#include "dpm/core/error.hpp"
#include "dpm/run/particleRun.hpp"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("Particle-only hard-sphere (event-driven) simulation");
    argList::noParallel();

    #include "setRootCase.H"
    // a number beyond a double (1e400) would stop OpenFOAM's parser on a floating-point trap
    dpmDictionary::checkNumberRange(args.path()/"system"/"controlDict");
    #include "createTime.H"
    restoreLogPrecision();

    // a number beyond a double (1e400) would stop the parser on a floating-point exception
    dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/"dpmProperties");
    dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/"g");
    IOdictionary dpmProperties
    (
        IOobject("dpmProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    // gravity must be given (g (0 0 0) for none): a missing file is no silent zero
    if (!isFile(runTime.path()/runTime.constant()/"g"))
    {
        FatalErrorInFunction
            << "cannot find " << runTime.path()/runTime.constant()/"g" << ": give gravity there"
            << " (value (0 -9.81 0); or (0 0 0) for none; as tutorials/settlingBed)" << exit(FatalError);
    }
    uniformDimensionedVectorField g
    (
        IOobject("g", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    if (g.dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << g.objectPath() << ": dimensions " << g.dimensions() << ", gravity needs "
            << dimAcceleration << exit(FatalError);
    }
    dpmDictionary::checkAcceleration(g.value(), "gravity g", g.objectPath());

    const dpm::Settings settings =
        dpmDictionary::readSettings(dpmProperties, g.value(), runTime.deltaTValue());
    const dpm::InitialFill fill = dpmDictionary::readInitialFill(dpmProperties, settings);
    const dpm::DiagnosticsSettings diagnostics = dpmDictionary::readDiagnostics(dpmProperties);
    const scalar progressInterval = dpmDictionary::readProgressInterval(dpmProperties);

    const scalar span = runTime.endTime().value() - runTime.startTime().value();
    if (span < -0.5*runTime.deltaTValue())
    {
        FatalErrorInFunction
            << "endTime " << runTime.endTime().value() << " in system/controlDict is before startTime "
            << runTime.startTime().value() << ": set endTime > startTime" << exit(FatalError);
    }
    const label nSteps = std::llround(span/runTime.deltaTValue());
    if (nSteps == 0)
    {
        Info<< "Nothing to do: endTime = startTime = " << runTime.startTime().value()
            << " in system/controlDict. No output was touched." << nl << "End" << nl << endl;
        return 0;
    }

    try
    {
        auto run = dpm::makeParticleRun(settings, fill);
        run->startDiagnostics(diagnostics, runTime.globalPath()/"postProcessing");
        const dpm::RunStart start = dpm::runStart(*run);
        Info<< "Particle model: " << run->modelDescription().c_str() << nl
            << "Particles: " << label(run->nParticles()) << ", steps: " << nSteps << nl << endl;

        // SIGTERM/SIGINT: finish the step, write the summary marked "stopped": "signal"
        stopSignal::install();
        clockTime clock;
        progressMeter progress(runTime.startTime().value(), runTime.endTime().value(), progressInterval);
        for (label k = 0; k < nSteps && !stopSignal::received(); ++k)
        {
            run->step();
            progress.step(run->time(), clock.elapsedTime(), run->stats().collisions(), k + 1 == nSteps);
        }

        const fileName dir(runTime.globalPath()/"postProcessing");
        mkDir(dir);
        run->writeParticles();
        dpm::Summary summary = dpm::runSummary(*run, start, clock.elapsedTime());
        const int sig = stopSignal::received();
        if (sig) summary.add("stopped", std::string("signal"));
        summary.write(dir/"summary.json");
        if (sig)
        {
            Info<< nl << "Stopped by " << stopSignal::name(sig) << " at t = " << run->time()
                << " s (dpmRun has no restart); wrote " << (dir/"summary.json") << nl << endl;
            std::exit(128 + sig);     // not return: argList's destructor exits with status 0
        }
        Info<< nl << "Collisions: " << label(run->stats().collisions())
            << ", dissipated energy: " << run->stats().dissipation.total() << " J" << nl
            << "Wrote " << (dir/"summary.json") << nl << "End" << nl << endl;
    }
    catch (const dpm::Error& e)
    {
        FatalErrorInFunction
            << e.what() << nl << "    (case " << runTime.globalPath() << ", constant/dpmProperties)"
            << exit(FatalError);
    }

    return 0;
}
