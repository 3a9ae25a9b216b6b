// Restart states of format version 0: the positional layout of commit 99c97f2, by name.
#include "stateVersion0.hpp"
#include "dpm/core/error.hpp"
#include "dpm/diagnostics/tableA1.hpp"

#include <array>
#include <cstdint>

namespace dpm {

namespace {

//- One array of version 0, cut into its version-1 entries in order: a name with its
//  length, integers where version 1 saves integers.
struct Part
{
    std::string name;
    std::size_t length = 1;
    bool integer = false;
};

void split(const StateSource& old, const std::string& array, const std::vector<Part>& parts, MemoryState& out)
{
    const std::vector<double> v = old.get(array);
    std::size_t length = 0;
    for (const Part& p : parts) length += p.length;
    if (v.size() != length)
        throw Error("state file " + old.path() + " (format version 0): " + array + " holds "
                    + std::to_string(v.size()) + " values, its layout " + std::to_string(length));
    std::size_t at = 0;
    for (const Part& p : parts)
    {
        const std::vector<double> x(v.begin() + static_cast<std::ptrdiff_t>(at),
                                    v.begin() + static_cast<std::ptrdiff_t>(at + p.length));
        at += p.length;
        if (!p.integer) { out.put(p.name, x); continue; }
        std::vector<std::int64_t> n;
        for (double d : x) n.push_back(static_cast<std::int64_t>(d));
        out.putInts(p.name, n);
    }
}

std::vector<Part> scalars(const std::string& prefix, std::initializer_list<const char*> names)
{
    std::vector<Part> parts;
    for (const char* n : names) parts.push_back({prefix + n});
    return parts;
}

//- Version 0 saved the external forces in the order the applications added them, without
//  names: gravity (where it is non-zero), then hardSphereFoam's drag and pressure gradient.
std::vector<std::string> forceNames(std::size_t nForces, const std::string& path)
{
    switch (nForces)
    {
        case 0: return {};
        case 1: return {"gravity"};
        case 2: return {"drag", "pressureGradient"};
        case 3: return {"gravity", "drag", "pressureGradient"};
        default:
            throw Error("state file " + path + " (format version 0) holds " + std::to_string(nForces)
                        + " external forces; version 0 had at most gravity, drag and pressureGradient");
    }
}

void translateSimulation(const StateSource& old, MemoryState& out, std::vector<std::string>& forces)
{
    split(old, "sim.clock", {{"sim.clock.startTime"}, {"sim.clock.steps", 1, true}, {"sim.clock.time"},
                             {"sim.externalWork"}, {"sim.rotating", 1, true}}, out);
    out.putInts("sim.model.hardSphere", {1});       // version 0 had only the exact hard spheres
    const std::string e = "sim.model.engine.";
    std::vector<Part> engine;
    for (const char* n : {"particleCollisions", "wallCollisions", "staleEvents", "listBuilds",
                          "forcedListBuilds", "steps", "maxCollisionsInStep", "pairPredictions"})
        engine.push_back({e + n, 1, true});
    for (const char* n : {"predictSeconds", "listSeconds", "eventSeconds", "dissipationParticleNormal",
                          "dissipationParticleTangential", "dissipationWallNormal", "dissipationWallTangential"})
        engine.push_back({e + n});
    engine.push_back({e + "wallImpulse", 18});
    split(old, "sim.engine", engine, out);
    forces = forceNames(old.get("sim.forces").size()/4, old.path());
    std::vector<Part> totals;
    for (const std::string& f : forces)
        totals.insert(totals.end(), {{"sim.force." + f + ".work"}, {"sim.force." + f + ".impulse", 3}});
    split(old, "sim.forces", totals, out);
}

void translateDiagnostics(const StateSource& old, MemoryState& out)
{
    std::vector<Part> d = scalars("diagnostics.", {"nextSample", "lastSampleTime", "maxClosureError"});
    d.push_back({"diagnostics.lastParticleCollisions", 1, true});
    for (const Part& p : scalars("diagnostics.", {"startRotational", "startPotential", "startDissipation",
                                                  "lastFroudeDissipation", "lastFluctuation", "lastFrequency"}))
        d.push_back(p);
    for (const char* flow : {"diagnostics.startFlow.", "diagnostics.lastFlow."})
        for (const Part& p : scalars(flow, {"theta", "convective", "granular", "massCentre", "froude"}))
            d.push_back(p);
    split(old, "diagnostics.state", d, out);
    if (old.has("energyBudget.start"))
    {
        split(old, "energyBudget.start",
              scalars("energyBudget.start.", {"kinetic", "rotational", "potential", "dissipationParticleNormal",
                                              "dissipationParticleTangential", "dissipationWallNormal",
                                              "dissipationWallTangential", "gravityWork", "dragWork",
                                              "buoyancyWork", "otherWork"}), out);
    }
    if (old.has("tracers.sums"))
        split(old, "tracers.sums",
              scalars("tracers.", {"lastTime", "samples", "sumX", "sumY", "sumXX", "sumYY", "sumXY"}), out);
}

void translateCoupling(const StateSource& old, MemoryState& out, const std::vector<std::string>& forces)
{
    if (!old.has("coupling.statistics")) return;    // dpmRun's states end with the diagnostics
    split(old, "coupling.statistics",
          {{"coupling.pressureDropSum"}, {"coupling.pressureDropSquareSum"},
           {"coupling.pressureDropSamples", 1, true}, {"coupling.maxMomentumExchangeRelativeError"},
           {"coupling.statisticsStarted", 1, true}, {"coupling.pressureDrop"}, {"coupling.bedHeight"},
           {"coupling.bedVoidFraction"}, {"coupling.uMfAtBedVoidFraction"}, {"coupling.uMfLayeredErgun"},
           {"coupling.nextRow"}}, out);
    for (const std::string s : {"coupling.statisticsSnapshot.", "coupling.lastSnapshot."})
    {
        std::vector<Part> parts{{s + "time"}, {s + "momentum", 3}, {s + "walls", 18}};
        for (const std::string& f : forces) parts.push_back({s + "force." + f, 3});
        split(old, s.substr(0, s.size() - 1), parts, out);
    }
}

//- The entries added after version 0 began (also missing in the version-0 files that
//  already had named entries), with the values the builds before them meant.
void addLaterEntries(const StateSource& old, MemoryState& out, std::vector<std::string>& notes)
{
    auto missing = [&](const std::string& n) { return !old.has(n) && !out.has(n); };
    if (missing("sim.model.engine.subSteps")) out.putInts("sim.model.engine.subSteps", {0});
    if (!old.has("energyBudget.start") && !out.has("energyBudget.start.kinetic")) return;
    if (missing("energyBudget.start.elastic")) out.put("energyBudget.start.elastic", 0.0);
    if (!missing("diagnostics.tableA1.samples")) return;
    TableA1Window window;
    putScalars(out, "diagnostics.tableA1.", window.entries());
    notes.push_back("Table A1's statistics window (not in format version 0) starts again at the restart time");
}

} // namespace

bool hasPositionalEntries(const StateSource& old)
{
    return old.has("sim.clock") && old.has("sim.engine");
}

void translateVersion0(const StateSource& old, MemoryState& out, std::vector<std::string>& notes)
{
    if (hasPositionalEntries(old))
    {
        std::vector<std::string> forces;
        translateSimulation(old, out, forces);
        translateDiagnostics(old, out);
        translateCoupling(old, out, forces);
        notes.push_back("state file " + old.path() + " has format version 0 (a build up to commit 99c97f2):"
                        " read by its positional layout");
    }
    addLaterEntries(old, out, notes);
}

} // namespace dpm
