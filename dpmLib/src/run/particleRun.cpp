// Particle-only runs: dimension dispatch, particle set-up and the run summary.
#include "dpm/run/particleRun.hpp"
#include "dpm/core/error.hpp"
#include "dpm/diagnostics/choiceSummary.hpp"
#include "dpm/diagnostics/fluxSummary.hpp"

namespace dpm {

namespace {

template<int D>
class RunOf final : public ParticleRun
{
public:
    RunOf(const Settings& s, const InitialFill& fill)
    :
        sim_(s, fill.type == InitialFill::Type::list
                    ? listedParticles<D>(s, fill, needsRotation(s))
                    : generateParticles<D>(s, fill, needsRotation(s)))
    {}
    void step() override
    {
        sim_.step();
        if (diagnostics_) diagnostics_->sample(nullptr);
    }
    void startDiagnostics(const DiagnosticsSettings& s, const std::string& dir) override
    {
        diagnostics_ = std::make_unique<Diagnostics<D>>(s, sim_, nullptr, dir);
        diagnostics_->openOutput();
    }
    void writeParticles() override { if (diagnostics_) diagnostics_->writeParticles(); }
    void addDiagnostics(Summary& s) const override
    {
        addFluxSummary(s, sim_);
        if (diagnostics_) diagnostics_->addTo(s);
    }
    std::string modelType() const override { return sim_.model().type(); }
    std::string modelDescription() const override { return sim_.model().description(); }
    const ModelChoice* modelChoice() const override { return sim_.modelChoice(); }
    std::vector<std::pair<std::string, double>> modelFigures() const override { return sim_.model().figures(); }
    double time() const override { return sim_.time(); }
    std::size_t nParticles() const override { return sim_.particles().size(); }
    const EngineStats& stats() const override { return sim_.stats(); }
    EnergySnapshot energies() const override { return sim_.energies(); }
    double externalWork() const override { return sim_.externalWork(); }
    double granularTemperature() const override
    {
        const auto& p = sim_.particles();
        double M = 0, s2 = 0;
        std::array<double, D> mv{};
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            M += p.mass[i];
            for (int d = 0; d < D; ++d) { mv[d] += p.mass[i]*p.v[d][i]; s2 += p.mass[i]*p.v[d][i]*p.v[d][i]; }
        }
        if (M == 0) return 0;
        for (int d = 0; d < D; ++d) s2 -= mv[d]*mv[d]/M;
        return s2/(D*M);
    }

private:
    Simulation<D> sim_;
    std::unique_ptr<Diagnostics<D>> diagnostics_;
};

} // namespace

std::unique_ptr<ParticleRun> makeParticleRun(const Settings& s, const InitialFill& fill)
{
    checkSettings(s);
    if (fill.species < 0 || fill.species >= static_cast<int>(s.species.size()))
        throw Error("initialParticles: unknown species");
    if (s.domain.dimension == 2) return std::make_unique<RunOf<2>>(s, fill);
    return std::make_unique<RunOf<3>>(s, fill);
}

RunStart runStart(const ParticleRun& run)
{
    return RunStart{run.energies(), run.granularTemperature(), run.time()};
}

Summary runSummary(const ParticleRun& run, const RunStart& start, double wallTime)
{
    const EngineStats& st = run.stats();
    const EnergySnapshot end = run.energies();
    const double simulated = run.time() - start.startTime;
    const auto n = static_cast<long long>(run.nParticles());
    Summary s;
    s.add("nParticles", n);
    s.add("particleModel", run.modelType());
    addChoiceSummary(s, run.modelChoice());
    for (const auto& [name, value] : run.modelFigures()) s.add("model_" + name, value);
    s.add("simulatedTime", simulated);
    s.add("steps", static_cast<long long>(st.steps));
    s.add("wallTime", wallTime);
    s.add("collisions", static_cast<long long>(st.collisions()));
    s.add("particleParticleCollisions", static_cast<long long>(st.particleCollisions));
    s.add("particleWallCollisions", static_cast<long long>(st.wallCollisions));
    s.add("collisionsPerWallSecond", wallTime > 0 ? st.collisions()/wallTime : 0.0);
    s.add("tcElasticCollisions", static_cast<long long>(st.tcElasticCollisions));
    s.add("collisionFrequencyPerParticle",
          simulated > 0 && n > 0 ? 2.0*st.particleCollisions/(simulated*n) : 0.0);
    s.add("maxCollisionsInStep", static_cast<long long>(st.maxCollisionsInStep));
    s.add("meanCollisionsPerStep", st.steps > 0 ? static_cast<double>(st.collisions())/st.steps : 0.0);
    s.add("kineticEnergyStart", start.energy.kinetic);
    s.add("kineticEnergyEnd", end.kinetic);
    s.add("rotationalEnergyStart", start.energy.rotational);
    s.add("rotationalEnergyEnd", end.rotational);
    s.add("potentialEnergyStart", start.energy.potential);
    s.add("potentialEnergyEnd", end.potential);
    s.add("granularTemperatureStart", start.granularTemperature);
    s.add("granularTemperatureEnd", run.granularTemperature());
    s.add("externalWork", run.externalWork());
    s.add("dissipatedEnergy", st.dissipation.total());
    s.add("dissipatedParticleNormal", st.dissipation.particleNormal);
    s.add("dissipatedParticleTangential", st.dissipation.particleTangential);
    s.add("dissipatedWallNormal", st.dissipation.wallNormal);
    s.add("dissipatedWallTangential", st.dissipation.wallTangential);
    s.add("staleEvents", static_cast<long long>(st.staleEvents));
    s.add("neighbourListBuilds", static_cast<long long>(st.listBuilds));
    s.add("forcedNeighbourListBuilds", static_cast<long long>(st.forcedListBuilds));
    s.add("predictWallTime", st.predictSeconds);
    s.add("neighbourListWallTime", st.listSeconds);
    s.add("eventWallTime", st.eventSeconds);
    run.addDiagnostics(s);
    return s;
}

} // namespace dpm
