// The exact hard-sphere event engine's class (private to engine/): per-particle next events, lazy moves.
#pragma once
#include "dpm/engine/eventEngine.hpp"
#include "dpm/engine/collision.hpp"
#include "dpm/engine/dynamics.hpp"

#include <chrono>
#include <type_traits>

namespace dpm {
namespace eventDetail {

//- Partner codes of an event: >= 0 is a particle, walls are -1 - w.
constexpr int noEvent = -1000;
constexpr int skinEvent = -999;
constexpr int wallCode(int w) { return -1 - w; }
constexpr int wallOf(int code) { return -1 - code; }

inline double secondsSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Candidate { double time = never; int partner = noEvent; };

//- The earlier of two candidates; at equal times the lower partner code (walls and the skin, < 0,
//  before particles; then the lower index): the best of a set does not depend on the order seen.
inline bool earlier(const Candidate& a, const Candidate& b)
{
    return a.time < b.time || (a.time == b.time && a.partner < b.partner);
}

} // namespace eventDetail

using namespace eventDetail;

template<int D, bool Rough>
class HardSphereEngine final : public EventEngine<D>
{
public:
    HardSphereEngine(ParticleStore<D>& p, const Settings& s, double startTime);

    void advanceTo(double tEnd) override;
    void predictAll(double horizon) override;
    void rebuildLists(double time) override;
    const EngineStats& stats() const override { return stats_; }
    void setStats(const EngineStats& s) override { stats_ = s; }
    const std::vector<double>& lastCollisionTimes() const override;
    void setLastCollisionTimes(const std::vector<double>& t) override;
    double time() const override { return now_; }
    void checkNoOverlap() const override;

private:
    // free flight
    void advance(int i, double T);
    struct Hot;
    double pairTimeOf(const Hot& a, const Hot& b, double horizon, bool& overlapped) const;
    double pairTime(int i, int j, double horizon, bool& overlapped) const;
    bool mayMeet(const Hot& a, const Hot& b, double horizon) const;
    int nearPairs(const Hot& a, const int* first, const int* last, double horizon, int* out) const;
    Candidate ownEvent(int i, double horizon) const;
    Candidate bestEvent(int i, double horizon, bool& overlapped) const;
    // event handling
    void processTop(double horizon);
    Body<D> body(int k) const;
    void storeBody(const Body<D>& b, int k);
    void collidePair(int i, int j);
    void collideWall(int i, int w);
    //- The coefficients of a collision of particles i and j (j < 0: a wall) at now_: the
    //  TC model's elastic ones if either collided within tcContactDuration, then both
    //  remembered as colliding now.
    CollisionCoefficients coefficients(const CollisionCoefficients& c, int i, int j);
    void predictAndImprove(int i, double horizon);
    void setEvent(int i, const Candidate& c);
    void checkListDisplacement(double T) const;
    [[noreturn]] void overlapError(int i, int j, double T) const;

    ParticleStore<D>& p_;
    Settings s_;
    Box<D> box_;
    NeighbourList<D> nlist_;
    EventQueue queue_;
    //- Hot per-particle state, one cache line for disks and spheres: position at time t,
    //  velocity and radius, all a pair prediction reads of a neighbour. Loaded from the
    //  store before a step, written back after. In 2-D the list centre fills the line's spare
    //  16 bytes (a particle's own events read it); in 3-D it lives apart in rb_ (the empty base
    //  takes no space).
    struct InlineCentre { double c[D]; };
    struct NoCentre {};
    struct alignas(64) Hot : std::conditional_t<D == 2, InlineCentre, NoCentre>
    {
        double r[D], v[D], t, R;
        double at(int d, double T) const { return r[d] + v[d]*(T - t); }
    };
    static_assert(sizeof(Hot) == 64, "a particle's hot state is one cache line");
    //- Particle i's list centre, direction d
    double& centre(int i, int d)
    {
        if constexpr (D == 2) return h_[i].c[d];
        else return rb_[i][d];
    }
    double centre(int i, int d) const { return const_cast<HardSphereEngine*>(this)->centre(i, d); }
    void load();
    void store();
    //- Re-order the engine's storage along a Morton curve of the current positions
    //  (spatialOrder.cpp): between store() and load(), so only what persists across steps
    //  moves with it. The trajectory does not depend on the order.
    void reorder();
    //- Engine index -> store index: engine storage is in spatial order, the store keeps
    //  the caller's order (output, restart, coupling).
    std::vector<int> order_;
    //- The store's constants in engine order (radius for the lists; what a collision reads)
    void copyConstants();
    std::vector<double> radius_, invMass_, invInertia_;
    std::array<std::vector<double>, rotationComponents<D>> omega_;  // rough particles, engine order
    int stepsSinceOrder_ = 0;
    std::vector<Hot> h_;
    std::vector<std::array<double, D>> rb_;        // 3-D: list centres (the particle's own events only)
    std::array<std::vector<double>, D> centres_;   // scratch for global list builds
    mutable std::vector<int> near_;                  // scratch: one list's pairs that may meet
    std::vector<std::vector<Candidate>> pairBest_;   // predictAll: each thread's best per particle
    std::vector<double> evTime_;                     // predictAll: the times the queue is made from
    //- A particle's event (its time is the queue's) and its own collision count, one record: an
    //  event's partner is checked by comparing the count it was predicted at with the partner's now.
    struct EventOf { int partner = noEvent; unsigned partnerCount = 0, count = 0; };
    std::vector<EventOf> ev_;
    std::vector<double> lastCollision_;     // TC model only (engine order)
    mutable std::vector<double> lastCollisionOut_;  // the same in store order
    double now_, nextRebuild_, maxRadius_ = 0, halfSkin2_;
    bool buildRequested_ = true;
    std::int64_t collisionsThisStep_ = 0;
    EngineStats stats_;
};

} // namespace dpm
