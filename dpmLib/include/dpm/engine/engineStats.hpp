// Counters and accumulated dissipation of the event engine.
#pragma once
#include "dpm/core/state.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace dpm {

//- Energy dissipated by collisions, split as eqs. 2.27-2.29 and by partner type.
struct Dissipation
{
    double particleNormal = 0, particleTangential = 0, wallNormal = 0, wallTangential = 0;
    double total() const { return particleNormal + particleTangential + wallNormal + wallTangential; }
};

struct EngineStats
{
    std::int64_t particleCollisions = 0;
    std::int64_t wallCollisions = 0;
    std::int64_t staleEvents = 0;        // events found invalid when popped
    std::int64_t listBuilds = 0;
    std::int64_t forcedListBuilds = 0;   // one particle's list remade on leaving its skin
    std::int64_t steps = 0;
    std::int64_t maxCollisionsInStep = 0;
    std::int64_t pairPredictions = 0;
    std::int64_t subSteps = 0;           // time-driven models: integration sub-steps
    std::int64_t tcElasticCollisions = 0;   // collisions the TC model made elastic
    double predictSeconds = 0;           // wall time in full re-predictions
    double listSeconds = 0;              // wall time in list builds
    double eventSeconds = 0;             // wall time processing events
    Dissipation dissipation;
    //- Momentum the walls gave the particles, per wall (2 d: low side of
    //  direction d, 2 d + 1: high side) and component.
    std::array<std::array<double, 3>, 6> wallImpulse{};
    std::int64_t collisions() const { return particleCollisions + wallCollisions; }
    //- One entry per counter, prefix + its name (wall impulses: prefix + "wallImpulse",
    //  6 x 3 values); restore() names any entry it misses.
    void save(StateSink& w, const std::string& prefix) const;
    void restore(const StateSource& r, const std::string& prefix);
};

} // namespace dpm
