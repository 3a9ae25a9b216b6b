// Engine counters and dissipation saved and restored by name, one entry per value.
#include "dpm/engine/engineStats.hpp"
#include "dpm/core/error.hpp"

#include <utility>

namespace dpm {

namespace {

//- The counters and the timers, each with its entry name.
template<class Stats>
auto counters(Stats& st)
{
    return std::array<std::pair<const char*, decltype(&st.steps)>, 9>
    {{
        {"particleCollisions", &st.particleCollisions}, {"wallCollisions", &st.wallCollisions},
        {"staleEvents", &st.staleEvents}, {"listBuilds", &st.listBuilds},
        {"forcedListBuilds", &st.forcedListBuilds}, {"steps", &st.steps},
        {"maxCollisionsInStep", &st.maxCollisionsInStep}, {"pairPredictions", &st.pairPredictions},
        {"subSteps", &st.subSteps}
    }};
}

template<class Stats>
auto reals(Stats& st)
{
    return std::array<std::pair<const char*, decltype(&st.predictSeconds)>, 7>
    {{
        {"predictSeconds", &st.predictSeconds}, {"listSeconds", &st.listSeconds},
        {"eventSeconds", &st.eventSeconds},
        {"dissipationParticleNormal", &st.dissipation.particleNormal},
        {"dissipationParticleTangential", &st.dissipation.particleTangential},
        {"dissipationWallNormal", &st.dissipation.wallNormal},
        {"dissipationWallTangential", &st.dissipation.wallTangential}
    }};
}

} // namespace

void EngineStats::save(StateSink& w, const std::string& prefix) const
{
    for (const auto& [name, value] : counters(*this)) w.putInts(prefix + name, {*value});
    w.putInts(prefix + "tcElasticCollisions", {tcElasticCollisions});
    for (const auto& [name, value] : reals(*this)) w.put(prefix + name, *value);
    std::vector<double> impulse;
    for (const auto& wall : wallImpulse) impulse.insert(impulse.end(), wall.begin(), wall.end());
    w.put(prefix + "wallImpulse", impulse);
}

void EngineStats::restore(const StateSource& r, const std::string& prefix)
{
    for (const auto& [name, value] : counters(*this))
    {
        const std::vector<std::int64_t> v = r.ints(prefix + name);
        if (v.size() != 1) throw Error("state file " + r.path() + ": " + prefix + name + " is not a single value");
        *value = v[0];
    }
    for (const auto& [name, value] : reals(*this)) *value = r.scalar(prefix + name);
    // states saved before the TC model have no such counter: none were made elastic
    tcElasticCollisions = r.has(prefix + "tcElasticCollisions") ? r.ints(prefix + "tcElasticCollisions").at(0) : 0;
    const std::vector<double> impulse = r.get(prefix + "wallImpulse");
    if (impulse.size() != 18) throw Error("state file " + r.path() + ": " + prefix + "wallImpulse needs 6 x 3 values");
    for (int w = 0; w < 6; ++w)
        for (int k = 0; k < 3; ++k) wallImpulse[w][k] = impulse[3*w + k];
}

} // namespace dpm
