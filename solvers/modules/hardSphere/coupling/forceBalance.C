// Momentum snapshots of the particles turned into mean vertical forces, per row and over the window.
#include "forceBalance.H"

#include "dpm/core/error.hpp"
#include "dpm/io/timeSeries.hpp"

namespace Foam
{

namespace
{

//- A momentum snapshot as named entries: prefix + time, momentum, walls, force.<name>.
void putSnapshot(dpm::StateSink& w, const std::string& prefix, const dpm::MomentumSnapshot& s)
{
    w.put(prefix + "time", s.time);
    w.put(prefix + "momentum", std::vector<double>(s.momentum.begin(), s.momentum.end()));
    std::vector<double> walls;
    for (const auto& wall : s.walls) walls.insert(walls.end(), wall.begin(), wall.end());
    w.put(prefix + "walls", walls);
    for (const auto& f : s.forces) w.put(prefix + "force." + f.first, std::vector<double>(f.second.begin(), f.second.end()));
}

//- The inverse of putSnapshot, with the forces of `like`.
dpm::MomentumSnapshot getSnapshot(const dpm::StateSource& r, const std::string& prefix, const dpm::MomentumSnapshot& like)
{
    auto vector3 = [&](const std::string& name)
    {
        const std::vector<double> v = r.get(name);
        if (v.size() != 3) throw dpm::Error("state file " + r.path() + ": " + name + " needs 3 values");
        return dpm::Vector3{v[0], v[1], v[2]};
    };
    dpm::MomentumSnapshot s = like;
    s.time = r.scalar(prefix + "time");
    s.momentum = vector3(prefix + "momentum");
    const std::vector<double> walls = r.get(prefix + "walls");
    if (walls.size() != 18) throw dpm::Error("state file " + r.path() + ": " + prefix + "walls needs 6 x 3 values");
    for (int w = 0; w < 6; ++w) for (int k = 0; k < 3; ++k) s.walls[w][k] = walls[3*w + k];
    for (auto& f : s.forces) f.second = vector3(prefix + "force." + f.first);
    return s;
}

} // End anonymous namespace


template<int D>
forceBalance<D>::forceBalance(particlePhase<D>& phase, double restartTime)
:
    phase_(phase), last_(dpm::momentumSnapshot(phase.sim())), restartTime_(restartTime)
{}


template<int D>
void forceBalance<D>::openSeries()
{
    std::vector<std::string> columns{"time"};
    for (const dpm::ForceRole role : phase_.sim().forceRoles()) columns.push_back(dpm::roleName(role));
    for (const char* c : {"floor", "lid", "sideWalls", "momentumRate", "residual", "cellPressureForce", "pressureDropForce"})
        columns.push_back(c);
    file_ = dpm::openTimeSeries
    (
        phase_.mesh().time().globalPath()/"postProcessing"/"particleForceBalance.dat", columns, restartTime_
    );
}


template<int D>
void forceBalance<D>::setCellPressureForce(const std::vector<double>& eps, const volVectorField& gradP)
{
    cellPressureForce_ = 0;
    for (int c = 0; c < phase_.grid().nCells(); ++c)
        cellPressureForce_ -= phase_.cellVolume()*(1.0 - eps[c])*gradP.primitiveField()[c][D - 1];
}


template<int D>
bool forceBalance<D>::update(bool rowDue, double pressureDrop)
{
    const bool starting = !started_ && reached(phase_.now(), phase_.coupling().statisticsStartTime, phase_.deltaT());
    if (!starting && !rowDue) return false;     // the snapshot costs a pass over the particles
    const dpm::MomentumSnapshot now = dpm::momentumSnapshot(phase_.sim());
    if (starting)
    {
        statisticsStart_ = now;
        started_ = true;
    }
    if (!rowDue) return starting;
    const dpm::ForceBalance b = dpm::meanForces(last_, now);
    last_ = now;
    const int up = D - 1;
    std::vector<double> row{phase_.now()};
    for (const auto& f : b.forces) row.push_back(f.second[up]);
    double sides = 0;
    for (int d = 0; d < up; ++d) sides += b.wallsNormalTo(d)[up];
    for (double x : {b.walls[2*up][up], b.walls[2*up + 1][up], sides, b.momentumRate[up], b.residual[up],
                     cellPressureForce_, pressureDrop*phase_.bottomArea()})
        row.push_back(x);
    dpm::writeTimeSeriesRow(file_, row);
    return starting;
}


template<int D>
void forceBalance<D>::save(dpm::StateSink& w) const
{
    w.putInts("coupling.statisticsStarted", {started_ ? 1 : 0});
    putSnapshot(w, "coupling.statisticsSnapshot.", statisticsStart_);
    putSnapshot(w, "coupling.lastSnapshot.", last_);
}


template<int D>
void forceBalance<D>::restore(const dpm::StateSource& r)
{
    const std::vector<std::int64_t> started = r.ints("coupling.statisticsStarted");
    if (started.size() != 1) throw dpm::Error("state file " + r.path() + ": coupling.statisticsStarted is not a single value");
    started_ = started[0] != 0;
    const dpm::MomentumSnapshot like = dpm::momentumSnapshot(phase_.sim());
    // before statisticsStartTime the snapshot is the empty default, saved without forces
    if (started_) statisticsStart_ = getSnapshot(r, "coupling.statisticsSnapshot.", like);
    last_ = getSnapshot(r, "coupling.lastSnapshot.", like);
}


template<int D>
void forceBalance<D>::addTo(dpm::Summary& s) const
{
    if (!started_ || !(phase_.sim().time() > statisticsStart_.time)) return;
    // where the particles' weight goes over the statistics window (vertical, N)
    const dpm::ForceBalance b = dpm::meanForces(statisticsStart_, dpm::momentumSnapshot(phase_.sim()));
    const int up = D - 1;
    for (const auto& f : b.forces) s.add("meanForce_" + f.first, f.second[up]);
    double sides = 0;
    for (int d = 0; d < up; ++d) sides += b.wallsNormalTo(d)[up];
    s.add("meanForce_floor", b.walls[2*up][up]);
    s.add("meanForce_lid", b.walls[2*up + 1][up]);
    s.add("meanForce_sideWalls", sides);
    s.add("meanMomentumRate", b.momentumRate[up]);
    s.add("forceBalanceResidual", b.residual[up]);
}


template class forceBalance<2>;
template class forceBalance<3>;

} // End namespace Foam
