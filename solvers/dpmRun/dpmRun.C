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
#include "dpm/core/error.hpp"
#include "dpm/run/particleRun.hpp"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("Particle-only hard-sphere (event-driven) simulation");
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary dpmProperties
    (
        IOobject("dpmProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    uniformDimensionedVectorField g
    (
        IOobject("g", runTime.constant(), runTime, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
        dimensionedVector(dimAcceleration, Zero)
    );

    const dpm::Settings settings =
        dpmDictionary::readSettings(dpmProperties, g.value(), runTime.deltaTValue());
    const dpm::InitialFill fill = dpmDictionary::readInitialFill(dpmProperties, settings);
    const dpm::DiagnosticsSettings diagnostics = dpmDictionary::readDiagnostics(dpmProperties);
    const scalar progressInterval = dpmDictionary::readProgressInterval(dpmProperties);

    const label nSteps =
        std::llround((runTime.endTime().value() - runTime.startTime().value())/runTime.deltaTValue());

    try
    {
        auto run = dpm::makeParticleRun(settings, fill);
        run->startDiagnostics(diagnostics, runTime.globalPath()/"postProcessing");
        const dpm::RunStart start = dpm::runStart(*run);
        Info<< "Particle model: " << run->modelDescription().c_str() << nl
            << "Particles: " << label(run->nParticles()) << ", steps: " << nSteps << nl << endl;

        clockTime clock;
        scalar lastReport = 0;
        for (label k = 0; k < nSteps; ++k)
        {
            run->step();
            const scalar wall = clock.elapsedTime();
            if (wall - lastReport >= progressInterval || k + 1 == nSteps)
            {
                lastReport = wall;
                Info<< "Time = " << run->time() << "  wall = " << wall << " s  left ~ "
                    << wall/(k + 1)*(nSteps - k - 1) << " s  collisions/s = "
                    << run->stats().collisions()/max(wall, SMALL) << endl;
            }
        }

        const fileName dir(runTime.globalPath()/"postProcessing");
        mkDir(dir);
        run->writeParticles();
        dpm::runSummary(*run, start, clock.elapsedTime()).write(dir/"summary.json");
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
