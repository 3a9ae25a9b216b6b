// Event-driven engine: prediction, the event loop and collisions (loading, lists and checks: eventEngineLists.cpp).
#include "hardSphereEngine.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace dpm {

template<int D, bool Rough>
HardSphereEngine<D, Rough>::HardSphereEngine(ParticleStore<D>& p, const Settings& s, double startTime)
:
    p_(p), s_(s), box_(s.domain), now_(startTime), nextRebuild_(startTime),
    halfSkin2_(0.25*s.neighbourList.skin*s.neighbourList.skin)
{
    const int n = static_cast<int>(p_.size());
    double minRadius = p_.radius.empty() ? 1.0 : p_.radius[0];
    for (double R : p_.radius) { maxRadius_ = std::max(maxRadius_, R); minRadius = std::min(minRadius, R); }
    const int capacity = s.neighbourList.capacity > 0 ? s.neighbourList.capacity
        : defaultNeighbourCapacity(D, minRadius, maxRadius_, s.neighbourList.skin);
    nlist_.init(box_, n, capacity, maxRadius_, s.neighbourList.skin);
    near_.resize(capacity);
    h_.resize(n);
    if constexpr (D == 3) rb_.resize(n);
    order_.resize(n);
    for (int i = 0; i < n; ++i) order_[i] = i;
    copyConstants();
    for (int d = 0; d < D; ++d) centres_[d].assign(n, 0.0);
    load();
    evTime_.assign(n, never);
    ev_.assign(n, EventOf{});
    // the TC model: no particle has collided yet
    if (s.tcContactDuration > 0) lastCollision_.assign(n, -never);
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::advance(int i, double T)
{
    const double dt = T - h_[i].t;
    for (int d = 0; d < D; ++d)
    {
        double x = h_[i].r[d] + h_[i].v[d]*dt;
        const double shift = box_.wrapShift(d, x);
        h_[i].r[d] = x + shift;
        centre(i, d) += shift;
    }
    h_[i].t = T;
}

// Pure function of the two particles' stored states (reference time max(t_i, t_j)),
// so the result does not depend on when, or from which side, it is computed.
template<int D, bool Rough>
[[gnu::always_inline]] inline double HardSphereEngine<D, Rough>::pairTimeOf(const Hot& a, const Hot& b,
                                                  double horizon, bool& overlapped) const
{
    const double tref = a.t > b.t ? a.t : b.t;
    double rr = 0, rv = 0, vv = 0;
    for (int d = 0; d < D; ++d)
    {
        const double dx = box_.minImage(d, (a.r[d] + a.v[d]*(tref - a.t)) - (b.r[d] + b.v[d]*(tref - b.t)));
        const double dv = a.v[d] - b.v[d];
        rr += dx*dx; rv += dx*dv; vv += dv*dv;
    }
    const double sigma = a.R + b.R;
    bool over = false;
    const double dt = pairCollisionTime(rr, rv, vv, sigma*sigma, horizon - tref, over);
    if (over) overlapped = true;
    // a collision after the horizon is never processed before everything is re-predicted,
    // so it is dropped here: no queue updates for it
    return tref + dt <= horizon ? tref + dt : never;
}

// Branch-free: whether pairTimeOf can return a time (the pair approaches and its lower bound of the
// root lies within the horizon, pairCollisionTime's rejections in the same arithmetic) or must see the
// pair (it touches or overlaps). A list's pairs mostly fail it, and a test that fails half the time
// at random costs a branch misprediction per pair.
template<int D, bool Rough>
[[gnu::always_inline]] inline bool HardSphereEngine<D, Rough>::mayMeet(const Hot& a, const Hot& b, double horizon) const
{
    const double tref = a.t > b.t ? a.t : b.t;
    double rr = 0, rv = 0;
    for (int d = 0; d < D; ++d)
    {
        const double dx = box_.minImage(d, (a.r[d] + a.v[d]*(tref - a.t)) - (b.r[d] + b.v[d]*(tref - b.t)));
        rr += dx*dx; rv += dx*(a.v[d] - b.v[d]);
    }
    const double sigma = a.R + b.R, c = rr - sigma*sigma;
    return (c <= 0.0) | ((rv < 0.0) & (c <= -2.0*rv*(horizon - tref)));
}

// The entries of [first, last) that mayMeet a, in list order, into out; their number. The test's
// outcome is added, not branched on.
template<int D, bool Rough>
inline int HardSphereEngine<D, Rough>::nearPairs(const Hot& a, const int* first, const int* last, double horizon,
                                                 int* out) const
{
    int m = 0;
    for (const int* k = first; k != last; ++k)
    {
        out[m] = *k;
        m += mayMeet(a, h_[*k], horizon);
    }
    return m;
}

template<int D, bool Rough>
double HardSphereEngine<D, Rough>::pairTime(int i, int j, double horizon, bool& overlapped) const
{
    return pairTimeOf(h_[i], h_[j], horizon, overlapped);
}

template<int D, bool Rough>
Candidate HardSphereEngine<D, Rough>::ownEvent(int i, double horizon) const
{
    Candidate best;
    const double ti = h_[i].t, R = h_[i].R, h = horizon - ti;
    for (int d = 0; d < D; ++d)
    {
        // only the wall the particle moves towards can be hit (none when it stands still), and
        // only if its gap is within reach of the horizon: a margin over |v| h, the horizon's
        // own test below deciding (most particles are far from the walls: no division)
        const double v = h_[i].v[d];
        if (box_.periodic[d] || v == 0.0) continue;
        const int w = v > 0.0 ? 2*d + 1 : 2*d;
        const double gap = box_.wallDistance(w, h_[i].r[d]) - R;
        if (gap > std::fabs(v)*h*(1.0 + 1e-12)) continue;
        const double dt = wallCollisionTime(gap, Box<D>::wallApproach(w, v));
        if (ti + dt < best.time) best = {ti + dt, wallCode(w)};
    }
    if (s_.neighbourList.rebuildOnSkinExit)
    {
        double dd = 0, dv = 0, vv = 0;
        for (int d = 0; d < D; ++d)
        {
            const double x = h_[i].r[d] - centre(i, d), v = h_[i].v[d];
            dd += x*x; dv += x*v; vv += v*v;
        }
        // |d + v t|^2 is convex in t: from inside its sphere a particle leaves it within the
        // horizon only if it is outside at the horizon (a margin for round-off; exitTime and the
        // horizon's test decide). One that starts outside leaves for good at exitTime's later root,
        // after the horizon when it is back inside at the horizon.
        if (dd + (2.0*dv + vv*h)*h >= halfSkin2_*(1.0 - 1e-9))
        {
            const double dt = exitTime(dd, dv, vv, halfSkin2_);
            if (ti + dt < best.time) best = {ti + dt, skinEvent};
        }
    }
    if (best.time > horizon) best = Candidate{};
    return best;
}

template<int D, bool Rough>
Candidate HardSphereEngine<D, Rough>::bestEvent(int i, double horizon, bool& overlapped) const
{
    Candidate best = ownEvent(i, horizon);
    const Hot& a = h_[i];
    int* const near = near_.data();
    const int m = nearPairs(a, nlist_.begin(i), nlist_.end(i), horizon, near);
    for (int q = 0; q < m; ++q)
    {
        const double tc = pairTimeOf(a, h_[near[q]], horizon, overlapped);
        if (tc < best.time) best = {tc, near[q]};
    }
    return best;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::setEvent(int i, const Candidate& c)
{
    ev_[i].partner = c.partner;
    ev_[i].partnerCount = c.partner >= 0 ? ev_[c.partner].count : 0;
}

// Every pair once (i's higher neighbours; the lists are symmetric), its time offered to both. Each
// thread keeps its own best per particle; the merge takes the earliest, at equal times the lowest
// partner code (a particle's own events first), so the result is the same for any thread count.
template<int D, bool Rough>
void HardSphereEngine<D, Rough>::predictAll(double horizon)
{
    const auto t0 = std::chrono::steady_clock::now();
    const int n = static_cast<int>(p_.size());
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (static_cast<int>(pairBest_.size()) < threads) pairBest_.resize(threads);
    std::atomic<int> overlapI{-1};
    #pragma omp parallel num_threads(threads)
    {
        int t = 0;
#ifdef _OPENMP
        t = omp_get_thread_num();
#endif
        std::vector<Candidate>& best = pairBest_[t];
        best.assign(n, Candidate{});
        std::vector<int> near(nlist_.capacity());
        int overlapAt = -1;
        #pragma omp for schedule(static) nowait
        for (int i = 0; i < n; ++i)
        {
            const Hot& a = h_[i];
            bool overlapped = false;
            const int m = nearPairs(a, nlist_.beginUpper(i), nlist_.end(i), horizon, near.data());
            for (int q = 0; q < m; ++q)
            {
                const int j = near[q];
                const double tc = pairTimeOf(a, h_[j], horizon, overlapped);
                if (tc == never) continue;
                if (earlier({tc, j}, best[i])) best[i] = {tc, j};
                if (earlier({tc, i}, best[j])) best[j] = {tc, i};
            }
            if (overlapped) overlapAt = i;
        }
        if (overlapAt >= 0) overlapI = overlapAt;
        #pragma omp barrier
        #pragma omp for schedule(static)
        for (int i = 0; i < n; ++i)
        {
            Candidate c = ownEvent(i, horizon);
            for (int u = 0; u < threads; ++u) if (earlier(pairBest_[u][i], c)) c = pairBest_[u][i];
            setEvent(i, c);
            evTime_[i] = c.time;
        }
    }
    if (overlapI >= 0)
    {
        const int i = overlapI;
        for (const int* k = nlist_.begin(i); k != nlist_.end(i); ++k)
        {
            bool over = false;
            pairTime(i, *k, never, over);
            if (over) overlapError(i, *k, std::max(h_[i].t, h_[*k].t));
        }
    }
    queue_.assign(evTime_, now_, horizon);
    stats_.pairPredictions += static_cast<std::int64_t>(nlist_.totalEntries()/2);
    stats_.predictSeconds += secondsSince(t0);
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::predictAndImprove(int i, double horizon)
{
    Candidate best = ownEvent(i, horizon);
    bool overlapped = false;
    const Hot& a = h_[i];
    const int m = nearPairs(a, nlist_.begin(i), nlist_.end(i), horizon, near_.data());
    for (int q = 0; q < m; ++q)
    {
        const int j = near_[q];
        const double tc = pairTimeOf(a, h_[j], horizon, overlapped);
        if (overlapped) overlapError(i, j, now_);
        if (tc == never) continue;
        if (tc < best.time) best = {tc, j};
        if (tc < queue_.time(j))
        {
            setEvent(j, {tc, i});
            queue_.update(j, tc);
        }
    }
    setEvent(i, best);
    queue_.update(i, best.time);
}

template<int D, bool Rough>
Body<D> HardSphereEngine<D, Rough>::body(int k) const
{
    Body<D> b;
    for (int d = 0; d < D; ++d) b.v[d] = h_[k].v[d];
    if constexpr (Rough) for (int c = 0; c < rotationComponents<D>; ++c) b.omega[c] = omega_[c][k];
    b.invMass = invMass_[k];
    b.invInertia = invInertia_[k];
    b.radius = h_[k].R;
    return b;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::storeBody(const Body<D>& b, int k)
{
    for (int d = 0; d < D; ++d) h_[k].v[d] = b.v[d];
    if constexpr (Rough) for (int c = 0; c < rotationComponents<D>; ++c) omega_[c][k] = b.omega[c];
}

template<int D, bool Rough>
CollisionCoefficients HardSphereEngine<D, Rough>::coefficients(const CollisionCoefficients& c, int i, int j)
{
    if (lastCollision_.empty()) return c;
    const double tc = s_.tcContactDuration;
    const bool recent = now_ - lastCollision_[i] < tc || (j >= 0 && now_ - lastCollision_[j] < tc);
    lastCollision_[i] = now_;
    if (j >= 0) lastCollision_[j] = now_;
    if (!recent) return c;
    ++stats_.tcElasticCollisions;
    CollisionCoefficients elastic = c;
    elastic.e = 1.0;
    return elastic;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::collidePair(int i, int j)
{
    Vec<D> n;
    for (int d = 0; d < D; ++d) n[d] = box_.minImage(d, h_[i].r[d] - h_[j].r[d]);
    n.normalize();
    Body<D> a = body(i), b = body(j);
    const auto out = collide<D, Rough>(a, b, n, coefficients(s_.particleParticle, i, j), s_.minco);
    storeBody(a, i);
    storeBody(b, j);
    stats_.dissipation.particleNormal += out.dissipatedNormal;
    stats_.dissipation.particleTangential += out.dissipatedTangential;
    ++stats_.particleCollisions;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::collideWall(int i, int w)
{
    Vec<D> n = Vec<D>::Zero();
    n[w/2] = Box<D>::wallNormalSign(w);
    Body<D> a = body(i), wall;
    const auto out = collide<D, Rough>(a, wall, n, coefficients(s_.particleWall, i, -1), s_.minco);
    storeBody(a, i);
    stats_.dissipation.wallNormal += out.dissipatedNormal;
    stats_.dissipation.wallTangential += out.dissipatedTangential;
    for (int d = 0; d < D; ++d) stats_.wallImpulse[w][d] += out.J[d];
    ++stats_.wallCollisions;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::processTop(double horizon)
{
    const int i = queue_.top();
    const double T = queue_.topTime();
    const int partner = ev_[i].partner;
    now_ = std::max(now_, T);
    if (partner >= 0)
    {
        if (ev_[partner].count != ev_[i].partnerCount)
        {
            ++stats_.staleEvents;
            bool overlapped = false;
            const Candidate c = bestEvent(i, horizon, overlapped);
            if (overlapped) overlapError(i, c.partner >= 0 ? c.partner : i, now_);
            setEvent(i, c);
            queue_.update(i, c.time);
            return;
        }
        advance(i, T);
        advance(partner, T);
        collidePair(i, partner);
        ++ev_[i].count;
        ++ev_[partner].count;
        predictAndImprove(i, horizon);
        predictAndImprove(partner, horizon);
    }
    else if (partner == skinEvent)
    {
        // i left its skin sphere: remake its list around where it is now
        ++stats_.forcedListBuilds;
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) { x[d] = h_[i].at(d, T); centre(i, d) = x[d]; }
        nlist_.relocate(i, x, radius_);
        predictAndImprove(i, horizon);
        return;
    }
    else
    {
        advance(i, T);
        collideWall(i, wallOf(partner));
        ++ev_[i].count;
        predictAndImprove(i, horizon);
    }
    if (++collisionsThisStep_ > s_.maxCollisionsPerParticleStep*static_cast<double>(p_.size()))
    {
        std::ostringstream os;
        os << "inelastic collapse: more than " << s_.maxCollisionsPerParticleStep
           << " collisions per particle in the step ending at " << horizon << " s (last: particle "
           << p_.id[order_[i]] << " at t = " << T << " s). Raise minco (now " << s_.minco
           << " m/s) or maxCollisionsPerParticleStep";
        throw Error(os.str());
    }
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::advanceTo(double tEnd)
{
    const bool orderDue = s_.neighbourList.sortInterval > 0 && stepsSinceOrder_ % s_.neighbourList.sortInterval == 0
        && (s_.neighbourList.rebuildOnSkinExit || now_ >= nextRebuild_);
    if (orderDue) reorder();
    ++stepsSinceOrder_;
    load();                 // velocities may have been changed by external forces
    collisionsThisStep_ = 0;
    while (true)
    {
        if (buildRequested_ || now_ >= nextRebuild_)
        {
            rebuildLists(now_);
            nextRebuild_ = now_ + s_.neighbourList.updateInterval;
        }
        const double horizon = std::min(tEnd, nextRebuild_);
        predictAll(horizon);
        const auto t0 = std::chrono::steady_clock::now();
        while (queue_.topTime() <= horizon) processTop(horizon);
        stats_.eventSeconds += secondsSince(t0);
        now_ = horizon;
        if (horizon >= tEnd) break;
    }
    for (int i = 0; i < static_cast<int>(p_.size()); ++i) advance(i, tEnd);
    store();
    if (!s_.neighbourList.rebuildOnSkinExit) checkListDisplacement(tEnd);
    stats_.maxCollisionsInStep = std::max(stats_.maxCollisionsInStep, collisionsThisStep_);
    ++stats_.steps;
}

template<int D, bool Rough>
void HardSphereEngine<D, Rough>::checkNoOverlap() const
{
    for (int i = 0; i < static_cast<int>(p_.size()); ++i)
        for (const int* k = nlist_.begin(i); k != nlist_.end(i); ++k)
        {
            bool over = false;
            pairTime(i, *k, never, over);
            if (over) overlapError(i, *k, std::max(h_[i].t, h_[*k].t));
        }
}

template<int D>
std::unique_ptr<EventEngine<D>> makeEventEngine(ParticleStore<D>& particles, const Settings& s,
                                                double startTime)
{
    if (particles.rotating)
        return std::make_unique<HardSphereEngine<D, true>>(particles, s, startTime);
    return std::make_unique<HardSphereEngine<D, false>>(particles, s, startTime);
}

template std::unique_ptr<EventEngine<2>> makeEventEngine(ParticleStore<2>&, const Settings&, double);
template std::unique_ptr<EventEngine<3>> makeEventEngine(ParticleStore<3>&, const Settings&, double);

} // namespace dpm
