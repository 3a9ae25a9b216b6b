// Simulation: settings checks, the DT loop, energies.
#include "dpm/simulation.hpp"
#include "dpm/collision.hpp"
#include "dpm/error.hpp"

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
    checkSettings(s_);
#ifdef _OPENMP
    if (s_.nThreads > 0) omp_set_num_threads(s_.nThreads);
#endif
    p_.enableRotation(p_.rotating || needsRotation(s_));
    for (auto& t : p_.t) t = startTime;
    validateParticles(p_, Box<D>(s_.domain), "initial particles");
    auto nonZero = [](const std::array<double, 3>& a) { return a[0] != 0 || a[1] != 0 || a[2] != 0; };
    if (nonZero(s_.gravity))
        forces_.push_back(std::make_unique<UniformAcceleration<D>>("gravity", s_.gravity));
    if (nonZero(s_.externalAcceleration))
        forces_.push_back(std::make_unique<UniformAcceleration<D>>("externalAcceleration", s_.externalAcceleration));
    forceTotals_.resize(forces_.size());
    engine_ = makeEventEngine<D>(p_, s_, startTime);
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
    engine_->advanceTo(time_);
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
        if (f->name() == force->name()) throw Error("external force " + force->name() + " added twice");
    forces_.push_back(std::move(force));
    forceTotals_.emplace_back();
    return *forces_.back();
}

template<int D>
const KickResult& Simulation<D>::forceTotals(const std::string& name) const
{
    for (std::size_t k = 0; k < forces_.size(); ++k)
        if (forces_[k]->name() == name) return forceTotals_[k];
    static const KickResult none;
    return none;
}

template<int D>
std::vector<std::string> Simulation<D>::forceNames() const
{
    std::vector<std::string> names;
    for (const auto& f : forces_) names.push_back(f->name());
    return names;
}

template<int D>
EnergySnapshot Simulation<D>::energies() const
{
    EnergySnapshot e;
    e.kinetic = p_.kineticEnergy();
    e.rotational = p_.rotationalEnergy();
    for (std::size_t i = 0; i < p_.size(); ++i)
        for (int d = 0; d < D; ++d) e.potential -= p_.mass[i]*s_.gravity[d]*p_.r[d][i];
    return e;
}

namespace {

std::vector<double> statsValues(const EngineStats& st)
{
    std::vector<double> v{static_cast<double>(st.particleCollisions), static_cast<double>(st.wallCollisions),
        static_cast<double>(st.staleEvents), static_cast<double>(st.listBuilds),
        static_cast<double>(st.forcedListBuilds), static_cast<double>(st.steps),
        static_cast<double>(st.maxCollisionsInStep), static_cast<double>(st.pairPredictions),
        st.predictSeconds, st.listSeconds, st.eventSeconds, st.dissipation.particleNormal,
        st.dissipation.particleTangential, st.dissipation.wallNormal, st.dissipation.wallTangential};
    for (const auto& w : st.wallImpulse) v.insert(v.end(), w.begin(), w.end());
    return v;
}

EngineStats statsFrom(const std::vector<double>& v)
{
    if (v.size() != 15 + 18) throw Error("state file: engine statistics of the wrong length");
    EngineStats st;
    auto n = [&](int k) { return static_cast<std::int64_t>(v[k]); };
    st.particleCollisions = n(0); st.wallCollisions = n(1); st.staleEvents = n(2);
    st.listBuilds = n(3); st.forcedListBuilds = n(4); st.steps = n(5);
    st.maxCollisionsInStep = n(6); st.pairPredictions = n(7);
    st.predictSeconds = v[8]; st.listSeconds = v[9]; st.eventSeconds = v[10];
    st.dissipation = {v[11], v[12], v[13], v[14]};
    for (int w = 0; w < 6; ++w) for (int k = 0; k < 3; ++k) st.wallImpulse[w][k] = v[15 + 3*w + k];
    return st;
}

} // namespace

template<int D>
void Simulation<D>::save(StateWriter& w, const std::string& prefix) const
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
    w.put(prefix + "clock", {startTime_, static_cast<double>(steps_), time_, externalWork_,
                             p_.rotating ? 1.0 : 0.0});
    w.put(prefix + "engine", statsValues(engine_->stats()));
    std::vector<double> totals;
    for (const KickResult& k : forceTotals_) { totals.push_back(k.work); totals.insert(totals.end(), k.impulse.begin(), k.impulse.end()); }
    w.put(prefix + "forces", totals);
}

template<int D>
void Simulation<D>::restore(const StateReader& r, const std::string& prefix)
{
    const std::vector<double> clock = r.get(prefix + "clock");
    if (clock.size() != 5) throw Error("state file " + r.path() + ": " + prefix + "clock of the wrong length");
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
    p.rotating = clock[4] != 0;
    for (std::size_t k = 0; k < p.omega.size(); ++k)
        p.omega[k] = p.rotating ? r.get(prefix + "omega" + std::to_string(k)) : std::vector<double>{};
    const std::vector<double> totals = r.get(prefix + "forces");
    if (totals.size() != 4*forces_.size())
        throw Error("state file " + r.path() + ": saved with another set of external forces");
    p_ = std::move(p);
    validateParticles(p_, Box<D>(s_.domain), "restart particles");
    startTime_ = clock[0];
    steps_ = static_cast<long>(clock[1]);
    time_ = clock[2];
    externalWork_ = clock[3];
    for (std::size_t k = 0; k < forces_.size(); ++k)
        forceTotals_[k] = {totals[4*k], {totals[4*k + 1], totals[4*k + 2], totals[4*k + 3]}};
    engine_ = makeEventEngine<D>(p_, s_, time_);
    engine_->setStats(statsFrom(r.get(prefix + "engine")));
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace dpm
