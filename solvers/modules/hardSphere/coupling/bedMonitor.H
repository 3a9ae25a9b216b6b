// The bed: its height, void fraction and u_mf (Ergun, layered Ergun), and the pressure-drop statistics.
#ifndef bedMonitor_H
#define bedMonitor_H

#include "inletVelocity.H"
#include "particlePhase.H"
#include "voidFractionExchange.H"

#include "dpm/core/state.hpp"
#include "dpm/io/summary.hpp"
#include "dpm/io/timeSeries.hpp"

#include <fstream>

namespace Foam
{

template<int D>
class bedMonitor
{
public:
    bedMonitor(particlePhase<D>& phase, voidFractionExchange<D>& voidFraction, const inletVelocity& inlet,
               double restartTime);

    //- Opens postProcessing/bedPressureDrop.dat (cut at the restart time), once every
    //  check of the run has passed.
    void openSeries();

    //- Height twice the mass centre (eq. 3.8; a uniform bed from the floor to H has its
    //  centre at H/2, and a rough top does not bias it), void fraction of the bed as a
    //  whole (particle volume over bed volume; in 2-D with eq. 2.48 the transform of its
    //  solids area fraction unless voidFraction2D is virtualDepth), u_mf at it (Ergun),
    //  and the velocity where its cell layers' Ergun pressure drop carries the bed.
    //  `when` names the instant in the log.
    void measure(const char* when);

    //- This step's pressure drop, inlet minus outlet patch mean (0 without both), into
    //  the statistics once the time is past statisticsStartTime.
    void sample(const volScalarField& p);
    double pressureDrop() const { return dp_; }

    //- A row of postProcessing/bedPressureDrop.dat.
    void writeRow(double time);
    void save(dpm::StateSink& w) const;
    void restore(const dpm::StateSource& r);
    void addTo(dpm::Summary& s) const;

private:
    double mean() const { return dpSum_/std::max(nDp_, 1L); }
    double deviation() const { return std::sqrt(std::max(dpSum2_/std::max(nDp_, 1L) - mean()*mean(), 0.0)); }
    //- sqrt(<(dp_k - dp_k-1)^2>/2)/std: 1 when the pressure drop is uncorrelated from step to step
    //  (noise), sqrt(1 - r) for a lag-one autocorrelation r (a bubbling bed's signal: 0.15-0.25).
    double stepNoise() const;
    //- Layered Ergun pressure drop of the measured bed at the inflow now.
    double ergunPressureDrop() const;

    particlePhase<D>& phase_;
    voidFractionExchange<D>& voidFraction_;
    const inletVelocity& inlet_;
    double dpSum_ = 0, dpSum2_ = 0, dp_ = 0, dpStepSum2_ = 0;
    long nDp_ = 0, nSteps_ = 0;
    mutable bool noiseWarned_ = false;
    double bedVoidFraction_ = -1, uMfBed_ = 0, bedHeight_ = 0, uMfLayered_ = 0;
    std::vector<double> bedCellVoidFraction_;
    const double restartTime_;
    dpm::TimeSeriesFile file_;
};

} // End namespace Foam

#endif
