// Uniform acceleration (gravity, constant body force) kicks.
#include "dpm/core/externalForce.hpp"

namespace dpm {

std::string roleName(ForceRole role)
{
    switch (role)
    {
        case ForceRole::gravity: return "gravity";
        case ForceRole::externalAcceleration: return "externalAcceleration";
        case ForceRole::drag: return "drag";
        case ForceRole::pressureGradient: return "pressureGradient";
    }
    return "unknown";
}

template<int D>
KickResult UniformAcceleration<D>::kick(ParticleStore<D>& p, double dt) const
{
    KickResult k;
    for (int d = 0; d < D; ++d)
    {
        if (a_[d] == 0.0) continue;
        const double dv = a_[d]*dt;
        auto& v = p.v[d];
        double mass = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            k.work += p.mass[i]*dv*(v[i] + 0.5*dv);
            mass += p.mass[i];
            v[i] += dv;
        }
        k.impulse[d] = mass*dv;
    }
    return k;
}

template<int D>
KickResult ParticleAcceleration<D>::kick(ParticleStore<D>& p, double dt) const
{
    KickResult k;
    for (int d = 0; d < D; ++d)
    {
        if (a[d].size() != p.size()) continue;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double dv = a[d][i]*dt;
            k.work += p.mass[i]*dv*(p.v[d][i] + 0.5*dv);
            k.impulse[d] += p.mass[i]*dv;
            p.v[d][i] += dv;
        }
    }
    return k;
}

template class ParticleAcceleration<2>;
template class ParticleAcceleration<3>;
template class UniformAcceleration<2>;
template class UniformAcceleration<3>;

} // namespace dpm
