// The engine's storage order: particles re-ordered along a Morton curve, and the TC model's memory in the caller's order.
#include "hardSphereEngine.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

namespace dpm {

namespace {

//- The low `bits` bits of k spread `stride` apart (bit b to bit stride b).
std::uint64_t spreadBits(std::uint64_t k, int bits, int stride)
{
    std::uint64_t out = 0;
    for (int b = 0; b < bits; ++b) out |= ((k >> b) & 1u) << (stride*b);
    return out;
}

} // namespace

// Neighbours in space become neighbours in memory: a collision's pair predictions then read
// a few cache lines that the previous collisions nearby have already brought in, instead of
// one line anywhere in the whole store (docs/benchmarks.md: cost per collision against N).
template<int D, bool Rough>
void HardSphereEngine<D, Rough>::reorder()
{
    const int n = static_cast<int>(p_.size());
    if (n < 2) return;
    constexpr int bits = D == 2 ? 31 : 21;
    const double cell = 2.0*maxRadius_ + s_.neighbourList.skin;
    std::vector<std::pair<std::uint64_t, int>> key(n);
    for (int s = 0; s < n; ++s)
    {
        std::uint64_t k = 0;
        for (int d = 0; d < D; ++d)
        {
            const double x = (p_.r[d][s] - box_.lo[d])/cell;
            const double c = std::clamp(std::floor(x), 0.0, double((1u << bits) - 1));
            k |= spreadBits(static_cast<std::uint64_t>(c), bits, D) << d;
        }
        key[s] = {k, s};
    }
    std::sort(key.begin(), key.end());
    std::vector<int> engineOf(n);
    for (int e = 0; e < n; ++e) engineOf[order_[e]] = e;
    // what persists across steps moves with the particles; the rest is remade each step
    auto permuted = [&](const auto& v)
    {
        std::decay_t<decltype(v)> out(v.size());
        for (int e = 0; e < n; ++e) out[e] = v[engineOf[key[e].second]];
        return out;
    };
    ev_ = permuted(ev_);     // the counts; the events are predicted anew after a reorder
    if (!lastCollision_.empty()) lastCollision_ = permuted(lastCollision_);
    for (int e = 0; e < n; ++e) order_[e] = key[e].second;
    copyConstants();
    buildRequested_ = true;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::copyConstants()
{
    const std::size_t n = order_.size();
    radius_.resize(n);
    invMass_.resize(n);
    invInertia_.resize(n);
    for (std::size_t e = 0; e < n; ++e)
    {
        const int s = order_[e];
        radius_[e] = p_.radius[s];
        invMass_[e] = p_.invMass[s];
        invInertia_[e] = 1.0/p_.inertia[s];
    }
    if constexpr (Rough) for (auto& w : omega_) w.resize(n);
}

template<int D, bool Rough>
const std::vector<double>& HardSphereEngine<D, Rough>::lastCollisionTimes() const
{
    lastCollisionOut_.resize(lastCollision_.size());
    for (std::size_t e = 0; e < lastCollision_.size(); ++e) lastCollisionOut_[order_[e]] = lastCollision_[e];
    return lastCollisionOut_;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::setLastCollisionTimes(const std::vector<double>& t)
{
    if (lastCollision_.empty()) return;         // the TC model is off: nothing to remember
    if (t.size() != lastCollision_.size())
        throw Error("the TC model's last collision times hold " + std::to_string(t.size())
                    + " values for " + std::to_string(lastCollision_.size()) + " particles");
    for (std::size_t e = 0; e < t.size(); ++e) lastCollision_[e] = t[order_[e]];
}

#define DPM_EVENT_ENGINE_ORDER(D, Rough) \
    template void HardSphereEngine<D, Rough>::reorder(); \
    template void HardSphereEngine<D, Rough>::copyConstants(); \
    template const std::vector<double>& HardSphereEngine<D, Rough>::lastCollisionTimes() const; \
    template void HardSphereEngine<D, Rough>::setLastCollisionTimes(const std::vector<double>&);
DPM_EVENT_ENGINE_ORDER(2, false)
DPM_EVENT_ENGINE_ORDER(2, true)
DPM_EVENT_ENGINE_ORDER(3, false)
DPM_EVENT_ENGINE_ORDER(3, true)
#undef DPM_EVENT_ENGINE_ORDER

} // namespace dpm
