// The particle-only solver module: hard (or soft) spheres without gas, one DT of dpmLib per time step.
#ifndef particles_H
#define particles_H

#include <ctime>
#include "solverModule.H"
#include "IOdictionary.H"
#include "clockTime.H"
#include "uniformDimensionedFields.H"
#include "progressMeter.H"

#include "dpm/run/particleRun.hpp"

#include <memory>

namespace Foam
{

/*---------------------------------------------------------------------------*\
Class
    Foam::particles

Description
    `solver particles;`: granular gases, settling beds, periodic boxes. Reads
    constant/dpmProperties and constant/g, takes deltaT, startTime and endTime
    from system/controlDict; each time step is one DT of the particle model
    (postSolve). There is no gas, so no mesh and no corrector phases; there is no
    restart, so write() writes no fields (at write times OpenFOAM's function
    objects leave only their uniform/functionObjects state, and a start from
    such a directory is refused): postProcessing/summary.json and the particle
    files are written at the end.

\*---------------------------------------------------------------------------*/

class particles : public solverModule
{
public:
    TypeName("particles");

    explicit particles(Time& runTime);

    void postSolve() override;
    //- Nothing at write times: the particles module has no restart
    void write() override {}
    void end(int signal) override;

private:
    IOdictionary dpmProperties_;
    uniformDimensionedVectorField g_;
    std::unique_ptr<dpm::ParticleRun> run_;
    dpm::RunStart start_;
    clockTime clock_;
    std::clock_t cpuStart_ = 0;             //- the process's CPU time when the steps start
    progressMeter progress_;
};

} // End namespace Foam

#endif
