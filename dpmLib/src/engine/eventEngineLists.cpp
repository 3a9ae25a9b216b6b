// Event-driven engine: loading and storing particles, neighbour-list rebuilds, the displacement check, the overlap message.
#include "hardSphereEngine.hpp"
#include "dpm/core/error.hpp"

#include <cmath>
#include <sstream>

namespace dpm {

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::load()
{
    for (std::size_t i = 0; i < h_.size(); ++i)
    {
        Hot& h = h_[i];
        const int s = order_[i];
        for (int d = 0; d < D; ++d) { h.r[d] = p_.r[d][s]; h.v[d] = p_.v[d][s]; }
        h.t = p_.t[s];
        h.R = p_.radius[s];
        if constexpr (Rough) for (int c = 0; c < rotationComponents<D>; ++c) omega_[c][i] = p_.omega[c][s];
    }
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::store()
{
    for (std::size_t i = 0; i < h_.size(); ++i)
    {
        const Hot& h = h_[i];
        const int s = order_[i];
        for (int d = 0; d < D; ++d) { p_.r[d][s] = h.r[d]; p_.v[d][s] = h.v[d]; }
        p_.t[s] = h.t;
        if constexpr (Rough) for (int c = 0; c < rotationComponents<D>; ++c) p_.omega[c][s] = omega_[c][i];
    }
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::checkListDisplacement(double T) const
{
    const double limit2 = halfSkin2_;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        double dd = 0;
        for (int d = 0; d < D; ++d)
        {
            const double x = h_[i].at(d, T) - centre(i, d);
            dd += x*x;
        }
        if (dd > limit2)
        {
            std::ostringstream os;
            os << "neighbour list too small: particle " << p_.id[order_[i]] << " moved " << std::sqrt(dd)
               << " m since the last list update at t <= " << T << " s, more than skin/2 = "
               << std::sqrt(limit2) << " m, so collisions may have been missed. Increase "
               << "neighbourList skin, decrease updateInterval or set rebuildOnSkinExit yes";
            throw Error(os.str());
        }
    }
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::rebuildLists(double T)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (!buildRequested_ && !s_.neighbourList.rebuildOnSkinExit) checkListDisplacement(T);
    for (std::size_t i = 0; i < h_.size(); ++i)
        for (int d = 0; d < D; ++d) { centre(i, d) = h_[i].at(d, T); centres_[d][i] = centre(i, d); }
    nlist_.buildAll(centres_, radius_);
    buildRequested_ = false;
    ++stats_.listBuilds;
    stats_.listSeconds += secondsSince(t0);
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::overlapError(int i, int j, double T) const
{
    double rr = 0;
    for (int d = 0; d < D; ++d)
    {
        const double dx = box_.minImage(d, h_[i].at(d, T) - h_[j].at(d, T));
        rr += dx*dx;
    }
    const double sigma = h_[i].R + h_[j].R;
    std::ostringstream os;
    os << "particles " << p_.id[order_[i]] << " and " << p_.id[order_[j]] << " overlap at t = " << T
       << " s (centre distance " << std::sqrt(rr) << " m, contact distance " << sigma
       << " m): a collision was missed. Increase neighbourList skin or set rebuildOnSkinExit yes"
       << " (or check the initial particle positions)";
    throw Error(os.str());
}

// the members above for the four engines makeEventEngine (eventEngine.cpp) makes
#define DPM_EVENT_ENGINE_LISTS(D, Rough) \
    template void HardSphereEngine<D, Rough>::load(); \
    template void HardSphereEngine<D, Rough>::store(); \
    template void HardSphereEngine<D, Rough>::checkListDisplacement(double) const; \
    template void HardSphereEngine<D, Rough>::rebuildLists(double); \
    template void HardSphereEngine<D, Rough>::overlapError(int, int, double) const;
DPM_EVENT_ENGINE_LISTS(2, false)
DPM_EVENT_ENGINE_LISTS(2, true)
DPM_EVENT_ENGINE_LISTS(3, false)
DPM_EVENT_ENGINE_LISTS(3, true)
#undef DPM_EVENT_ENGINE_LISTS

} // namespace dpm
