// The particles' vertical force balance (gravity, drag, -Vp grad p, walls) per row and over the statistics window.
#ifndef forceBalance_H
#define forceBalance_H

#include "particlePhase.H"
#include "volFields.H"

#include "dpm/diagnostics/momentumBudget.hpp"
#include "dpm/io/summary.hpp"
#include "dpm/io/timeSeries.hpp"

#include <fstream>

namespace Foam
{

template<int D>
class forceBalance
{
public:
    forceBalance(particlePhase<D>& phase, double restartTime);
    //- Opens postProcessing/particleForceBalance.dat (cut at the restart time), once every
    //  check of the run has passed.
    void openSeries();

    //- The vertical -sum over cells of (1 - eps) V grad p: the pressure force the particles
    //  would get if their volume were spread as the void fraction spreads it (a column).
    void setCellPressureForce(const std::vector<double>& eps, const volVectorField& gradP);

    //- After the step: starts the statistics window when its time has come (returns true
    //  then) and, if a row is due, writes the mean forces since the last row to
    //  postProcessing/particleForceBalance.dat (pressureDrop: this step's, for dp A).
    bool update(bool rowDue, double pressureDrop);

    bool statisticsStarted() const { return started_; }
    void save(dpm::StateSink& w) const;
    void restore(const dpm::StateSource& r);
    //- meanForce_<force>, floor, lid, side walls, momentum rate and residual over the window.
    void addTo(dpm::Summary& s) const;

private:
    particlePhase<D>& phase_;
    dpm::MomentumSnapshot last_, statisticsStart_;
    bool started_ = false;
    double cellPressureForce_ = 0;
    const double restartTime_;
    dpm::TimeSeriesFile file_;
};

} // End namespace Foam

#endif
