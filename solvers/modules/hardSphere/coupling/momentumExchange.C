// The parts of the momentum exchange both forms share: drag coefficients, the exchange check, its series.
#include "momentumExchange.H"
#include "cellMomentumExchange.H"
#include "couplingError.H"
#include "faceMomentumExchange.H"

#include "dpm/core/error.hpp"
#include "dpm/io/timeSeries.hpp"

#include <numeric>

namespace Foam
{

template<int D>
std::unique_ptr<momentumExchange<D>> momentumExchange<D>::New
(
    particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, bool faceMomentum, double restartTime
)
{
    if (faceMomentum) return std::make_unique<faceMomentumExchange<D>>(phase, voidFraction, restartTime);
    if (phase.coupling().interstitialGasVelocityAtParticle)
    {
        couplingFatal("particleGasVelocity interstitial in the coupling dictionary of constant/dpmProperties"
                      " needs the face form (faceMomentum yes in system/fvSolution's PIMPLE): the cell form's"
                      " gas velocity at a particle is the interpolated interstitial cell velocity already");
    }
    return std::make_unique<cellMomentumExchange<D>>(phase, voidFraction, restartTime);
}


template<int D>
momentumExchange<D>::momentumExchange
(
    particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, double restartTime
)
:
    phase_(phase), voidFraction_(voidFraction), restartTime_(restartTime)
{}


template<int D>
void momentumExchange<D>::openSeries()
{
    std::vector<std::string> columns{"time"};
    for (const char* part : {"gasLoss", "particleGain"})
        for (int d = 0; d < D; ++d) columns.push_back(std::string(part) + "XYZ"[d]);
    columns.push_back("relativeDifference");
    file_ = dpm::openTimeSeries
    (
        phase_.mesh().time().globalPath()/"postProcessing"/"momentumExchange.dat", columns, restartTime_
    );
}


template<int D>
void momentumExchange<D>::buildWeights()
{
    weights_.build(phase_.grid(), phase_.sim().particles().r);
}


template<int D>
void momentumExchange<D>::coefficients(gasFields& f)
{
    const auto tw = std::chrono::steady_clock::now();
    buildWeights();
    phase_.addCouplingTime(couplingKernel::gridWeights, tw);
    const auto t0 = std::chrono::steady_clock::now();
    setCoefficients(f);
    phase_.addCouplingTime(couplingKernel::dragCoefficients, t0);
    f.alphaPhi = f.alphaf*f.phi;
}


template<int D>
void momentumExchange<D>::particleForces(const gasFields& f, const volVectorField* gradP)
{
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t n = phase_.sim().particles().size();
    for (int d = 0; d < D; ++d)
    {
        phase_.dragForce().a[d].assign(n, 0.0);
        phase_.pressureForce().a[d].assign(n, 0.0);
    }
    gasLoss_ = {};
    particleGain_ = {};
    setParticleForces(f, gradP);
    double mag2 = 0, diff2 = 0;
    for (int d = 0; d < D; ++d)
    {
        mag2 += particleGain_[d]*particleGain_[d];
        diff2 += (gasLoss_[d] - particleGain_[d])*(gasLoss_[d] - particleGain_[d]);
    }
    maxExchangeError_ = std::max(maxExchangeError_, mag2 > 0 ? std::sqrt(diff2/mag2) : 0.0);
    const double Ksum = std::accumulate(Kp_.begin(), Kp_.end(), 0.0);
    for (int d = 0; d < D; ++d) meanSlip_[d] = Ksum > 0 ? particleGain_[d]/Ksum : 0.0;   // drag-weighted u - v
    phase_.addCouplingTime(couplingKernel::particleForces, t0);
}


template<int D>
void momentumExchange<D>::interpolateAtParticles(const gasFields& f)
{
    const auto& p = phase_.sim().particles();
    epsP_.resize(p.size());
    if (phase_.coupling().cellVoidFractionAtParticle)
    {
        // particleVoidFraction cell: the void fraction of the cell holding the centre
        const scalarField& alpha = f.alpha.primitiveField();
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            std::array<double, D> x;
            for (int d = 0; d < D; ++d) x[d] = p.r[d][i];
            const int cell = phase_.grid().cellOf(x);
            if (cell < 0) couplingFatal("particle " + std::to_string(i) + " lies outside the mesh");
            epsP_[i] = alpha[cell];
        }
    }
    else
    {
        weights_.interpolate(f.alpha.primitiveField().cdata(), epsP_);
    }
    if (phase_.gas().idealGas) weights_.interpolate(f.rhoGas.primitiveField().cdata(), rhoP_);
}


template<int D>
double momentumExchange<D>::particleDragCoefficient(std::size_t i, double slip) const
{
    const auto& p = phase_.sim().particles();
    dpm::DragState state;
    state.voidFraction = std::min(epsP_[i], phase_.coupling().maxVoidFractionForDrag);
    state.slip = slip;
    state.diameter = 2*p.radius[i];
    state.gasDensity = rhoP_.empty() ? phase_.gas().density : rhoP_[i];
    state.gasViscosity = phase_.gas().viscosity;
    try
    {
        return phase_.coupling().drag->forceCoefficient(state);
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(std::string(e.what()) + " (particle " + std::to_string(p.id[i]) + " at t = "
                    + std::to_string(phase_.now()) + " s)");
    }
}


template<int D>
void momentumExchange<D>::writeRow(double time)
{
    std::vector<double> row{time};
    for (int d = 0; d < D; ++d) row.push_back(gasLoss_[d]);
    for (int d = 0; d < D; ++d) row.push_back(particleGain_[d]);
    double m = 0, e = 0;
    for (int d = 0; d < D; ++d) { m += sqr(particleGain_[d]); e += sqr(gasLoss_[d] - particleGain_[d]); }
    row.push_back(m > 0 ? std::sqrt(e/m) : 0.0);
    dpm::writeTimeSeriesRow(file_, row);
}


template<int D>
void momentumExchange<D>::save(dpm::StateSink& w) const
{
    w.put("coupling.maxMomentumExchangeRelativeError", maxExchangeError_);
}


template<int D>
void momentumExchange<D>::restore(const dpm::StateSource& r)
{
    maxExchangeError_ = r.scalar("coupling.maxMomentumExchangeRelativeError");
}


template<int D>
void momentumExchange<D>::addTo(dpm::Summary& s) const
{
    s.add("maxMomentumExchangeRelativeError", maxExchangeError_);
    const char* axis[] = {"X", "Y", "Z"};
    for (int d = 0; d < D; ++d) s.add(std::string("meanSlipVelocity") + axis[d], meanSlip_[d]);
}


template class momentumExchange<2>;
template class momentumExchange<3>;

} // End namespace Foam
