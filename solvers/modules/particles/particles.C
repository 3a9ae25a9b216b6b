// The particles module: dpmProperties and g read and checked, one particle step per time step, the summary at the end.
#include "particles.H"
#include "dpmDictionary.H"
#include "stopSignal.H"
#include "OSspecific.H"
#include "addToRunTimeSelectionTable.H"

#include "dpm/core/error.hpp"
#include "dpm/diagnostics/choiceSummary.hpp"

namespace Foam
{

addSolverModule(particles);

namespace
{

//- A dpmLib error as OpenFOAM's fatal error, with the case it came from.
[[noreturn]] void fatal(const dpm::Error& e, const Time& runTime)
{
    FatalErrorInFunction
        << e.what() << nl << "    (case " << runTime.globalPath() << ", constant/dpmProperties)"
        << exit(FatalError);
    std::abort();   // not reached: exit(FatalError) ends the process
}

IOdictionary readProperties(const Time& runTime)
{
    // a number beyond a double (1e400) would stop the parser on a floating-point exception
    dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/"dpmProperties");
    dpmDictionary::checkNumberRange(runTime.path()/runTime.constant()/"g");
    return IOdictionary
    (
        IOobject("dpmProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
}

IOobject gravityFile(const Time& runTime)
{
    // gravity must be given (g (0 0 0) for none): a missing file is no silent zero
    if (!isFile(runTime.path()/runTime.constant()/"g"))
    {
        FatalErrorInFunction
            << "cannot find " << runTime.path()/runTime.constant()/"g" << ": give gravity there"
            << " (value (0 -9.81 0); or (0 0 0) for none; as tutorials/settlingBed)" << exit(FatalError);
    }
    return IOobject("g", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE);
}

//- There is no particle restart: a start from a time directory an earlier run left (startFrom
//  latestTime) would be a fresh fill at that time, so it is refused.
void checkNoRestart(const Time& runTime)
{
    if (isDir(runTime.timePath()/"uniform") && runTime.timeName() != runTime.constant())
    {
        FatalErrorInFunction
            << "the run would start from time directory " << runTime.timeName() << " of " << runTime.path()
            << ", which an earlier run wrote at a write time, but the particles module (dpmRun) has no"
            << " restart: it would start from a fresh fill there. Set startFrom startTime in"
            << " system/controlDict, or remove the time directories (./Allclean)" << exit(FatalError);
    }
}

} // End namespace


particles::particles(Time& runTime)
:
    solverModule(runTime),
    dpmProperties_(readProperties(runTime)),
    g_(gravityFile(runTime)),
    progress_(runTime.startTime().value(), runTime.endTime().value(),
              dpmDictionary::readProgressInterval(dpmProperties_))
{
    checkNoRestart(runTime);
    if (g_.dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << g_.objectPath() << ": dimensions " << g_.dimensions() << ", gravity needs "
            << dimAcceleration << exit(FatalError);
    }
    dpmDictionary::checkAcceleration(g_.value(), "gravity g", g_.objectPath());

    const dpm::Settings settings = dpmDictionary::readSettings(dpmProperties_, g_.value(), runTime.deltaTValue());
    const dpm::InitialFill fill = dpmDictionary::readInitialFill(dpmProperties_, settings);
    const dpm::DiagnosticsSettings diagnostics = dpmDictionary::readDiagnostics(dpmProperties_);
    const label nSteps = std::llround((runTime.endTime().value() - runTime.value())/runTime.deltaTValue());
    try
    {
        run_ = dpm::makeParticleRun(settings, fill);
        run_->startDiagnostics(diagnostics, runTime.globalPath()/"postProcessing");
        start_ = dpm::runStart(*run_);
    }
    catch (const dpm::Error& e)
    {
        fatal(e, runTime);
    }
    clock_.resetTime();     // the wall time of the steps, as before the module form
    cpuStart_ = std::clock();
    if (const dpm::ModelChoice* c = run_->modelChoice())
    {
        Info<< dpm::describeChoice(*c).c_str() << nl;
    }
    Info<< "Particle model: " << run_->modelDescription().c_str() << nl
        << "Particles: " << label(run_->nParticles()) << ", steps: " << nSteps << nl << endl;
}


void particles::postSolve()
{
    try
    {
        run_->step();
    }
    catch (const dpm::Error& e)
    {
        fatal(e, runTime_);
    }
    const bool last = runTime_.value() > runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    progress_.step(run_->time(), clock_.elapsedTime(), run_->stats().collisions(), last);
}


void particles::end(int signal)
{
    const fileName dir(runTime_.globalPath()/"postProcessing");
    try
    {
        mkDir(dir);
        run_->writeParticles();
        dpm::Summary summary = dpm::runSummary(*run_, start_, clock_.elapsedTime());
        summary.add("cpuTime", static_cast<double>(std::clock() - cpuStart_)/CLOCKS_PER_SEC);
        if (signal) summary.add("stopped", std::string("signal"));
        summary.write(dir/"summary.json");
    }
    catch (const dpm::Error& e)
    {
        fatal(e, runTime_);
    }
    if (signal)
    {
        Info<< nl << "Stopped by " << stopSignal::name(signal) << " at t = " << run_->time()
            << " s (the particles module has no restart); wrote " << (dir/"summary.json") << nl << endl;
        return;
    }
    Info<< nl << "Collisions: " << label(run_->stats().collisions())
        << ", dissipated energy: " << run_->stats().dissipation.total() << " J" << nl
        << "Wrote " << (dir/"summary.json") << nl << endl;
}

} // End namespace Foam
