// Uniform acceleration (gravity, constant body force) kicks.
#include "dpm/externalForce.hpp"

namespace dpm {

template<int D>
double UniformAcceleration<D>::kick(ParticleStore<D>& p, double dt) const
{
    double work = 0;
    for (int d = 0; d < D; ++d)
    {
        if (a_[d] == 0.0) continue;
        const double dv = a_[d]*dt;
        auto& v = p.v[d];
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            work += p.mass[i]*dv*(v[i] + 0.5*dv);
            v[i] += dv;
        }
    }
    return work;
}

template<int D>
double ParticleAcceleration<D>::kick(ParticleStore<D>& p, double dt) const
{
    double work = 0;
    for (int d = 0; d < D; ++d)
    {
        if (a[d].size() != p.size()) continue;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double dv = a[d][i]*dt;
            work += p.mass[i]*dv*(p.v[d][i] + 0.5*dv);
            p.v[d][i] += dv;
        }
    }
    return work;
}

template class ParticleAcceleration<2>;
template class ParticleAcceleration<3>;
template class UniformAcceleration<2>;
template class UniformAcceleration<3>;

} // namespace dpm
