// postProcessing/summary.json of a coupled run (each part adds its keys) and the void-fraction profile.
#include "dpm/diagnostics/choiceSummary.hpp"
#include "dpm/diagnostics/fluxSummary.hpp"
#include "dpmCouplingOf.H"
#include "OFstream.H"

namespace Foam
{

template<int D>
void dpmCouplingOf<D>::writeSummary(const std::string& stopped) const
{
    const auto& sim = phase_.sim();
    const auto& st = sim.stats();
    const double wall = clock_.elapsedTime();
    const double simulated = sim.time() - start_.startTime;
    dpm::Summary s;
    if (!stopped.empty()) s.add("stopped", stopped);         // before endTime: how
    s.add("nParticles", static_cast<long long>(sim.particles().size()));
    dpm::addFluxSummary(s, sim);
    s.add("particleModel", sim.model().type());
    dpm::addChoiceSummary(s, sim.modelChoice());
    for (const auto& [name, value] : sim.model().figures()) s.add("model_" + name, value);
    s.add("simulatedTime", simulated);
    s.add("wallTime", wall);
    s.add("wallSecondsPerSimulatedSecond", simulated > 0 ? wall/simulated : 0.0);
    s.add("cpuTime", static_cast<double>(std::clock() - cpuStart_)/CLOCKS_PER_SEC);
    // this run's collisions and wall time (a restart restores the earlier runs' counters:
    // statsAtStart_), and the whole history's collisions since the fill
    const auto& s0 = statsAtStart_;
    const long long collisions = st.collisions() - s0.collisions();
    s.add("collisions", collisions);
    s.add("particleParticleCollisions", static_cast<long long>(st.particleCollisions - s0.particleCollisions));
    s.add("particleWallCollisions", static_cast<long long>(st.wallCollisions - s0.wallCollisions));
    s.add("collisionsSinceFill", static_cast<long long>(st.collisions()));
    s.add("tcElasticCollisions", static_cast<long long>(st.tcElasticCollisions - s0.tcElasticCollisions));
    s.add("collisionsPerWallSecond", wall > 0 ? collisions/wall : 0.0);
    // where the wall time goes: coupling kernels, the particle step's parts, the rest (gas)
    const double predict = st.predictSeconds - s0.predictSeconds, list = st.listSeconds - s0.listSeconds;
    const double events = st.eventSeconds - s0.eventSeconds, particleStep = predict + list + events;
    const couplingTimes& coupling = phase_.couplingSeconds();
    s.add("couplingWallTime", coupling.total());
    for (std::size_t k = 0; k < couplingKernelKeys.size(); ++k) s.add(couplingKernelKeys[k], coupling.seconds(k));
    s.add("eventRepredictionWallTime", predict);
    s.add("neighbourListWallTime", list);
    s.add("collisionWallTime", events);
    s.add("gasSolveAndOtherWallTime", wall - coupling.total() - particleStep);
    s.add("gasDensity", gas_.density);
    s.add("gasViscosity", gas_.viscosity);
    s.add("particleDiameter", phase_.system().particleDiameter);
    s.add("particleDensity", phase_.system().particleDensity);
    s.add("uMf", phase_.uMf());
    s.add("terminalVelocity", phase_.uTerminal());
    s.add("superficialVelocity", inlet_.superficial(phase_.now()));
    if (last_) inlet_.addTo(s, last_->U, voidFraction_.eps());
    const label in = coupling_.inletPatch(), out = coupling_.outletPatch;
    if (out >= 0 && last_)
    {
        // what leaves through the outlet, and the absolute pressures at both ends (with
        // densityModel idealGas the volume flow grows as the pressure falls)
        s.add("superficialOutflow_" + mesh_.boundary()[out].name(), gSum(last_->alphaPhi.boundaryField()[out]));
        auto patchMean = [&](label patch)
        {
            const scalarField& A = mesh_.magSf().boundaryField()[patch];
            return gSum(A*last_->p.boundaryField()[patch])/gSum(A) + gas_.operatingPressure;
        };
        if (in >= 0) s.add("inletPressureAbsolute", patchMean(in));
        s.add("outletPressureAbsolute", patchMean(out));
    }
    s.add("densityModel", std::string(gas_.idealGas ? "idealGas" : "constant"));
    bed_.addTo(s);
    momentum_->addTo(s);
    forces_.addTo(s);
    const auto& part = sim.particles();
    const char* axis[] = {"X", "Y", "Z"};
    for (int d = 0; d < D; ++d)
    {
        double mv = 0, m = 0;
        for (std::size_t i = 0; i < part.size(); ++i) { mv += part.mass[i]*part.v[d][i]; m += part.mass[i]; }
        s.add(std::string("meanParticleVelocity") + axis[d], m > 0 ? mv/m : 0.0);
    }
    const std::vector<double>& eps = voidFraction_.eps();
    double epsSum = 0;
    for (double e : eps) epsSum += e;
    s.add("meanVoidFraction", eps.empty() ? 1.0 : epsSum/eps.size());
    s.add("dissipatedEnergy", st.dissipation.total());
    s.add("externalWork", sim.externalWork());
    // the grid, for post-processing scripts (bin/plotBed)
    const auto& grid = phase_.grid();
    for (int d = 0; d < D; ++d)
    {
        s.add(std::string("gridCells") + axis[d], static_cast<long long>(grid.n[d]));
        s.add(std::string("domainMin") + axis[d], grid.lo[d]);
        s.add(std::string("domainMax") + axis[d], grid.hi[d]);
    }
    if (outletAxis_ >= 0) s.add("maxParticlesAtOutlet", maxAtOutlet_);
    s.add("statisticsStartTime", coupling_.statisticsStartTime);
    diagnostics_->addTo(s);
    s.write(mesh_.time().globalPath()/"postProcessing"/"summary.json");
    writeVoidFractionProfile();
}


template<int D>
void dpmCouplingOf<D>::writeVoidFractionProfile() const
{
    OFstream os(mesh_.time().globalPath()/"postProcessing"/"voidFractionProfile.dat");
    os << "# height voidFraction (layer mean over the cells)" << nl;
    const auto& grid = phase_.grid();
    const std::vector<double>& eps = voidFraction_.eps();
    const int nz = grid.n[D - 1], perLayer = grid.nCells()/nz;
    for (int k = 0; k < nz; ++k)
    {
        double sum = 0;
        for (int c = k*perLayer; c < (k + 1)*perLayer; ++c) sum += eps[c];
        os << grid.centre(D - 1, k) << ' ' << sum/perLayer << nl;
    }
}


template void dpmCouplingOf<2>::writeSummary(const std::string&) const;
template void dpmCouplingOf<3>::writeSummary(const std::string&) const;

} // End namespace Foam
