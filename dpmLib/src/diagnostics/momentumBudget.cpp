// Momentum budget of the particle phase: snapshots and mean forces between them.
#include "dpm/diagnostics/momentumBudget.hpp"
#include "dpm/core/error.hpp"

namespace dpm {

template<int D>
MomentumSnapshot momentumSnapshot(const Simulation<D>& sim)
{
    MomentumSnapshot s;
    s.time = sim.time();
    for (const ForceRole role : sim.forceRoles()) s.forces.emplace_back(roleName(role), sim.forceTotals(role).impulse);
    s.walls = sim.stats().wallImpulse;
    const auto& p = sim.particles();
    for (int d = 0; d < D; ++d)
        for (std::size_t i = 0; i < p.size(); ++i) s.momentum[d] += p.mass[i]*p.v[d][i];
    return s;
}

Vector3 ForceBalance::wallsNormalTo(int d) const
{
    Vector3 f{};
    for (int k = 0; k < 3; ++k) f[k] = walls[2*d][k] + walls[2*d + 1][k];
    return f;
}

ForceBalance meanForces(const MomentumSnapshot& from, const MomentumSnapshot& to)
{
    if (!(to.time > from.time) || from.forces.size() > to.forces.size())
        throw Error("meanForces: the second snapshot must be later and have every force of the first");
    ForceBalance b;
    b.interval = to.time - from.time;
    const double inv = 1.0/b.interval;
    for (int k = 0; k < 3; ++k)
    {
        b.momentumRate[k] = (to.momentum[k] - from.momentum[k])*inv;
        b.residual[k] = b.momentumRate[k];
    }
    for (std::size_t f = 0; f < to.forces.size(); ++f)
    {
        Vector3 F{};
        for (int k = 0; k < 3; ++k)
        {
            const double before = f < from.forces.size() ? from.forces[f].second[k] : 0.0;
            F[k] = (to.forces[f].second[k] - before)*inv;
            b.residual[k] -= F[k];
        }
        b.forces.emplace_back(to.forces[f].first, F);
    }
    for (int w = 0; w < 6; ++w)
        for (int k = 0; k < 3; ++k)
        {
            b.walls[w][k] = (to.walls[w][k] - from.walls[w][k])*inv;
            b.residual[k] -= b.walls[w][k];
        }
    return b;
}

template MomentumSnapshot momentumSnapshot<2>(const Simulation<2>&);
template MomentumSnapshot momentumSnapshot<3>(const Simulation<3>&);

} // namespace dpm
