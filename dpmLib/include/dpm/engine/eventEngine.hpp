// Event-driven hard-sphere engine: one MD run of binary collisions per time step DT.
#pragma once
#include "dpm/core/box.hpp"
#include "dpm/engine/engineStats.hpp"
#include "dpm/engine/eventQueue.hpp"
#include "dpm/engine/neighbourList.hpp"
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"

#include <memory>
#include <vector>

namespace dpm {

//- Interface the simulation uses; implemented for smooth and rough particles.
template<int D>
class EventEngine
{
public:
    virtual ~EventEngine() = default;
    //- Process all collisions from the current time to tEnd (section 2.2, Fig. 2.3),
    //  then move every particle to tEnd. Velocities may have changed arbitrarily
    //  since the last call (external forces): every event is re-predicted first.
    virtual void advanceTo(double tEnd) = 0;
    //- Re-predict every particle's next event up to `horizon` (timed in stats).
    virtual void predictAll(double horizon) = 0;
    virtual void rebuildLists(double time) = 0;
    virtual const EngineStats& stats() const = 0;
    //- Counters and accumulated dissipation carried over from a saved run (restart).
    virtual void setStats(const EngineStats& s) = 0;
    //- The TC model's memory: each particle's last collision time (empty when it is off).
    virtual const std::vector<double>& lastCollisionTimes() const = 0;
    virtual void setLastCollisionTimes(const std::vector<double>& t) = 0;
    virtual double time() const = 0;
    //- Check no two particles overlap (brute force over the lists): throws if any do.
    virtual void checkNoOverlap() const = 0;
};

template<int D>
std::unique_ptr<EventEngine<D>> makeEventEngine(ParticleStore<D>& particles, const Settings& s,
                                                double startTime);

} // namespace dpm
