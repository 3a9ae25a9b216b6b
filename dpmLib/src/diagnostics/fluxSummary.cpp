// The summary's particle inflow and outflow figures.
#include "dpm/diagnostics/fluxSummary.hpp"

namespace dpm {

template<int D>
void addFluxSummary(Summary& s, const Simulation<D>& sim)
{
    if (!sim.hasFluxRules()) return;
    const ParticleFlux& in = sim.inflow();
    const ParticleFlux& out = sim.outflow();
    s.add("particlesIn", in.count);
    s.add("particlesOut", out.count);
    s.add("massIn", in.mass);
    s.add("massOut", out.mass);
    s.add("energyIn", in.energy());
    s.add("energyOut", out.energy());
    if (!sim.fluxRules()->recycles()) return;
    s.add("particlesOwed", sim.fluxRules()->owed());
    s.add("particlesOwedMost", sim.fluxRules()->owedMost());
}

template void addFluxSummary(Summary&, const Simulation<2>&);
template void addFluxSummary(Summary&, const Simulation<3>&);

} // namespace dpm
