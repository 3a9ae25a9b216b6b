// Loud warnings instead of a silent wall: particles reaching the outlet patch, and a stall of the particle step.
#include "dpmCouplingOf.H"

namespace Foam
{

namespace
{

//- Factor by which a step's collisions or wall time must exceed the running mean, and
//  the least collisions and wall seconds that count as a stall.
constexpr double stallFactor = 10, stallCollisions = 1e5, stallSeconds = 1;

//- Collisions per particle per step, as the running mean, above which contacts endure: the
//  developed bubbling bed makes about 0.8 (bursts 4), a bed resting on its distributor 26.
constexpr double enduringCollisionsPerParticle = 10;

} // End anonymous namespace


template<int D>
void dpmCouplingOf<D>::locateOutlet()
{
    const label out = coupling_.outletPatch;
    if (out < 0 || mesh_.boundary()[out].size() == 0) return;
    const vector n = mesh_.boundary()[out].nf()()[0];
    int axis = 0;
    for (int d = 1; d < D; ++d) if (mag(n[d]) > mag(n[axis])) axis = d;
    if (mag(n[axis]) < 0.99) return;               // not a side of the box
    for (const auto& rule : phase_.sim().settings().fluxRules)
    {
        if (!rule.feed && rule.axis == axis && rule.hi == (n[axis] > 0)) return;  // a drain takes them out there
    }
    outletAxis_ = axis;
    outletHi_ = n[axis] > 0;
}


template<int D>
void dpmCouplingOf<D>::checkStall(long long collisions, double wallSeconds)
{
    ++steps_;
    const auto& p = phase_.sim().particles();
    if (outletAxis_ >= 0)
    {
        // particles within 1% of a diameter of the outlet's side: the outlet is a wall for them
        const auto& grid = phase_.grid();
        const int a = outletAxis_;
        long long n = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double gap = outletHi_ ? grid.hi[a] - p.r[a][i] - p.radius[i] : p.r[a][i] - p.radius[i] - grid.lo[a];
            if (gap < 0.02*p.radius[i]) ++n;
        }
        atOutlet_ = n;
        maxAtOutlet_ = std::max(maxAtOutlet_, n);
        if (n > 0 && n >= 2*outletWarned_)
        {
            outletWarned_ = n;
            WarningInFunction
                << label(n) << " particles reach the outlet patch " << mesh_.boundary()[coupling_.outletPatch].name()
                << " at t = " << phase_.now() << " s: it is a wall for particles (no particleFlux drain on"
                << " it), so they pile up against it. Is the inflow ("
                << inlet_.superficial(phase_.now()) << " m/s) above the terminal velocity ("
                << phase_.uTerminal() << " m/s), or is a packed plug held against it (a closed bed"
                << " started at full flow)? A drain (particleFlux { lid { type drain; patch "
                << mesh_.boundary()[coupling_.outletPatch].name() << "; } }) takes them out"
                << " (warned again when the count doubles)" << endl;
        }
    }
    const bool warm = steps_ > 10;
    const bool manyCollisions = warm && collisions > stallFactor*collisionsMean_ && collisions > stallCollisions;
    const bool slow = warm && wallSeconds > stallFactor*wallMean_ && wallSeconds > stallSeconds;
    if ((manyCollisions || slow) && phase_.now() - lastStallWarning_ > 100*phase_.deltaT())
    {
        lastStallWarning_ = phase_.now();
        WarningInFunction
            << "the particle step stalls at t = " << phase_.now() << " s: " << double(collisions) << " collisions ("
            << collisions/std::max(collisionsMean_, 1.0) << " x the mean per step so far), " << wallSeconds
            << " s wall (" << wallSeconds/std::max(wallMean_, 1e-9) << " x), "
            << double(collisions)/std::max<std::size_t>(p.size(), 1) << " collisions per particle. "
            << (atOutlet_ > 0 ? std::to_string(atOutlet_) + " particles are pressed against the outlet patch"
                                " (a wall for particles): lower the inflow."
                              : std::string("A jammed region (inelastic collapse) or a too-high inflow: raise minco or"
                                            " lower maxCollisionsPerParticleStep to stop such a run."))
            << endl;
    }
    // running means: plain over the first steps, then exponential (the last ~20 steps)
    const double w = steps_ <= 20 ? 1.0/steps_ : 0.05;
    collisionsMean_ += w*(collisions - collisionsMean_);
    wallMean_ += w*(wallSeconds - wallMean_);
    const double perParticle = collisionsMean_/std::max<std::size_t>(p.size(), 1);
    if (steps_ > 20 && !enduringWarned_ && perParticle > enduringCollisionsPerParticle)
    {
        enduringWarned_ = true;
        WarningInFunction
            << "contacts endure at t = " << phase_.now() << " s: each particle collides " << perParticle
            << " times per step (the mean of the last 20 steps; a bubbling bed makes about 1). A resting or"
            << " jammed bed is the exact hard-sphere engine's dearest case (" << wallMean_ << " s wall per step):"
            << " collision.tcModel or particleModel softSphere costs less there (docs/user/dpmProperties.md)."
            << " Noted once." << endl;
    }
}


template void dpmCouplingOf<2>::locateOutlet();
template void dpmCouplingOf<3>::locateOutlet();
template void dpmCouplingOf<2>::checkStall(long long, double);
template void dpmCouplingOf<3>::checkStall(long long, double);

} // End namespace Foam
