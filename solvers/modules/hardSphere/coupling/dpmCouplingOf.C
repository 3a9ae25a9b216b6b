// The coupling's construction and its time step: gas forces on the particles, their step, series, progress.
#include "dpmCouplingOf.H"
#include "couplingError.H"
#include "dpmDictionary.H"
#include "fvc.H"
#include "OSspecific.H"
#include "Switch.H"

#include <sstream>

#include "dpm/core/error.hpp"
#include "dpm/diagnostics/choiceSummary.hpp"

namespace Foam
{

namespace
{

bool diagnosticsSwitch(const dictionary& props, const word& name)
{
    return props.subOrEmptyDict("diagnostics").getOrDefault<Switch>(name, false);
}

double restartTimeOf(const Time& t)
{
    return isFile(t.timePath()/"uniform"/"dpmState.h5") ? t.value() : -1;
}

} // End anonymous namespace


template<int D>
dpmCouplingOf<D>::dpmCouplingOf
(
    const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gas, bool faceMomentum
)
:
    mesh_(mesh),
    gas_(gas),
    coupling_(couplingSettings::read(props.subDict("coupling"), mesh)),
    restartTime_(restartTimeOf(mesh.time())),
    phase_(mesh, props, g, gas_, coupling_),
    voidFraction_(phase_),
    momentum_(momentumExchange<D>::New(phase_, voidFraction_, faceMomentum, restartTime_)),
    inlet_(mesh, coupling_, phase_.uMf()),
    bed_(phase_, voidFraction_, inlet_, restartTime_),
    forces_(phase_, restartTime_),
    fields_(phase_, diagnosticsSwitch(props, "particleFields"), diagnosticsSwitch(props, "timeAverages")),
    cloud_(phase_, diagnosticsSwitch(props, "cloud") ? "particles" : ""),
    progress_(mesh.time().value(), mesh.time().endTime().value(), dpmDictionary::readProgressInterval(props))
{
    dpm::DiagnosticsSettings ds = dpmDictionary::readDiagnostics(props, {"particleFields", "timeAverages", "cloud"});
    // 2-D particle snapshots in the slab's mid-plane, where the cloud's particles lie too
    ds.particlePlaneZ = cloud_.planeZ();
    // Table A1's window and E_pot,mf: the coupling's statistics window and eps_mf
    ds.statisticsStartTime = coupling_.statisticsStartTime;
    ds.voidFractionMf = coupling_.minimumFluidizationVoidFraction;
    rowInterval_ = ds.sampleInterval;
    try
    {
        diagnostics_ = std::make_unique<dpm::Diagnostics<D>>
        (
            ds, phase_.sim(), &phase_.grid(), mesh_.time().globalPath()/"postProcessing"
        );
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(std::string(e.what()) + " (diagnostics in constant/dpmProperties)");
    }
    start_ = dpm::RunStart{phase_.sim().energies(), 0.0, phase_.sim().time()};
    bed_.measure("initial");
    Info<< "Particle model: " << phase_.sim().model().description().c_str() << nl
        << "Particles: " << label(phase_.sim().particles().size()) << ", gas density " << gas_.density << " kg/m3"
        << ", u_mf (Ergun force balance) = " << phase_.uMf() << " m/s, terminal velocity "
        << phase_.uTerminal() << " m/s"
        << ", inlet superficial velocity " << inlet_.superficial(phase_.now()) << " m/s" << nl
        << "Buoyant weight per area: " << phase_.buoyantWeightPerArea() << " Pa" << endl;
    if (restarted()) restoreState();
    if (const dpm::ModelChoice* c = phase_.sim().modelChoice())
    {
        Info<< dpm::describeChoice(*c).c_str() << endl;
    }
    statsAtStart_ = phase_.sim().stats();
    locateOutlet();
}


template<int D>
void dpmCouplingOf<D>::startOutput()
{
    try
    {
        bed_.openSeries();
        momentum_->openSeries();
        forces_.openSeries();
        diagnostics_->openOutput(restartTime_);
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(e.what());
    }
}


template<int D>
void dpmCouplingOf<D>::prepareWrite()
{
    fields_.update(voidFraction_.eps());
    try { diagnostics_->writeParticles(); }
    catch (const dpm::Error& e) { couplingFatal(e.what()); }
}


template<int D>
void dpmCouplingOf<D>::evolve(const gasFields& f)
{
    const auto t0 = std::chrono::steady_clock::now();
    checkDeltaT();
    last_ = &f;
    rowDue_ = reached(phase_.now(), nextRow_, phase_.deltaT());
    // the cell pressure gradient: the cell form's particle force, and a column of the rows
    tmp<volVectorField> gradP;
    if (momentum_->needsCellPressureGradient() || rowDue_) gradP = fvc::grad(f.p);
    if (rowDue_) forces_.setCellPressureForce(voidFraction_.eps(), gradP());
    phase_.addCouplingTime(couplingKernel::pressureGradient, t0);
    momentum_->particleForces(f, gradP.valid() ? &gradP() : nullptr);
    stepParticles();
    checkParticleSpeed();
    bed_.sample(f.p);
    const bool statisticsStart = forces_.update(rowDue_, bed_.pressureDrop());
    diagnostics_->sample(&voidFraction_.eps());
    fields_.afterStep(voidFraction_.eps());
    if (forces_.statisticsStarted() && rowDue_) fields_.accumulate(voidFraction_.eps(), f.U, f.p);
    if (mesh_.time().writeTime()) prepareWrite();
    // the settled bed; last, since it recomputes the void fraction from the moved particles
    // (everything above samples the step's own, the gas's alpha)
    if (statisticsStart && coupling_.statisticsStartTime > 0) bed_.measure("at statisticsStartTime");
}


template<int D>
void dpmCouplingOf<D>::stepParticles()
{
    auto& sim = phase_.sim();
    const auto before = sim.stats().collisions();
    const auto t0 = std::chrono::steady_clock::now();
    try
    {
        if (coupling_.frozenParticles) sim.hold(); else sim.step();
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(e.what());
    }
    const double gasTime = mesh_.time().value();
    if (std::abs(sim.time() - gasTime) > 1e-6*phase_.deltaT())
    {
        std::ostringstream os;
        os << "the particles' clock is at " << sim.time() << " s after the step, the gas's at " << gasTime
           << " s: the particles and the gas no longer step together (a state file from another case?)";
        couplingFatal(os.str());
    }
    Info<< "Particles: " << label(sim.stats().collisions() - before) << " collisions this step, "
        << label(sim.stats().collisions()) << " in all" << endl;
    checkStall(sim.stats().collisions() - before,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}


template<int D>
void dpmCouplingOf<D>::checkDeltaT() const
{
    const double dt = mesh_.time().deltaTValue();
    if (std::abs(dt - phase_.deltaT()) <= 1e-9*phase_.deltaT()) return;
    std::ostringstream os;
    os << "deltaT in system/controlDict changed during the run to " << dt << " s (runTimeModifiable): the"
       << " particles step with the " << phase_.deltaT() << " s of the start. Put deltaT back, or stop"
       << " (stopAt writeNow) and restart from the last write time with the new deltaT";
    couplingFatal(os.str());
}


template<int D>
void dpmCouplingOf<D>::checkParticleSpeed() const
{
    const auto& part = phase_.sim().particles();
    double vmax = 0;
    for (std::size_t i = 0; i < part.size(); ++i)
        for (int d = 0; d < D; ++d) vmax = std::max(vmax, std::abs(part.v[d][i]));
    const auto& h = phase_.grid().h;
    const double hMin = *std::min_element(h.begin(), h.end());
    if (vmax*phase_.deltaT() > hMin)
    {
        WarningInFunction
            << "particles move up to " << vmax*phase_.deltaT() << " m in one step, more than a cell ("
            << hMin << " m): reduce deltaT" << endl;
    }
}


template<int D>
void dpmCouplingOf<D>::write()
{
    writeProgress();
    if (rowDue_)
    {
        const double t = phase_.now();
        nextRow_ = t + rowInterval_;
        bed_.writeRow(t);
        momentum_->writeRow(t);
    }
    if (mesh_.time().writeTime()) saveRestartPoint();
}


template<int D>
void dpmCouplingOf<D>::writeProgress()
{
    const double t = phase_.now();
    progress_.setEndTime(mesh_.time().endTime().value());
    progress_.step(t, clock_.elapsedTime(), phase_.sim().stats().collisions() - statsAtStart_.collisions(),
                   reached(t, mesh_.time().endTime().value(), phase_.deltaT()));
}


template class dpmCouplingOf<2>;
template class dpmCouplingOf<3>;

} // End namespace Foam
