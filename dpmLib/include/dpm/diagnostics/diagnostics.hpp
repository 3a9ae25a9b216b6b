// Run-time diagnostics switched on by name: energy budget and flow-structure time
// series (.dat under postProcessing/) and particle snapshots (HDF5 + XDMF).
#pragma once
#include "dpm/diagnostics/energyBudget.hpp"
#include "dpm/diagnostics/flowStructure.hpp"
#include "dpm/io/particleOutput.hpp"
#include "dpm/diagnostics/probes.hpp"
#include "dpm/models/simulation.hpp"
#include "dpm/io/summary.hpp"
#include "dpm/io/timeSeries.hpp"
#include "dpm/diagnostics/tracers.hpp"
#include "dpm/diagnostics/tableA1.hpp"

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

struct DiagnosticsSettings
{
    bool energyBudget = false;      // energyBudget.dat, eqs. 2.57-2.64
    bool flowStructure = false;     // flowStructure.dat: 2.51-2.55, 3.2-3.8, collision frequency
    bool particleOutput = false;    // particles/particles_<k>.h5 and particles.xdmf at write times
    double sampleInterval = 0;      // s between rows of the .dat files (0: every step)
    std::vector<std::array<double, 3>> probes;  // void-fraction probe points (hardSphereFoam)
    int histogramBins = 50;         // of each probe's void-fraction histogram over [0, 1]
    std::vector<long long> tracers; // particle ids followed (hardSphereFoam)
    double statisticsStartTime = 0; // Table A1's window starts here (energyBudget)
    double voidFractionMf = 0.4;    // eps_mf of Table A1's E_pot,mf (Table 3.1)
    double particlePlaneZ = 0;      // 2-D: z of the particle snapshots (hardSphereFoam: mid-slab)
    bool any() const
    { return energyBudget || flowStructure || particleOutput || !probes.empty() || !tracers.empty(); }
};

//- One writer per run; every part costs nothing when its switch is off.
template<int D>
class Diagnostics
{
public:
    //- `grid` (may be null for runs without gas) defines the cells of the flow-structure
    //  measures; `dir` is the postProcessing directory. Checks the settings (probes,
    //  tracers) and opens nothing: a refused run leaves earlier output as it was.
    Diagnostics(const DiagnosticsSettings& s, const Simulation<D>& sim, const FluidGrid<D>* grid,
                const std::string& dir);
    //- Creates `dir` and opens the series, once every check has passed. A restart calls
    //  restore() first and passes the restart time (the files keep their rows up to it);
    //  a new run (restartTime < 0) writes its first rows.
    void openOutput(double restartTime = -1);

    //- After every step; `voidFraction` per cell (may be null).
    void sample(const std::vector<double>* voidFraction);
    //- At write times: the particle snapshot.
    void writeParticles();
    //- Final values into the run summary.
    void addTo(Summary& s) const;
    //- Accumulated state for an exact restart.
    void save(StateSink& w) const;
    void restore(const StateSource& r);

private:
    template<class Self> static auto stateEntries(Self& s);
    void writeEnergyRow();
    void writeFlowRow(const std::vector<double>* voidFraction);
    void startTableA1();
    void sampleTableA1(const EnergyBudgetRow& r);
    FluidGrid<D> cellsForMeasures() const;

    DiagnosticsSettings s_;
    const Simulation<D>& sim_;
    FluidGrid<D> grid_;
    std::string dir_;
    std::unique_ptr<EnergyBudget<D>> budget_;
    TableA1Window tableA1_;
    std::unique_ptr<ParticleSeries> series_;
    std::unique_ptr<VoidFractionProbes<D>> probes_;
    std::unique_ptr<Tracers<D>> tracers_;
    TimeSeriesFile energyFile_, flowFile_;
    double nextSample_ = 0, lastSampleTime_ = 0, maxClosure_ = 0;
    long long lastParticleCollisions_ = 0;
    FlowStructure startFlow_, lastFlow_;
    double startRotational_ = 0, startPotential_ = 0, startDissipation_ = 0, lastFroudeDissipation_ = 0, lastFluctuation_ = 0, lastFrequency_ = 0;
};

} // namespace dpm
