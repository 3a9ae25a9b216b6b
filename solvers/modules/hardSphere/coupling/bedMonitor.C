// Measuring the bed (height, void fraction, u_mf) and the statistics of its pressure drop.
#include "bedMonitor.H"

#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"
#include "dpm/io/timeSeries.hpp"

namespace Foam
{

template<int D>
bedMonitor<D>::bedMonitor(particlePhase<D>& phase, voidFractionExchange<D>& voidFraction,
                          const inletVelocity& inlet, double restartTime)
:
    phase_(phase), voidFraction_(voidFraction), inlet_(inlet), restartTime_(restartTime)
{}


template<int D>
void bedMonitor<D>::openSeries()
{
    file_ = dpm::openTimeSeries
    (
        phase_.mesh().time().globalPath()/"postProcessing"/"bedPressureDrop.dat",
        {"time", "pressureDrop", "runningMean", "runningStd", "superficialVelocity", "ergunFixedBed"}, restartTime_
    );
}


template<int D>
void bedMonitor<D>::measure(const char* when)
{
    const auto& p = phase_.sim().particles();
    const auto& grid = phase_.grid();
    const int up = D - 1;
    double mh = 0, m = 0, measure = 0, volume = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        mh += p.mass[i]*(p.r[up][i] - grid.lo[up]);
        m += p.mass[i];
        measure += D == 2 ? dpm::diskAreaOfRadius(p.radius[i]) : dpm::sphereVolumeOfRadius(p.radius[i]);
        volume += dpm::sphereVolumeOfRadius(p.radius[i]);
    }
    bedHeight_ = m > 0 ? 2.0*mh/m : 0.0;
    const double base = phase_.bottomArea()*bedHeight_;      // 2-D: width x virtual depth x height
    double across = 1;
    for (int d = 0; d < up; ++d) across *= grid.hi[d] - grid.lo[d];
    const double fraction = measure/(across*bedHeight_);     // area (2-D) or volume (3-D) fraction
    bedVoidFraction_ = D == 3 ? 1.0 - fraction
        : phase_.coupling().virtualDepthVoidFraction ? 1.0 - volume/base : dpm::voidFraction3DFrom2D(1.0 - fraction);
    try { uMfBed_ = dpm::minimumFluidizationVelocity(phase_.system(), bedVoidFraction_); }
    catch (const dpm::Error&) { uMfBed_ = 0; }
    // the cells' void fractions, and the velocity where their Ergun pressure drop carries
    // the bed (bisection: the pressure drop grows with u)
    voidFraction_.compute();
    bedCellVoidFraction_ = voidFraction_.eps();
    uMfLayered_ = dpm::layeredMinimumFluidizationVelocity
    (
        bedCellVoidFraction_, grid.n[up], grid.h[up], phase_.system(), phase_.buoyantWeightPerArea(),
        couplingTolerances::layeredUmfBracket*phase_.uTerminal()
    );
    Info<< "Bed (" << when << "): height " << bedHeight_ << " m, void fraction " << bedVoidFraction_
        << ", u_mf at it " << uMfBed_ << " m/s (Ergun); u_mf of its cell layers "
        << uMfLayered_ << " m/s (layered Ergun)" << endl;
}


template<int D>
void bedMonitor<D>::sample(const volScalarField& p)
{
    const label in = phase_.coupling().inletPatch(), out = phase_.coupling().outletPatch;
    const double previous = dp_;
    dp_ = 0;
    if (in >= 0 && out >= 0)
    {
        auto patchMean = [&](label patch)
        {
            const scalarField& A = phase_.mesh().magSf().boundaryField()[patch];
            return gSum(A*p.boundaryField()[patch])/gSum(A);
        };
        dp_ = patchMean(in) - patchMean(out);
    }
    if (!reached(phase_.now(), phase_.coupling().statisticsStartTime + phase_.deltaT(), phase_.deltaT())) return;
    if (nDp_ > 0)
    {
        dpStepSum2_ += (dp_ - previous)*(dp_ - previous);
        ++nSteps_;
    }
    dpSum_ += dp_;
    dpSum2_ += dp_*dp_;
    ++nDp_;
}


template<int D>
double bedMonitor<D>::ergunPressureDrop() const
{
    if (bedCellVoidFraction_.empty()) return 0;
    return dpm::layeredErgunPressureDrop(bedCellVoidFraction_, phase_.grid().n[D - 1], phase_.grid().h[D - 1],
                                         phase_.system(), inlet_.superficial(phase_.now()));
}


template<int D>
void bedMonitor<D>::writeRow(double time)
{
    dpm::writeTimeSeriesRow(file_, {time, dp_, mean(), deviation(), inlet_.superficial(time), ergunPressureDrop()});
}


template<int D>
void bedMonitor<D>::save(dpm::StateSink& w) const
{
    w.put("coupling.pressureDropSum", dpSum_);
    w.put("coupling.pressureDropSquareSum", dpSum2_);
    w.putInts("coupling.pressureDropSamples", {nDp_});
    w.put("coupling.pressureDrop", dp_);
    w.put("coupling.pressureDropStepSquareSum", dpStepSum2_);
    w.putInts("coupling.pressureDropSteps", {nSteps_});
    w.put("coupling.bedHeight", bedHeight_);
    w.put("coupling.bedVoidFraction", bedVoidFraction_);
    w.put("coupling.uMfAtBedVoidFraction", uMfBed_);
    w.put("coupling.uMfLayeredErgun", uMfLayered_);
    w.put("coupling.bedCellVoidFraction", bedCellVoidFraction_);
}


template<int D>
void bedMonitor<D>::restore(const dpm::StateSource& r)
{
    dpSum_ = r.scalar("coupling.pressureDropSum");
    dpSum2_ = r.scalar("coupling.pressureDropSquareSum");
    const std::vector<std::int64_t> n = r.ints("coupling.pressureDropSamples");
    if (n.size() != 1) throw dpm::Error("state file " + r.path() + ": coupling.pressureDropSamples is not a single value");
    nDp_ = n[0];
    dp_ = r.scalar("coupling.pressureDrop");
    // states saved before 2026-12-22 hold no step differences: the noise measure starts afresh
    dpStepSum2_ = r.has("coupling.pressureDropStepSquareSum") ? r.scalar("coupling.pressureDropStepSquareSum") : 0.0;
    nSteps_ = r.has("coupling.pressureDropSteps") ? r.ints("coupling.pressureDropSteps").at(0) : 0;
    bedHeight_ = r.scalar("coupling.bedHeight");
    bedVoidFraction_ = r.scalar("coupling.bedVoidFraction");
    uMfBed_ = r.scalar("coupling.uMfAtBedVoidFraction");
    uMfLayered_ = r.scalar("coupling.uMfLayeredErgun");
    bedCellVoidFraction_ = r.get("coupling.bedCellVoidFraction");
}


template<int D>
double bedMonitor<D>::stepNoise() const
{
    const double sd = deviation();
    return nSteps_ > 0 && sd > 0 ? std::sqrt(dpStepSum2_/nSteps_/2)/sd : 0.0;
}


template<int D>
void bedMonitor<D>::addTo(dpm::Summary& s) const
{
    // the bed as measured at statisticsStartTime (or the start when that is 0)
    s.add("bedVoidFraction", bedVoidFraction_);
    s.add("uMfAtBedVoidFraction", uMfBed_);
    s.add("bedHeight", bedHeight_);
    s.add("uMfLayeredErgun", uMfLayered_);
    s.add("pressureDropMean", mean());
    s.add("pressureDropStd", deviation());
    s.add("pressureDropLast", dp_);
    const double W = phase_.buoyantWeightPerArea();
    s.add("buoyantWeightPerArea", W);
    s.add("pressureDropToWeightRatio", W > 0 ? mean()/W : 0.0);
    s.add("pressureDropStepNoise", stepNoise());
    // an uncorrelated fluctuation is no bed's: with a dense gas the incompressible pressure answers
    // each step's void-fraction change at once (the 21-bar bed: std 328 Pa, step to step
    // uncorrelated; with densityModel idealGas 179 Pa, lag-one autocorrelation 0.74)
    if (!noiseWarned_ && nDp_ >= 200 && stepNoise() > 0.6 && deviation() > 0.05*W)
    {
        noiseWarned_ = true;
        WarningInFunction
            << "the bed pressure drop's fluctuation (std " << deviation() << " Pa, " << deviation()/W
            << " of the buoyant weight) is noise from step to step (pressureDropStepNoise " << stepNoise()
            << "; 1: uncorrelated, a bubbling bed's signal about 0.2), so its std is not the bed's. With"
            << " densityModel constant the incompressible gas answers each step's void-fraction change at once,"
            << " and a dense gas makes that large: densityModel idealGas (face form) carries it through the gas"
            << endl;
    }
}


template class bedMonitor<2>;
template class bedMonitor<3>;

} // End namespace Foam
