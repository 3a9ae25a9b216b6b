// Energy budget of the particle phase: eqs. 2.57-2.64 from force work and dissipation.
#include "dpm/energyBudget.hpp"
#include "dpm/error.hpp"

namespace dpm {

namespace {

Dissipation minus(const Dissipation& a, const Dissipation& b)
{
    return {a.particleNormal - b.particleNormal, a.particleTangential - b.particleTangential,
            a.wallNormal - b.wallNormal, a.wallTangential - b.wallTangential};
}

bool isNamedForce(const std::string& name)
{
    return name == "gravity" || name == "drag" || name == "pressureGradient";
}

} // namespace

template<int D>
EnergyBudget<D>::EnergyBudget(const Simulation<D>& sim)
:
    sim_(sim), start_(sim.energies()), dissipatedStart_(sim.stats().dissipation),
    gravityStart_(workOf("gravity")), dragStart_(workOf("drag")),
    buoyancyStart_(workOf("pressureGradient")), otherStart_(otherWork())
{}

template<int D>
double EnergyBudget<D>::otherWork() const
{
    double w = 0;
    for (const std::string& name : sim_.forceNames())
        if (!isNamedForce(name)) w += workOf(name);
    return w;
}

template<int D>
EnergyBudgetRow EnergyBudget<D>::now() const
{
    EnergyBudgetRow r;
    const EnergySnapshot e = sim_.energies();
    r.time = sim_.time();
    r.kinetic = e.kinetic;
    r.rotational = e.rotational;
    r.potential = e.potential;
    r.potentialKicks = start_.potential - (workOf("gravity") - gravityStart_);
    r.dissipated = minus(sim_.stats().dissipation, dissipatedStart_);
    r.drag = workOf("drag") - dragStart_;
    r.buoyancy = workOf("pressureGradient") - buoyancyStart_;
    r.otherWork = otherWork() - otherStart_;
    r.initialTotal = start_.potential + start_.kinetic + start_.rotational;
    const double dsp = r.dissipated.total();
    const double residual = r.potentialKicks + r.kinetic + r.rotational + dsp - r.drag - r.buoyancy
                          - r.otherWork - r.initialTotal;
    const double den = r.denominator();
    if (den != 0)
    {
        r.closureError = residual/den;
        r.splittingError = (r.potential - r.potentialKicks)/den;
        r.fKin = r.kinetic/den;
        r.fRot = r.rotational/den;
        r.fPot = r.potentialKicks/den;
        r.fDsp = dsp/den;
    }
    return r;
}

template<int D>
std::vector<std::string> EnergyBudget<D>::columns()
{
    return {"time", "Ekin", "Erot", "Epot", "EpotKicks", "Edsp", "EdspParticleNormal",
            "EdspParticleTangential", "EdspWallNormal", "EdspWallTangential", "Edrag", "Ebuoy",
            "Eother", "closureError", "splittingError", "fKin", "fRot", "fPot", "fDsp"};
}

template<int D>
std::vector<double> EnergyBudget<D>::values(const EnergyBudgetRow& r)
{
    const Dissipation& d = r.dissipated;
    return {r.time, r.kinetic, r.rotational, r.potential, r.potentialKicks, d.total(),
            d.particleNormal, d.particleTangential, d.wallNormal, d.wallTangential, r.drag,
            r.buoyancy, r.otherWork, r.closureError, r.splittingError, r.fKin, r.fRot, r.fPot, r.fDsp};
}

template<int D>
void EnergyBudget<D>::save(StateWriter& w, const std::string& prefix) const
{
    const Dissipation& d = dissipatedStart_;
    w.put(prefix + "start", {start_.kinetic, start_.rotational, start_.potential, d.particleNormal,
                             d.particleTangential, d.wallNormal, d.wallTangential, gravityStart_,
                             dragStart_, buoyancyStart_, otherStart_});
}

template<int D>
void EnergyBudget<D>::restore(const StateReader& r, const std::string& prefix)
{
    const std::vector<double> v = r.get(prefix + "start");
    if (v.size() != 11) throw Error("state file " + r.path() + ": " + prefix + "start of the wrong length");
    start_ = {v[0], v[1], v[2]};
    dissipatedStart_ = {v[3], v[4], v[5], v[6]};
    gravityStart_ = v[7];
    dragStart_ = v[8];
    buoyancyStart_ = v[9];
    otherStart_ = v[10];
}

template class EnergyBudget<2>;
template class EnergyBudget<3>;

} // namespace dpm
