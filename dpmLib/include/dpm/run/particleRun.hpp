// Dimension-independent handle on a particle-only run and its summary (used by dpmRun).
#pragma once
#include "dpm/diagnostics/diagnostics.hpp"
#include "dpm/engine/engineStats.hpp"
#include "dpm/core/settings.hpp"
#include "dpm/models/simulation.hpp"
#include "dpm/io/summary.hpp"

#include <memory>

namespace dpm {

class ParticleRun
{
public:
    virtual ~ParticleRun() = default;
    virtual void step() = 0;
    virtual double time() const = 0;
    virtual std::size_t nParticles() const = 0;
    virtual const EngineStats& stats() const = 0;
    virtual EnergySnapshot energies() const = 0;
    virtual double externalWork() const = 0;
    //- Granular temperature: mass-weighted <|v - <v>|^2> / dimension.
    virtual double granularTemperature() const = 0;
    //- Switch on the diagnostics (output under `dir`); sampled after every step().
    virtual void startDiagnostics(const DiagnosticsSettings& s, const std::string& dir) = 0;
    //- The particle snapshot (at a write time), if particleOutput is on.
    virtual void writeParticles() = 0;
    virtual void addDiagnostics(Summary& s) const = 0;
    //- The particle model that runs (its name, its start-up line and summary figures).
    virtual std::string modelType() const = 0;
    virtual std::string modelDescription() const = 0;
    //- What particleModel auto chose (nullptr: a model by name).
    virtual const ModelChoice* modelChoice() const = 0;
    virtual std::vector<std::pair<std::string, double>> modelFigures() const = 0;
};

//- Build the particles InitialFill describes (validated) and a simulation of them.
std::unique_ptr<ParticleRun> makeParticleRun(const Settings& s, const InitialFill& fill);

//- Energies and counters at the start of a run, for the summary.
struct RunStart
{
    EnergySnapshot energy;
    double granularTemperature = 0;
    double startTime = 0;
};

RunStart runStart(const ParticleRun& run);

//- nParticles, simulatedTime, wallTime, collisions, energies at start and end,
//  dissipation split by partner and component, counters of the engine.
Summary runSummary(const ParticleRun& run, const RunStart& start, double wallTime);

} // namespace dpm
