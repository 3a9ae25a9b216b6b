// A particle simulation: particles, their particle model and external forces advanced DT by DT.
#pragma once
#include "dpm/core/externalForce.hpp"
#include "dpm/core/initialParticles.hpp"
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"
#include "dpm/core/state.hpp"
#include "dpm/flux/fluxRules.hpp"
#include "dpm/models/modelChoice.hpp"
#include "dpm/models/particleModel.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- Throw a dpm::Error naming the setting if any value is out of its range.
void checkSettings(const Settings& s);

//- Energies of the particle phase at one instant.
struct EnergySnapshot
{
    double kinetic = 0, rotational = 0, potential = 0;
    double elastic = 0;     //- stored in contact springs (soft spheres; 0 for hard spheres)
};

//- What particles brought into the domain or took out of it, summed over the run: number,
//  mass, momentum and energies (kinetic, rotational, potential -m g.r) at the exchange.
struct ParticleFlux
{
    double count = 0, mass = 0, kinetic = 0, rotational = 0, potential = 0;
    std::array<double, 3> momentum{};
    double energy() const { return kinetic + rotational + potential; }
};

//- Each step (section 2.2): the external forces change all velocities explicitly
//  (eq. 2.34, first order), then the particle model moves the particles over DT with
//  their collisions (the event engine for hardSphere).
template<int D>
class Simulation
{
public:
    Simulation(const Settings& s, ParticleStore<D> particles, double startTime = 0.0);
    //- The model holds the particles by reference: a simulation stays where it is made.
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    void step();
    //- Advance the clock by DT keeping every particle where it is, at rest (a frozen bed).
    void hold();
    double time() const { return time_; }
    const Settings& settings() const { return s_; }
    ParticleStore<D>& particles() { return p_; }
    const ParticleStore<D>& particles() const { return p_; }
    const EngineStats& stats() const { return model_->stats(); }
    ParticleModel<D>& model() { return *model_; }
    const ParticleModel<D>& model() const { return *model_; }
    //- What particleModel auto chose, at the start or the last restart (nullptr: a model by name).
    const ModelChoice* modelChoice() const { return choice_.scene.empty() ? nullptr : &choice_; }
    //- Work done by external forces so far.
    double externalWork() const { return externalWork_; }
    //- Work and momentum each external force gave the particles so far, by role.
    const KickResult& forceTotals(ForceRole role) const;
    //- Roles of the external forces, in the order they are applied.
    std::vector<ForceRole> forceRoles() const;
    //- The force of a role, or nullptr when the simulation has none.
    const ExternalForce<D>* force(ForceRole role) const;
    EnergySnapshot energies() const;
    //- Everything a restart needs to continue bit-identically: particles, clock (start
    //  time and step count), engine counters and dissipation, work and impulse of each
    //  force. Names start with `prefix`.
    void save(StateSink& w, const std::string& prefix = "sim.") const;
    //- Replace the state by a saved one (same settings and forces added in the same
    //  order); the engine is rebuilt around the restored particles.
    //  A state of another dimension, or whose particles are not of the case's species
    //  (diameter, density), is refused.
    void restore(const StateSource& r, const std::string& prefix = "sim.");
    //- Between steps (particle inflow and outflow, docs/design/particleFlux.md): drop the
    //  particles flagged in `leave` (one flag per particle; the rest keep their order), then
    //  append `arrive` at the present time with fresh ids, checked for overlaps and the
    //  domain; the model is rebuilt around the new store (ParticleModel::reseat), its
    //  counters and dissipation kept. inflow() and outflow() sum what came and went.
    void exchange(const std::vector<char>& leave, const ParticleStore<D>& arrive);
    const ParticleFlux& inflow() const { return inflow_; }
    const ParticleFlux& outflow() const { return outflow_; }
    //- Whether the case has inflow or outflow rules (Settings::fluxRules).
    bool hasFluxRules() const { return rules_ != nullptr; }
    const FluxRules<D>* fluxRules() const { return rules_.get(); }
    //- Add a force applied with the others at the start of every step; returns it.
    ExternalForce<D>& addForce(std::unique_ptr<ExternalForce<D>> force);

private:
    void checkSpecies(const ParticleStore<D>& p, const std::string& path) const;
    void saveFlux(StateSink& w, const std::string& prefix) const;
    void restoreFlux(const StateSource& r, const std::string& prefix);
    Settings s_;
    ParticleStore<D> p_;
    std::unique_ptr<ParticleModel<D>> model_;
    //- particleModel auto: the settings as read (auto) and what was chosen from them
    Settings autoBase_;
    ModelChoice choice_;
    void chooseModel();
    std::vector<std::unique_ptr<ExternalForce<D>>> forces_;
    std::vector<KickResult> forceTotals_;
    double time_, startTime_;
    long steps_ = 0;
    double externalWork_ = 0;
    ParticleFlux inflow_, outflow_;
    std::unique_ptr<FluxRules<D>> rules_;    //- inflow and outflow rules; none: a fixed set of particles
    long exchangeSteps_ = 0;                //- steps between their exchanges
    std::int64_t nextId_ = 0;               //- the id the next arriving particle gets
};

//- Whether rotation must be modelled: only when some friction coefficient is non-zero.
bool needsRotation(const Settings& s);

} // namespace dpm
