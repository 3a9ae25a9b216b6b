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

template class Simulation<2>;
template class Simulation<3>;

} // namespace dpm
