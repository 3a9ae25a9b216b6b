// The coupling for dimension D: owns the particle phase and one object per exchanged or monitored quantity.
#ifndef dpmCouplingOf_H
#define dpmCouplingOf_H

#include <ctime>
#include "dpmCoupling.H"
#include "IOdictionary.H"
#include "clockTime.H"
#include "progressMeter.H"
#include "bedMonitor.H"
#include "couplingSettings.H"
#include "forceBalance.H"
#include "inletVelocity.H"
#include "momentumExchange.H"
#include "particleCloud.H"
#include "particleFields.H"
#include "particlePhase.H"
#include "voidFractionExchange.H"

#include "dpm/diagnostics/diagnostics.hpp"
#include "dpm/run/particleRun.hpp"

namespace Foam
{

template<int D>
class dpmCouplingOf final : public dpmCoupling
{
public:
    dpmCouplingOf(const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gas,
                  bool faceMomentum);

    const gasProperties& gas() const override { return gas_; }
    void voidFraction(volScalarField& alpha) override { voidFraction_.write(alpha); }
    void dragCoefficients(gasFields& f) override { momentum_->coefficients(f); }
    void setInletVelocity(const volScalarField& alpha, volVectorField& U) const override { inlet_.set(alpha, U); }
    void evolve(const gasFields& f) override;
    void startOutput() override;
    void write() override;
    void prepareWrite() override;
    //- After the gas fields (and OpenFOAM's uniform/time): the cloud, then the state, last
    //  (a time directory without uniform/time was never written: restartPoint.H)
    void saveRestartPoint() const override { cloud_.write(); saveState(); }
    void writeSummary(const std::string& stopped) const override;
    bool restarted() const override { return restartTime_ >= 0; }

private:
    //- <time>/uniform/dpmState.h5 of the current time.
    fileName stateFile() const { return mesh_.time().timePath()/"uniform"/"dpmState.h5"; }
    //- restartState.C: the simulation, the diagnostics and what the coupling accumulates,
    //  by name, so that a restart from this write time continues bit-identically.
    void saveState() const;
    void restoreState();
    //- The particle step of DT (or a frozen bed's hold); dpmLib errors are fatal.
    void stepParticles();
    //- A warning when particles move more than a cell in one step.
    void checkParticleSpeed() const;
    //- runGuard.C: the side of the box the outlet patch is on, and warnings when particles
    //  reach it (a wall for particles) or the collisions per step jump (a stall).
    void locateOutlet();
    void checkStall(long long collisions, double wallSeconds);
    void writeProgress();
    //- A fatal error when controlDict's deltaT was changed during the run.
    void checkDeltaT() const;
    void writeVoidFractionProfile() const;

    const fvMesh& mesh_;
    const gasProperties gas_;
    const couplingSettings coupling_;
    const double restartTime_;              //- the time the run continues from (-1: a new run)
    particlePhase<D> phase_;
    voidFractionExchange<D> voidFraction_;
    std::unique_ptr<momentumExchange<D>> momentum_;
    inletVelocity inlet_;
    bedMonitor<D> bed_;
    forceBalance<D> forces_;
    particleFields<D> fields_;
    particleCloud<D> cloud_;
    std::unique_ptr<dpm::Diagnostics<D>> diagnostics_;
    dpm::RunStart start_;
    //- The engine's counters and timings when this run started (a restart restores the
    //  earlier runs'): the summary and the progress line count this run's only
    dpm::EngineStats statsAtStart_;
    clockTime clock_;
    std::clock_t cpuStart_ = std::clock();  //- the process's CPU time at the clock's start
    progressMeter progress_;
    //- Rows of the .dat series every diagnostics sampleInterval (0: every step); the
    //  force balance is the mean since the last row. The statistics use every step.
    double rowInterval_ = 0, nextRow_ = -1;
    bool rowDue_ = true;
    const gasFields* last_ = nullptr;       //- the fields of the last evolve (summary)
    int outletAxis_ = -1;                   //- the outlet's box side: axis, and hi (or lo)
    bool outletHi_ = true;
    long long atOutlet_ = 0, maxAtOutlet_ = 0, outletWarned_ = 0;  //- particles touching the outlet: now, at most, at the last warning
    double collisionsMean_ = 0, wallMean_ = 0;  //- running means per step (stall guard)
    long steps_ = 0;
    double lastStallWarning_ = -1;
    bool enduringWarned_ = false;           //- the note on enduring contacts, once a run
};

} // End namespace Foam

#endif
