// Gas <-> particles momentum: one interface for the cell form (pU/) and the face form (pUf/), chosen once.
#ifndef momentumExchange_H
#define momentumExchange_H

#include "gasFields.H"
#include "particlePhase.H"
#include "voidFractionExchange.H"

#include "dpm/core/state.hpp"
#include "dpm/coupling/gridWeights.hpp"
#include "dpm/io/summary.hpp"
#include "dpm/io/timeSeries.hpp"

#include <array>
#include <fstream>
#include <memory>
#include <vector>

namespace Foam
{

template<int D>
class momentumExchange
{
public:
    //- The cell form, or the face form (faceMomentum yes in PIMPLE).
    static std::unique_ptr<momentumExchange> New(particlePhase<D>& phase,
                                                 const voidFractionExchange<D>& voidFraction,
                                                 bool faceMomentum, double restartTime);
    virtual ~momentumExchange() = default;

    //- Opens postProcessing/momentumExchange.dat (cut at the restart time), once every
    //  check of the run has passed.
    void openSeries();

    //- Before the gas solve: the drag coefficients of every particle (eq. 2.34) spread to
    //  the gas as the form's implicit coefficient and explicit part, the face void fraction,
    //  and the superficial flux alphaPhi = alphaf phi.
    void coefficients(gasFields& f);

    //- After the gas solve: drag and -Vp grad p on every particle from the new gas fields
    //  (gradP: the cell pressure gradient, needed by the cell form only), and what the gas
    //  lost, which equals what the particles gained to round-off.
    void particleForces(const gasFields& f, const volVectorField* gradP);

    //- Whether particleForces needs the cell pressure gradient.
    virtual bool needsCellPressureGradient() const = 0;

    //- A row of postProcessing/momentumExchange.dat (gas loss, particle gain, difference).
    void writeRow(double time);
    void save(dpm::StateSink& w) const;
    void restore(const dpm::StateSource& r);
    void addTo(dpm::Summary& s) const;

protected:
    momentumExchange(particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, double restartTime);

    //- The particles' interpolation weights for this step (cell weights; the face form adds
    //  its face weights), timed apart as the gridWeights kernel.
    virtual void buildWeights();
    virtual void setCoefficients(gasFields& f) = 0;
    virtual void setParticleForces(const gasFields& f, const volVectorField* gradP) = 0;

    //- Kp = Vp beta/(1 - eps) of particle i (eq. 2.34) at its void fraction and slip, by
    //  the drag law's checked entry point: a fatal error names the particle and state.
    double particleDragCoefficient(std::size_t i, double slip) const;
    //- epsP_ (and with densityModel idealGas rhoP_) at the particles, by weights_.
    void interpolateAtParticles(const gasFields& f);

    particlePhase<D>& phase_;
    const voidFractionExchange<D>& voidFraction_;
    dpm::GridWeights<D> weights_;
    std::vector<double> Kp_, epsP_, rhoP_;
    std::array<double, D> gasLoss_{}, particleGain_{}, meanSlip_{};
    double maxExchangeError_ = 0;

private:
    const double restartTime_;
    dpm::TimeSeriesFile file_;
};

} // End namespace Foam

#endif
