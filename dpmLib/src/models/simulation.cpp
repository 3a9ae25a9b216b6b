// Simulation: settings checks, the DT loop, energies.
#include "dpm/models/simulation.hpp"
#include "dpm/engine/collision.hpp"
#include "dpm/core/box.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dpm {

namespace {

void require(bool ok, const std::string& what)
{
    if (!ok) throw Error(what);
}

} // namespace

bool needsRotation(const Settings& s)
{
    return s.particleParticle.mu > 0.0 || s.particleWall.mu > 0.0;
}

void checkSettings(const Settings& s)
{
    const auto& dom = s.domain;
    require(dom.dimension == 2 || dom.dimension == 3, "dimension must be 2 or 3");
    for (int d = 0; d < dom.dimension; ++d)
        require(dom.hi[d] > dom.lo[d], "domain: hi must exceed lo in every direction");
    require(!s.species.empty(), "at least one particle species is needed");
    for (const auto& sp : s.species)
    {
        require(sp.radius > 0.0, "species " + sp.name + ": radius must be > 0");
        require(sp.density > 0.0, "species " + sp.name + ": density must be > 0");
    }
    checkCoefficients(s.particleParticle, "particleParticle");
    checkCoefficients(s.particleWall, "particleWall");
    require(s.minco >= 0.0, "minco must be >= 0");
    require(s.tcContactDuration >= 0.0, "the TC model's contactDuration must be >= 0");
    require(s.tcContactDuration == 0.0 || s.particleModel == "hardSphere",
            "collision.tcModel applies to particleModel hardSphere (a soft contact lasts its contact time already)");
    require(s.neighbourList.skin > 0.0,
            "neighbourList skin must be > 0: a list holding only touching pairs cannot see any collision coming");
    require(s.neighbourList.updateInterval > 0.0, "neighbourList updateInterval must be > 0");
    require(s.deltaT > 0.0, "deltaT must be > 0");
    require(s.maxCollisionsPerParticleStep > 0.0, "maxCollisionsPerParticleStep must be > 0");
}

template<int D>
Simulation<D>::Simulation(const Settings& s, ParticleStore<D> particles, double startTime)
:
    s_(s), p_(std::move(particles)), time_(startTime), startTime_(startTime)
{
    if (s_.particleModel == "auto")
    {
        autoBase_ = s_;
        chooseModel();
    }
    checkSettings(s_);
#ifdef _OPENMP
    if (s_.nThreads > 0) omp_set_num_threads(s_.nThreads);
#endif
    p_.enableRotation(p_.rotating || needsRotation(s_));
    for (auto& t : p_.t) t = startTime;
    validateParticles(p_, Box<D>(s_.domain), "initial particles");
    auto nonZero = [](const std::array<double, 3>& a) { return a[0] != 0 || a[1] != 0 || a[2] != 0; };
    if (nonZero(s_.gravity))
        forces_.push_back(std::make_unique<UniformAcceleration<D>>(ForceRole::gravity, s_.gravity));
    if (nonZero(s_.externalAcceleration))
        forces_.push_back(std::make_unique<UniformAcceleration<D>>(ForceRole::externalAcceleration, s_.externalAcceleration));
    forceTotals_.resize(forces_.size());
    for (std::int64_t id : p_.id) nextId_ = std::max(nextId_, id + 1);
    model_ = makeParticleModel<D>(p_, s_, startTime);
    if (!s_.fluxRules.empty())
    {
        require(s_.particleModel == "hardSphere", "particle inflow and outflow (particleFlux) need particleModel hardSphere:"
                " particleModel " + s_.particleModel + " cannot take particles in or out yet");
        rules_ = std::make_unique<FluxRules<D>>(s_);
        exchangeSteps_ = std::max(1L, std::lround(rules_->interval()/s_.deltaT));
    }
}

//- particleModel auto: from the particles now (the fill, or a restored state) and the gas the
//  application describes, the cheapest measured choice within the accuracy (modelChoice.hpp).
template<int D>
void Simulation<D>::chooseModel()
{
    SceneIndicators in = particleIndicators(p_, autoBase_);
    in.gas = autoBase_.autoModel.gas;
    in.uOverUmf = autoBase_.autoModel.uOverUmf;
    in.particleFlux = !autoBase_.fluxRules.empty();
    choice_ = dpm::chooseModel(parseModelChoices(builtInModelChoices()), in, autoBase_.autoModel.accuracy);
    s_ = autoBase_;
    applyChoice(s_, choice_.row);
}

template<int D>
void Simulation<D>::step()
{
    for (std::size_t k = 0; k < forces_.size(); ++k)
    {
        const KickResult r = forces_[k]->kick(p_, s_.deltaT);
        externalWork_ += r.work;
        forceTotals_[k].work += r.work;
        for (int d = 0; d < 3; ++d) forceTotals_[k].impulse[d] += r.impulse[d];
    }
    ++steps_;
    time_ = startTime_ + static_cast<double>(steps_)*s_.deltaT;   // no drift from summing DT
    model_->advanceTo(time_);
    if (rules_ && steps_ % exchangeSteps_ == 0)
    {
        const std::vector<char> leave = rules_->leaving(p_, time_);
        exchange(leave, rules_->arriving(p_, time_, leave));
    }
}

template<int D>
void Simulation<D>::hold()
{
    ++steps_;
    time_ = startTime_ + static_cast<double>(steps_)*s_.deltaT;
    for (auto& t : p_.t) t = time_;
    for (auto& v : p_.v) std::fill(v.begin(), v.end(), 0.0);
}

template<int D>
ExternalForce<D>& Simulation<D>::addForce(std::unique_ptr<ExternalForce<D>> force)
{
    for (const auto& f : forces_)
        if (f->role() == force->role()) throw Error("external force " + force->name() + " added twice");
    forces_.push_back(std::move(force));
    forceTotals_.emplace_back();
    return *forces_.back();
}

template<int D>
const KickResult& Simulation<D>::forceTotals(ForceRole role) const
{
    for (std::size_t k = 0; k < forces_.size(); ++k)
        if (forces_[k]->role() == role) return forceTotals_[k];
    static const KickResult none;
    return none;
}

template<int D>
const ExternalForce<D>* Simulation<D>::force(ForceRole role) const
{
    for (const auto& f : forces_)
        if (f->role() == role) return f.get();
    return nullptr;
}

template<int D>
std::vector<ForceRole> Simulation<D>::forceRoles() const
{
    std::vector<ForceRole> roles;
    for (const auto& f : forces_) roles.push_back(f->role());
    return roles;
}

template<int D>
EnergySnapshot Simulation<D>::energies() const
{
    EnergySnapshot e;
    e.kinetic = p_.kineticEnergy();
    e.rotational = p_.rotationalEnergy();
    e.elastic = model_->storedEnergy();
    for (std::size_t i = 0; i < p_.size(); ++i)
        for (int d = 0; d < D; ++d) e.potential -= p_.mass[i]*s_.gravity[d]*p_.r[d][i];
    return e;
}

//- Clock, particles (one entry per array), the model's own state, and per force
//  (by role) its work and impulse: prefix + "force." + role + ".work" / ".impulse".
template<int D>
void Simulation<D>::save(StateSink& w, const std::string& prefix) const
{
    for (int d = 0; d < D; ++d)
    {
        w.put(prefix + "r" + std::to_string(d), p_.r[d]);
        w.put(prefix + "v" + std::to_string(d), p_.v[d]);
    }
    for (std::size_t k = 0; k < p_.omega.size(); ++k) w.put(prefix + "omega" + std::to_string(k), p_.omega[k]);
    w.put(prefix + "radius", p_.radius);
    w.put(prefix + "mass", p_.mass);
    w.put(prefix + "invMass", p_.invMass);
    w.put(prefix + "inertia", p_.inertia);
    w.put(prefix + "t", p_.t);
    w.putInts(prefix + "id", p_.id);
    w.putInts(prefix + "species", std::vector<std::int64_t>(p_.species.begin(), p_.species.end()));
    w.put(prefix + "clock.startTime", startTime_);
    w.putInts(prefix + "clock.steps", {steps_});
    w.put(prefix + "clock.time", time_);
    w.put(prefix + "externalWork", externalWork_);
    w.putInts(prefix + "rotating", {p_.rotating ? 1 : 0});
    w.putInts(prefix + "model." + model_->type(), {1});
    model_->save(w, prefix + "model.");
    for (std::size_t k = 0; k < forces_.size(); ++k)
    {
        const std::string f = prefix + "force." + forces_[k]->name();
        w.put(f + ".work", forceTotals_[k].work);
        w.put(f + ".impulse", std::vector<double>(forceTotals_[k].impulse.begin(), forceTotals_[k].impulse.end()));
    }
    if (nextId_ != static_cast<std::int64_t>(p_.size()) || inflow_.count > 0 || outflow_.count > 0)
        saveFlux(w, prefix);                // a run without exchanges writes what it wrote before
    if (rules_) rules_->save(w, prefix);
}

namespace {

std::int64_t singleInt(const StateSource& r, const std::string& name)
{
    const std::vector<std::int64_t> v = r.ints(name);
    if (v.size() != 1) throw Error("state file " + r.path() + ": " + name + " is not a single value");
    return v[0];
}

} // namespace

template<int D>
void Simulation<D>::restore(const StateSource& r, const std::string& prefix)
{
    const std::string saved = savedParticleModel(r, prefix);
    if (!model_->restoresFrom(saved))
        throw Error("state file " + r.path() + " was not saved by particleModel " + model_->type()
                    + " (saved by particleModel " + (saved.empty() ? "none" : saved) + "), nor by one it continues"
                    + (saved == "softSphere" ? ": soft contacts overlap, a hard-sphere engine cannot start from them" : ""));
    // a state of the other dimension: 2-D has r0, r1; 3-D also r2
    if (D == 2 ? r.has(prefix + "r2") : !r.has(prefix + "r2") && r.has(prefix + "r1"))
        throw Error("state file " + r.path() + " was saved by a " + (D == 2 ? "3" : "2")
                    + "-D case; this case has dimension " + std::to_string(D));
    ParticleStore<D> p;
    p.radius = r.get(prefix + "radius");
    for (int d = 0; d < D; ++d)
    {
        p.r[d] = r.get(prefix + "r" + std::to_string(d));
        p.v[d] = r.get(prefix + "v" + std::to_string(d));
    }
    p.mass = r.get(prefix + "mass");
    p.invMass = r.get(prefix + "invMass");
    p.inertia = r.get(prefix + "inertia");
    p.t = r.get(prefix + "t");
    p.id = r.ints(prefix + "id");
    for (std::int64_t s : r.ints(prefix + "species")) p.species.push_back(static_cast<int>(s));
    checkSpecies(p, r.path());
    p.rotating = singleInt(r, prefix + "rotating") != 0;
    for (std::size_t k = 0; k < p.omega.size(); ++k)
        p.omega[k] = p.rotating ? r.get(prefix + "omega" + std::to_string(k)) : std::vector<double>{};
    std::vector<KickResult> totals(forces_.size());
    for (std::size_t k = 0; k < forces_.size(); ++k)
    {
        const std::string f = prefix + "force." + forces_[k]->name();
        if (!r.has(f + ".work"))
            throw Error("state file " + r.path() + ": saved without the external force " + forces_[k]->name());
        totals[k].work = r.scalar(f + ".work");
        const std::vector<double> impulse = r.get(f + ".impulse");
        if (impulse.size() != 3) throw Error("state file " + r.path() + ": " + f + ".impulse needs 3 values");
        for (int d = 0; d < 3; ++d) totals[k].impulse[d] = impulse[d];
    }
    p_ = std::move(p);
    if (!choice_.scene.empty())         // auto: choose again for the restored particles
    {
        chooseModel();
        checkSettings(s_);
        model_ = makeParticleModel<D>(p_, s_, r.scalar(prefix + "clock.time"));
    }
    validateParticles(p_, Box<D>(s_.domain), "restart particles", model_->overlapsAllowed());
    startTime_ = r.scalar(prefix + "clock.startTime");
    steps_ = static_cast<long>(singleInt(r, prefix + "clock.steps"));
    time_ = r.scalar(prefix + "clock.time");
    // A restart with another DT: the clock counts its steps from the restored time (with the
    // saved DT the saved time is startTime + steps DT exactly, and the clock is kept as it was)
    if (startTime_ + static_cast<double>(steps_)*s_.deltaT != time_)
    {
        startTime_ = time_;
        steps_ = 0;
    }
    externalWork_ = r.scalar(prefix + "externalWork");
    forceTotals_ = totals;
    restoreFlux(r, prefix);
    if (rules_) rules_->restore(r, prefix);
    model_->restore(r, prefix + "model.", time_);
}

//- Every restored particle belongs to a species of the case, with its diameter and density
//  (changed collision coefficients or gas settings are allowed; other particles are not).
template<int D>
void Simulation<D>::checkSpecies(const ParticleStore<D>& p, const std::string& path) const
{
    const std::size_t n = p.radius.size();
    if (p.species.size() != n || p.mass.size() != n || p.id.size() != n)
        throw Error("state file " + path + ": radius, mass, id and species hold different numbers of particles");
    for (std::size_t i = 0; i < n; ++i)
    {
        const int k = p.species[i];
        if (k < 0 || k >= static_cast<int>(s_.species.size()))
            throw Error("state file " + path + ": particle " + std::to_string(p.id[i]) + " is of species "
                        + std::to_string(k) + "; the case has " + std::to_string(s_.species.size())
                        + " (species in constant/dpmProperties)");
        const Species& sp = s_.species[k];
        const double m = sp.density*sphereVolumeOfRadius(sp.radius);
        if (std::abs(p.radius[i] - sp.radius) > 1e-12*sp.radius || std::abs(p.mass[i] - m) > 1e-12*m)
        {
            std::ostringstream os;
            os.precision(10);
            os << "state file " << path << ": particle " << p.id[i] << " has diameter " << 2*p.radius[i]
               << " m and mass " << p.mass[i] << " kg; species " << sp.name << " of constant/dpmProperties "
               << 2*sp.radius << " m and " << m << " kg (diameter " << 2*sp.radius << ", density "
               << sp.density << "): the state belongs to another case";
            throw Error(os.str());
        }
    }
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace dpm
