// Coupling of the OpenFOAM gas to the dpmLib particle phase (see dpmCoupling.H).
#include "dpmCoupling.H"
#include "dpmDictionary.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "fvc.H"
#include "cyclicPolyPatch.H"
#include "Switch.H"
#include "Function1.H"

#include <chrono>
#include <numeric>

#include "dpm/cellAverages.hpp"
#include "dpm/diagnostics.hpp"
#include "dpm/drag/dragLaw.hpp"
#include "dpm/error.hpp"
#include "dpm/fluidGrid.hpp"
#include "dpm/fluidization.hpp"
#include "dpm/gridWeights.hpp"
#include "dpm/momentumBudget.hpp"
#include "dpm/particleRun.hpp"
#include "dpm/simulation.hpp"
#include "dpm/stateFile.hpp"
#include "dpm/timeSeries.hpp"
#include "dpm/summary.hpp"
#include "dpm/voidFraction.hpp"

namespace Foam
{

//- Gas properties of constant/gasProperties (isothermal ideal gas, eq. 2.43).
struct gasProperties
{
    scalar viscosity, molarMass, temperature, operatingPressure, density;
    bool idealGas = false;      //- densityModel idealGas: rho = (p0 + p) M/(R T) per cell
    //- d rho/d p of the ideal gas, M/(R T) (0 for a constant density)
    scalar compressibility() const
    { return idealGas ? density/operatingPressure : 0.0; }
};

class dpmCoupling::phase
{
public:
    gasProperties gas;
    virtual ~phase() = default;
    virtual void voidFraction(volScalarField& alpha) = 0;
    virtual void dragCoefficients(const volVectorField&, const volScalarField&, volScalarField&, volVectorField&) = 0;
    virtual void faceDragCoefficients(const surfaceScalarField&, const volScalarField&, surfaceScalarField&,
                                      surfaceScalarField&, surfaceScalarField&) = 0;
    virtual void setInletVelocity(const volScalarField& alpha, volVectorField& U) const = 0;
    virtual void evolve(const volVectorField& U, const volScalarField& p, const surfaceScalarField& alphaPhi) = 0;
    virtual void write() = 0;
    virtual void writeSummary() const = 0;
    virtual bool restarted() const = 0;
    virtual void setGasDensity(const volScalarField& rho) = 0;
};

namespace
{

using steadyClock = std::chrono::steady_clock;

double secondsSince(steadyClock::time_point t0)
{
    return std::chrono::duration<double>(steadyClock::now() - t0).count();
}

[[noreturn]] void fatal(const std::string& what)
{
    FatalErrorInFunction << what << exit(FatalError);
    std::abort();
}

gasProperties readGasProperties(const Time& runTime)
{
    IOdictionary dict
    (
        IOobject("gasProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    dpmDictionary::checkKeywords
    (
        dict, {"viscosity", "molarMass", "temperature", "operatingPressure", "densityModel"}
    );
    const word model = dict.getOrDefault<word>("densityModel", "constant");
    if (model != "constant" && model != "idealGas")
    {
        FatalIOErrorInFunction(dict)
            << "densityModel " << model << " in " << dict.name() << " must be constant (rho = p0 M/(R T)"
            << " at the operating pressure, eq. 2.43) or idealGas (rho = (p0 + p) M/(R T) per cell)"
            << exit(FatalIOError);
    }
    gasProperties g;
    g.idealGas = model == "idealGas";
    g.viscosity = dict.getOrDefault<scalar>("viscosity", 1.8e-5);
    g.molarMass = dict.getOrDefault<scalar>("molarMass", 28.8e-3);
    g.temperature = dict.getOrDefault<scalar>("temperature", 293);
    g.operatingPressure = dict.getOrDefault<scalar>("operatingPressure", 1e5);
    if (!(g.viscosity > 0 && g.molarMass > 0 && g.temperature > 0 && g.operatingPressure > 0))
    {
        FatalIOErrorInFunction(dict)
            << "viscosity, molarMass, temperature and operatingPressure in " << dict.name()
            << " must be > 0" << exit(FatalIOError);
    }
    g.density = dpm::idealGasDensity(g.operatingPressure, g.molarMass, g.temperature);
    return g;
}

//- The uniform Cartesian grid of the mesh, checked cell by cell.
template<int D>
dpm::FluidGrid<D> meshGrid(const fvMesh& mesh)
{
    if (mesh.nSolutionD() != D || (D == 2 && mesh.solutionD()[vector::Z] != -1))
    {
        fatal
        (
            "dpmProperties says dimension " + std::to_string(D) + " but the mesh solves "
          + std::to_string(mesh.nSolutionD()) + " directions: a 2-D case needs a one-cell-thick"
            " mesh with empty front and back normal to z"
        );
    }
    const boundBox& bb = mesh.bounds();
    const cell& c0 = mesh.cells()[0];
    const boundBox cb(c0.points(mesh.faces(), mesh.points()), false);
    std::array<double, D> lo{}, hi{};
    std::array<int, D> n{};
    for (int d = 0; d < D; ++d)
    {
        lo[d] = bb.min()[d];
        hi[d] = bb.max()[d];
        n[d] = std::max(1L, std::lround((hi[d] - lo[d])/cb.span()[d]));
    }
    // a cyclic patch pair normal to a direction makes it periodic for gas and particles
    std::array<bool, D> periodic{};
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(pp) || pp.empty()) continue;
        const vector nf = pp.faceAreas()[0]/mag(pp.faceAreas()[0]);
        for (int d = 0; d < D; ++d) if (mag(nf[d]) > 0.999) periodic[d] = true;
    }
    const double depth = bb.span()[vector::Z];
    dpm::FluidGrid<D> grid(lo, hi, n, periodic, depth);
    try
    {
        grid.checkCellCentres(&mesh.C().primitiveField()[0][0], mesh.nCells(), 3);
        const scalarField& V = mesh.V();
        for (label i = 0; i < mesh.nCells(); ++i)
        {
            if (mag(V[i] - grid.cellVolume()) > 1e-6*grid.cellVolume())
            {
                throw dpm::Error("cell " + std::to_string(i) + " has another volume than cell 0");
            }
        }
    }
    catch (const dpm::Error& e)
    {
        fatal(std::string(e.what()) + " (hardSphereFoam needs a uniform Cartesian blockMesh mesh)");
    }
    return grid;
}

label patchIndex(const fvMesh& mesh, const dictionary& dict, const word& key)
{
    const word name = dict.get<word>(key);
    const label id = mesh.boundaryMesh().findPatchID(name);
    if (id < 0)
    {
        FatalIOErrorInFunction(dict)
            << key << ' ' << name << " in " << dict.name() << " is not a patch of the mesh; patches: "
            << mesh.boundaryMesh().names() << exit(FatalIOError);
    }
    return id;
}

template<int D>
class phaseOf final : public dpmCoupling::phase
{
public:
    phaseOf(const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gp,
            bool faceMomentum);

    void voidFraction(volScalarField& alpha) override;
    void dragCoefficients(const volVectorField& U, const volScalarField& alpha,
                          volScalarField& K, volVectorField& KUp) override;
    void setInletVelocity(const volScalarField& alpha, volVectorField& U) const override;
    void faceDragCoefficients(const surfaceScalarField& alphaPhi, const volScalarField& alpha,
                              surfaceScalarField& alphaf, surfaceScalarField& Kf,
                              surfaceScalarField& KUpf) override;
    void evolve(const volVectorField& U, const volScalarField& p, const surfaceScalarField& alphaPhi) override;
    void write() override;
    void writeSummary() const override;
    bool restarted() const override { return restartTime_ >= 0; }
    void setGasDensity(const volScalarField& rho) override { rhoField_ = &rho; }

private:
    void readCoupling(const dictionary& dict);
    double bedPressureDrop(const volScalarField& p) const;
    //- The distributor's superficial velocity now (the first inflow; 0 if none).
    double superficialVelocity() const
    { return inflows_.empty() ? 0.0 : inflows_[0].at(mesh_.time().value()); }
    void writeForceBalance();
    //- This step's rows of bedPressureDrop.dat and momentumExchange.dat.
    void writeRows(double mean, double deviation);
    //- Bed height, void fraction and u_mf at it, now (`when` names the instant in the log).
    void measureBed(const char* when);
    void computeGasVoidFraction();
    //- Layered Ergun pressure drop of the measured bed at the inflow now.
    double ergunBedPressureDrop() const;
    //- Cell form: gas velocity and pressure gradient at the particles from cell values.
    void setGasForcesFromCells(const volVectorField& U, const volVectorField& gradP);
    //- Face form: the same from face values, with the gas's loss from dragKf, dragKUpf.
    void setGasForcesFromFaces(const volScalarField& p, const surfaceScalarField& alphaPhi);
    //- Internal faces of the mesh in the order of dpm::faceStencil, with their normal's sign.
    void buildFaceMap();
    double particleDragCoefficient(std::size_t i, double slip) const;
    void setFaceVoidFraction(const volScalarField& alpha, surfaceScalarField& alphaf) const;
    void copyDragToInflowFaces(surfaceScalarField& Kf, surfaceScalarField& KUpf) const;
    std::size_t internalFaceNear(const vector& x, int d) const;
    //- values[d][k] = field on face k normal to d; an oriented field (a flux, a normal
    //  gradient) is turned to +d, and divided by |Sf| if perArea.
    void faceValues(const surfaceScalarField& field, bool oriented, bool perArea,
                    std::array<std::vector<double>, D>& values) const;
    void startDiagnostics(const IOdictionary& props);
    //- Theta, Us and solidsFraction for the coming write (particleFields on).
    void updateParticleFields();
    void writeVoidFractionProfile() const;

    const fvMesh& mesh_;
    dpm::Settings settings_;
    dpm::FluidGrid<D> grid_;
    std::unique_ptr<dpm::Simulation<D>> sim_;
    dpm::ParticleAcceleration<D>* dragForce_ = nullptr;
    dpm::ParticleAcceleration<D>* pressureForce_ = nullptr;
    std::unique_ptr<dpm::DragLaw> drag_;
    dpm::VoidFractionField vf_;
    dpm::GridWeights<D> weights_;
    std::vector<double> Kp_, epsP_, work_;
    dpm::GasParticleSystem system_;
    //- An inflow patch; its superficial velocity is a Function1 of time (constant,
    //  table, ramp ...) times scale (u_mf for uMfMultiple, else 1).
    struct Inflow
    {
        label patch = -1;
        std::shared_ptr<Function1<scalar>> superficial;
        double scale = 1, fixedEps = -1;
        double at(double t) const { return scale*superficial->value(t); }
    };
    Inflow readInflow(const dictionary& dict) const;
    std::vector<Inflow> inflows_;
    double cellVolume_ = 1, uMf_ = 0, uTerminal_ = 0, maxVoidFractionForDrag_;
    double minVoidFraction_, buoyantWeightPerArea_ = 0, bottomArea_ = 1;
    label inletPatch_ = -1, outletPatch_ = -1;
    // statistics
    double dpSum_ = 0, dpSum2_ = 0, dp_ = 0, maxExchangeError_ = 0;
    long nDp_ = 0;
    std::array<double, D> gasLoss_{}, particleGain_{}, meanSlip_{};
    bool frozen_ = false, virtualDepthVoidFraction_ = false;
    const volVectorField* lastU_ = nullptr;
    double couplingSeconds_ = 0, lastProgress_ = 0;
    double statisticsStart_ = 0, bedVoidFraction_ = -1, uMfBed_ = 0, bedHeight_ = 0, uMfLayered_ = 0;
    std::vector<double> bedCellVoidFraction_;     // void fraction, drag coefficients, particle forces
    dpm::RunStart start_;
    clockTime clock_;
    std::ofstream dpFile_, exchangeFile_, forceFile_;
    //- Restart: the time and state file the run continues from (-1: a new run).
    double restartTime_ = -1;
    fileName stateFile(const Time& t) const { return t.timePath()/"uniform"/"dpmState.h5"; }
    void saveState() const;
    void restoreState();
    dpm::MomentumSnapshot lastSnapshot_, statisticsSnapshot_;
    bool statisticsStarted_ = false;
    //- Vertical -sum over cells of (1 - eps) V grad p: the pressure force the particles
    //  would get if their volume were spread as the void fraction spreads it.
    double cellPressureForce_ = 0;
    //- Rows of bedPressureDrop.dat, momentumExchange.dat, particleForceBalance.dat: every
    //  diagnostics sampleInterval (0: every step); the force balance is the mean since the
    //  last row. The statistics use every step.
    double rowInterval_ = 0, nextRow_ = -1;
    bool rowDue_ = true;
    std::unique_ptr<dpm::Diagnostics<D>> diagnostics_;
    std::unique_ptr<volScalarField> theta_, solidsFraction_;
    std::unique_ptr<volVectorField> Us_;
    // time averages from statisticsStartTime (diagnostics timeAverages on)
    std::unique_ptr<dpm::CellAverages> averages_;
    std::vector<std::unique_ptr<volScalarField>> meanScalars_;   // alpha p solidsFraction Theta
    std::vector<std::unique_ptr<volVectorField>> meanVectors_;   // U Us
    void accumulateAverages(const volVectorField& U, const volScalarField& p);
    void updateAverageFields();
    // face-momentum form
    bool faceMomentum_ = false;
    dpm::FaceWeights<D> faceWeights_;
    std::array<std::vector<label>, D> faceLabel_;
    std::array<std::vector<double>, D> faceSign_, faceJ_, faceGrad_;
    //- Volume of a face's staggered control volume: a cell volume, and half more for the
    //  first and last internal face along the normal, whose volumes take in the
    //  half cells by the boundary (the stencils clamp to them).
    std::array<std::vector<double>, D> faceVolume_;
    const surfaceScalarField* Kf_ = nullptr;
    const surfaceScalarField* KUpf_ = nullptr;
    const surfaceScalarField* alphaf_ = nullptr;
    // local gas density (densityModel idealGas): the field, its value at each particle
    const volScalarField* rhoField_ = nullptr;
    std::vector<double> rhoP_;
    const surfaceScalarField* lastAlphaPhi_ = nullptr;
};

template<int D>
phaseOf<D>::phaseOf(const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gp,
                    bool faceMomentum)
:
    mesh_(mesh),
    settings_(dpmDictionary::readSettings(props, g, mesh.time().deltaTValue(), {"coupling"})),
    grid_(meshGrid<D>(mesh)),
    faceMomentum_(faceMomentum)
{
    if (isFile(stateFile(mesh.time()))) restartTime_ = mesh.time().value();
    if (gp.idealGas && !faceMomentum)
    {
        fatal("densityModel idealGas (constant/gasProperties) needs the face-momentum form:"
              " faceMomentum yes in the PIMPLE dictionary of system/fvSolution");
    }
    gas = gp;
    for (int d = 0; d < D; ++d)
    {
        settings_.domain.lo[d] = grid_.lo[d];
        settings_.domain.hi[d] = grid_.hi[d];
        settings_.domain.periodic[d] = grid_.periodic[d];
    }
    const dpm::InitialFill fill = dpmDictionary::readInitialFill(props, settings_);
    readCoupling(props.subDict("coupling"));
    try
    {
        auto particles = fill.type == dpm::InitialFill::Type::list
            ? dpm::listedParticles<D>(settings_, fill, dpm::needsRotation(settings_)) : dpm::generateParticles<D>(settings_, fill, dpm::needsRotation(settings_));
        sim_ = std::make_unique<dpm::Simulation<D>>(settings_, std::move(particles), mesh.time().value());
    }
    catch (const dpm::Error& e)
    {
        fatal(std::string(e.what()) + " (constant/dpmProperties)");
    }
    auto addGasForce = [&](const char* name)
    {
        return static_cast<dpm::ParticleAcceleration<D>*>
        (
            &sim_->addForce(std::make_unique<dpm::ParticleAcceleration<D>>(name))
        );
    };
    dragForce_ = addGasForce("drag");
    pressureForce_ = addGasForce("pressureGradient");
    lastSnapshot_ = dpm::momentumSnapshot(*sim_);
    startDiagnostics(props);
    // 2-D: the gas sees the virtual depth of eq. 2.50; 3-D: the cell volume
    const double dp = 2.0*settings_.species[fill.species].radius;
    const double rhoP = settings_.species[fill.species].density;
    cellVolume_ = D == 2 ? dpm::virtualCellVolume(grid_.h[0], grid_.h[1], dp) : grid_.cellVolume();
    if (faceMomentum_) buildFaceMap();
    double weight = 0;
    const auto& p = sim_->particles();
    for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i]*(1.0 - gas.density/rhoP)*mag(g);
    const double width = grid_.hi[0] - grid_.lo[0];
    const double bottomArea = D == 2 ? width*dpm::virtualDepth(dp) : width*(grid_.hi[1] - grid_.lo[1]);
    buoyantWeightPerArea_ = weight/bottomArea;
    bottomArea_ = bottomArea;
    start_ = dpm::RunStart{sim_->energies(), 0.0, sim_->time()};
    measureBed("initial");
    Info<< "Particles: " << label(p.size()) << ", gas density " << gas.density << " kg/m3"
        << ", u_mf (Ergun force balance) = " << uMf_ << " m/s, terminal velocity "
        << uTerminal_ << " m/s"
        << ", inlet superficial velocity " << superficialVelocity() << " m/s" << nl
        << "Buoyant weight per area: " << buoyantWeightPerArea_ << " Pa" << endl;
    mkDir(mesh.time().globalPath()/"postProcessing");
    const fileName dir(mesh.time().globalPath()/"postProcessing");
    dpFile_ = dpm::openTimeSeries(dir/"bedPressureDrop.dat",
        {"time", "pressureDrop", "runningMean", "runningStd", "superficialVelocity", "ergunFixedBed"}, restartTime_);
    std::vector<std::string> exchange{"time"};
    for (const char* part : {"gasLoss", "particleGain"})
        for (int d = 0; d < D; ++d) exchange.push_back(std::string(part) + "XYZ"[d]);
    exchange.push_back("relativeDifference");
    exchangeFile_ = dpm::openTimeSeries(dir/"momentumExchange.dat", exchange, restartTime_);
    // N, vertical components, means over the step
    std::vector<std::string> forces{"time"};
    for (const std::string& name : sim_->forceNames()) forces.push_back(name);
    for (const char* c : {"floor", "lid", "sideWalls", "momentumRate", "residual", "cellPressureForce", "pressureDropForce"})
        forces.push_back(c);
    forceFile_ = dpm::openTimeSeries(dir/"particleForceBalance.dat", forces, restartTime_);
    if (restartTime_ >= 0) restoreState();
}

template<int D>
void phaseOf<D>::startDiagnostics(const IOdictionary& props)
{
    const dpm::DiagnosticsSettings ds = dpmDictionary::readDiagnostics(props, {"particleFields", "timeAverages"});
    rowInterval_ = ds.sampleInterval;
    try
    {
        diagnostics_ = std::make_unique<dpm::Diagnostics<D>>
        (
            ds, *sim_, &grid_, mesh_.time().globalPath()/"postProcessing", restartTime_
        );
    }
    catch (const dpm::Error& e)
    {
        fatal(std::string(e.what()) + " (diagnostics in constant/dpmProperties)");
    }
    auto io = [&](const word& name)
    {
        return IOobject(name, mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::AUTO_WRITE);
    };
    if (props.subOrEmptyDict("diagnostics").getOrDefault<Switch>("timeAverages", false))
    {
        averages_ = std::make_unique<dpm::CellAverages>();
        for (const char* n : {"alphaMean", "pMean", "solidsFractionMean", "ThetaMean"})
            meanScalars_.push_back(std::make_unique<volScalarField>(io(n), mesh_, dimensionedScalar(dimless, Zero)));
        for (const char* n : {"UMean", "UsMean"})
            meanVectors_.push_back(std::make_unique<volVectorField>(io(n), mesh_, dimensionedVector(dimVelocity, Zero)));
        meanScalars_[1]->dimensions().reset(dimPressure);
        meanScalars_[3]->dimensions().reset(sqr(dimVelocity));
    }
    if (!props.subOrEmptyDict("diagnostics").getOrDefault<Switch>("particleFields", false)) return;
    theta_ = std::make_unique<volScalarField>(io("Theta"), mesh_, dimensionedScalar(sqr(dimVelocity), Zero));
    solidsFraction_ = std::make_unique<volScalarField>(io("solidsFraction"), mesh_, dimensionedScalar(dimless, Zero));
    Us_ = std::make_unique<volVectorField>(io("Us"), mesh_, dimensionedVector(dimVelocity, Zero));
}

//- Cell granular temperature (eqs. 2.52-2.54), mean solids velocity, solids fraction.
template<int D>
void phaseOf<D>::updateParticleFields()
{
    if (!theta_) return;
    const dpm::CellMotion<D> cm = dpm::cellMotion(grid_, sim_->particles());
    scalarField& th = theta_->primitiveFieldRef();
    scalarField& fs = solidsFraction_->primitiveFieldRef();
    vectorField& us = Us_->primitiveFieldRef();
    forAll(th, c)
    {
        th[c] = cm.theta[c];
        fs[c] = 1.0 - vf_.eps[c];
        us[c] = Zero;
        for (int d = 0; d < D; ++d) us[c][d] = cm.meanVelocity[d][c];
    }
    theta_->correctBoundaryConditions();
    solidsFraction_->correctBoundaryConditions();
    Us_->correctBoundaryConditions();
}

//- One sample of every averaged quantity (each step once statistics have started).
template<int D>
void phaseOf<D>::accumulateAverages(const volVectorField& U, const volScalarField& p)
{
    const int nc = grid_.nCells();
    const dpm::CellMotion<D> cm = dpm::cellMotion(grid_, sim_->particles());
    std::vector<double> a(nc);
    for (int c = 0; c < nc; ++c) a[c] = vf_.eps[c];
    averages_->add("alpha", a);
    for (int c = 0; c < nc; ++c) a[c] = 1.0 - vf_.eps[c];
    averages_->add("solidsFraction", a);
    averages_->add("Theta", cm.theta);
    for (int c = 0; c < nc; ++c) a[c] = p[c];
    averages_->add("p", a);
    for (int d = 0; d < D; ++d)
    {
        for (int c = 0; c < nc; ++c) a[c] = U[c][d];
        averages_->add(std::string("U") + "xyz"[d], a);
        averages_->add(std::string("Us") + "xyz"[d], cm.meanVelocity[d]);
    }
    averages_->endSample();
}

//- alphaMean, pMean, solidsFractionMean, ThetaMean, UMean, UsMean for the coming write.
template<int D>
void phaseOf<D>::updateAverageFields()
{
    if (!averages_ || averages_->samples() == 0) return;
    const char* scalars[] = {"alpha", "p", "solidsFraction", "Theta"};
    for (int k = 0; k < 4; ++k)
    {
        const std::vector<double> m = averages_->mean(scalars[k]);
        scalarField& f = meanScalars_[k]->primitiveFieldRef();
        forAll(f, c) f[c] = m[c];
        meanScalars_[k]->correctBoundaryConditions();
    }
    const char* vectors[] = {"U", "Us"};
    for (int k = 0; k < 2; ++k)
    {
        vectorField& f = meanVectors_[k]->primitiveFieldRef();
        f = Zero;
        for (int d = 0; d < D; ++d)
        {
            const std::vector<double> m = averages_->mean(std::string(vectors[k]) + "xyz"[d]);
            forAll(f, c) f[c][d] = m[c];
        }
        meanVectors_[k]->correctBoundaryConditions();
    }
}

//- The bed: height twice its mass centre (eq. 3.8; a uniform bed from the floor to H has
//  its centre at H/2, and a rough top surface does not bias it), void fraction of the bed as a
//  whole (particle volume over bed volume; in 2-D with eq. 2.48 the transform of its
//  solids area fraction unless voidFraction2D is virtualDepth), u_mf at it (Ergun).
//  Measured at the start and again at statisticsStartTime, when a bed has settled.
template<int D>
void phaseOf<D>::measureBed(const char* when)
{
    const auto& p = sim_->particles();
    const int up = D - 1;
    double mh = 0, m = 0, measure = 0, volume = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        mh += p.mass[i]*(p.r[up][i] - grid_.lo[up]);
        m += p.mass[i];
        measure += D == 2 ? M_PI*p.radius[i]*p.radius[i] : dpm::sphereVolume(p.radius[i]);
        volume += dpm::sphereVolume(p.radius[i]);
    }
    bedHeight_ = m > 0 ? 2.0*mh/m : 0.0;
    const double base = bottomArea_*bedHeight_;          // 2-D: width x virtual depth x height
    double across = 1;
    for (int d = 0; d < up; ++d) across *= grid_.hi[d] - grid_.lo[d];
    const double fraction = measure/(across*bedHeight_);  // area (2-D) or volume (3-D) fraction
    bedVoidFraction_ = D == 3 ? 1.0 - fraction
        : virtualDepthVoidFraction_ ? 1.0 - volume/base : dpm::voidFraction3DFrom2D(1.0 - fraction);
    try { uMfBed_ = dpm::minimumFluidizationVelocity(system_, bedVoidFraction_); }
    catch (const dpm::Error&) { uMfBed_ = 0; }
    // the cells' void fractions, and the velocity where their Ergun pressure drop carries
    // the bed (bisection: the pressure drop grows with u)
    computeGasVoidFraction();
    bedCellVoidFraction_ = vf_.eps;
    uMfLayered_ = dpm::layeredMinimumFluidizationVelocity(bedCellVoidFraction_, grid_.n[up], grid_.h[up],
                                                          system_, buoyantWeightPerArea_, 10*uTerminal_);
    Info<< "Bed (" << when << "): height " << bedHeight_ << " m, void fraction " << bedVoidFraction_
        << ", u_mf at it " << uMfBed_ << " m/s (Ergun); u_mf of its cell layers "
        << uMfLayered_ << " m/s (layered Ergun)" << endl;
}

template<int D>
void phaseOf<D>::readCoupling(const dictionary& dict)
{
    const word model = dict.get<word>("dragModel");
    dpmDictionary::checkKeywords
    (
        dict, {"dragModel", model + "Coeffs", "inlet", "outlet", "minimumFluidizationVoidFraction",
               "minVoidFraction", "maxVoidFractionForDrag", "frozenParticles", "statisticsStartTime", "jets",
               "voidFraction2D"}
    );
    const word vf2D = dict.getOrDefault<word>("voidFraction2D", "hoomans");
    if (vf2D != "hoomans" && vf2D != "virtualDepth")
    {
        FatalIOErrorInFunction(dict) << "voidFraction2D " << vf2D << " in " << dict.name()
            << " must be hoomans (eq. 2.48) or virtualDepth (particle volume / eq. 2.50 cell volume)"
            << exit(FatalIOError);
    }
    virtualDepthVoidFraction_ = vf2D == "virtualDepth";
    statisticsStart_ = dict.getOrDefault<scalar>("statisticsStartTime", 0);
    frozen_ = dict.getOrDefault<Switch>("frozenParticles", false);
    try
    {
        drag_ = dpm::makeDragLaw(model, dpmDictionary::readCoefficients(dict.subOrEmptyDict(model + "Coeffs")));
    }
    catch (const dpm::Error& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << " (dragModel in " << dict.name() << ")" << exit(FatalIOError);
    }
    minVoidFraction_ = dict.getOrDefault<scalar>("minVoidFraction", 0.1);
    maxVoidFractionForDrag_ = dict.getOrDefault<scalar>("maxVoidFractionForDrag", 1.0 - 1e-9);
    const double epsMf = dict.getOrDefault<scalar>("minimumFluidizationVoidFraction", 0.4);
    const auto& sp = settings_.species[0];
    system_.particleDiameter = 2*sp.radius;
    system_.particleDensity = sp.density;
    system_.gasDensity = gas.density;
    system_.gasViscosity = gas.viscosity;
    system_.gravity = mag(vector(settings_.gravity[0], settings_.gravity[1], settings_.gravity[2]));
    try
    {
        uMf_ = dpm::minimumFluidizationVelocity(system_, epsMf);
        uTerminal_ = dpm::terminalVelocity(system_);
    }
    catch (const dpm::Error& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << exit(FatalIOError);
    }
    if (dict.found("outlet"))
    {
        const dictionary& out = dict.subDict("outlet");
        dpmDictionary::checkKeywords(out, {"patch"});
        outletPatch_ = patchIndex(mesh_, out, "patch");
    }
    if (dict.found("inlet"))                          // else a closed box
    {
        inflows_.push_back(readInflow(dict.subDict("inlet")));
        inletPatch_ = inflows_.back().patch;
    }
    if (dict.found("jets"))
    {
        for (const entry& e : dict.subDict("jets"))
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(dict) << "jets entry " << e.keyword() << " in " << dict.name()
                    << " must be a dictionary { patch ...; superficialVelocity ...; }" << exit(FatalIOError);
            }
            inflows_.push_back(readInflow(e.dict()));
        }
    }
}

//- An inflow patch: the distributor or a jet nozzle, each with its own velocity.
template<int D>
typename phaseOf<D>::Inflow phaseOf<D>::readInflow(const dictionary& in) const
{
    dpmDictionary::checkKeywords(in, {"patch", "superficialVelocity", "uMfMultiple", "fixedVoidFraction"});
    Inflow f;
    f.patch = patchIndex(mesh_, in, "patch");
    if (in.found("superficialVelocity") == in.found("uMfMultiple"))
    {
        FatalIOErrorInFunction(in)
            << "give either superficialVelocity (m/s) or uMfMultiple (times u_mf) in " << in.name()
            << exit(FatalIOError);
    }
    const word key = in.found("uMfMultiple") ? "uMfMultiple" : "superficialVelocity";
    f.superficial.reset(Function1<scalar>::New(key, in).ptr());
    f.scale = key == "uMfMultiple" ? uMf_ : 1.0;
    f.fixedEps = in.getOrDefault<scalar>("fixedVoidFraction", -1);
    if (f.fixedEps > 1)
    {
        FatalIOErrorInFunction(in) << "fixedVoidFraction " << f.fixedEps << " in " << in.name()
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    return f;
}

//- vf_ for the particles now (all at the current time between steps, no lazy offsets):
//  exact overlaps, then eq. 2.48 in 2-D, or with voidFraction2D virtualDepth
//  eps = 1 - particle volume / virtual cell volume (eq. 2.50), the volumes the
//  particles' -Vp grad p is counted with.
template<int D>
void phaseOf<D>::computeGasVoidFraction()
{
    dpm::computeVoidFraction(grid_, sim_->particles().r, sim_->particles().radius, vf_);
    if (D == 2 && virtualDepthVoidFraction_)
    {
        dpm::particleVolumePerCell(vf_.weights, sim_->particles().radius, grid_.nCells(), work_);
        for (int c = 0; c < grid_.nCells(); ++c) vf_.eps[c] = 1.0 - work_[c]/cellVolume_;
    }
}

template<int D>
void phaseOf<D>::voidFraction(volScalarField& alpha)
{
    const auto t0 = steadyClock::now();
    computeGasVoidFraction();
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = vf_.eps[c];
        if (a[c] < minVoidFraction_)
        {
            fatal
            (
                "void fraction " + std::to_string(a[c]) + " in cell " + std::to_string(c)
              + " is below minVoidFraction " + std::to_string(minVoidFraction_)
              + ": the grid is too fine for the particles (cells must hold several particles)"
            );
        }
    }
    for (const Inflow& f : inflows_)
    {
        if (f.fixedEps <= 0) continue;
        for (const label c : mesh_.boundary()[f.patch].faceCells()) a[c] = f.fixedEps;
    }
    alpha.correctBoundaryConditions();
    couplingSeconds_ += secondsSince(t0);
}

//- Kp = Vp beta/(1 - eps) of particle i (eq. 2.34) at its void fraction and slip speed.
template<int D>
double phaseOf<D>::particleDragCoefficient(std::size_t i, double slip) const
{
    const auto& p = sim_->particles();
    dpm::DragState state;
    state.voidFraction = std::min(epsP_[i], maxVoidFractionForDrag_);
    state.slip = slip;
    state.diameter = 2*p.radius[i];
    state.gasDensity = rhoP_.empty() ? gas.density : rhoP_[i];
    state.gasViscosity = gas.viscosity;
    return dpm::sphereVolume(p.radius[i])*drag_->betaOverSolidsFraction(state);
}

template<int D>
void phaseOf<D>::faceDragCoefficients(const surfaceScalarField& alphaPhi, const volScalarField& alpha,
                                      surfaceScalarField& alphaf, surfaceScalarField& Kf,
                                      surfaceScalarField& KUpf)
{
    const auto t0 = steadyClock::now();
    const auto& p = sim_->particles();
    const std::size_t n = p.size();
    weights_.build(grid_, p.r);
    faceWeights_.build(grid_, p.r);
    Kp_.assign(n, 0.0);
    weights_.interpolate(alpha.primitiveField().cdata(), epsP_);
    if (gas.idealGas && rhoField_) weights_.interpolate(rhoField_->primitiveField().cdata(), rhoP_);
    faceValues(alphaPhi, true, true, faceJ_);      // the previous step's superficial velocities
    setFaceVoidFraction(alpha, alphaf);
    std::array<std::vector<double>, D> af;
    faceValues(alphaf, false, false, af);
    Kf = dimensionedScalar(Kf.dimensions(), Zero);
    KUpf = dimensionedScalar(KUpf.dimensions(), Zero);
    scalarField& kf = Kf.primitiveFieldRef();
    scalarField& kuf = KUpf.primitiveFieldRef();
    for (std::size_t i = 0; i < n; ++i)
    {
        double slip2 = 0;
        for (int d = 0; d < D; ++d)
        {
            const double s = faceWeights_.at(d, i).interpolate(faceJ_[d].data())/epsP_[i] - p.v[d][i];
            slip2 += s*s;
        }
        Kp_[i] = particleDragCoefficient(i, std::sqrt(slip2));
        // drag on the gas at face f: w Kp (alphaf u_f/eps_p - v_p.n), u_f = phi_f/|Sf|
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            for (int k = 0; k < st.size; ++k)
            {
                const label f = faceLabel_[d][st.cell[k]];
                const double w = st.weight[k]*Kp_[i]/faceVolume_[d][st.cell[k]];
                kf[f] += w*af[d][st.cell[k]]/epsP_[i];
                kuf[f] += w*faceSign_[d][st.cell[k]]*p.v[d][i];
            }
        }
    }
    copyDragToInflowFaces(Kf, KUpf);
    Kf_ = &Kf;
    KUpf_ = &KUpf;
    alphaf_ = &alphaf;
    couplingSeconds_ += secondsSince(t0);
}

//- Face void fraction: interpolated, and where the gas void fraction is particle volume
//  over cell volume (3-D, or 2-D with voidFraction2D virtualDepth) 1 - sum Vp w / V with
//  the particles' staggered weights, so that the pressure force the particles get and the
//  one the gas gets at the faces add up to the whole (sum of grad p over the faces).
template<int D>
void phaseOf<D>::setFaceVoidFraction(const volScalarField& alpha, surfaceScalarField& alphaf) const
{
    alphaf = fvc::interpolate(alpha);
    if (D == 2 && !virtualDepthVoidFraction_) return;
    const auto& p = sim_->particles();
    scalarField& a = alphaf.primitiveFieldRef();
    for (int d = 0; d < D; ++d)
        for (const label f : faceLabel_[d]) a[f] = 1.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double Vp = dpm::sphereVolume(p.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            for (int k = 0; k < st.size; ++k)
                a[faceLabel_[d][st.cell[k]]] -= st.weight[k]*Vp/faceVolume_[d][st.cell[k]];
        }
    }
    for (int d = 0; d < D; ++d)
        for (const label f : faceLabel_[d])
            if (a[f] < minVoidFraction_)
            {
                fatal("face void fraction " + std::to_string(a[f]) + " at face " + std::to_string(f)
                    + " is below minVoidFraction " + std::to_string(minVoidFraction_)
                    + ": the grid is too fine for the particles");
            }
}

//- The distributor's (and jets') boundary faces get the drag of the internal face next
//  to them: the particles of the half cell by the boundary act on that face's control
//  volume, and the fixed-flux pressure gradient of the boundary face (constrainPressure)
//  must carry their resistance too, or the pressure drop over that half cell is lost.
template<int D>
void phaseOf<D>::copyDragToInflowFaces(surfaceScalarField& Kf, surfaceScalarField& KUpf) const
{
    for (const Inflow& in : inflows_)
    {
        const fvPatch& fp = mesh_.boundary()[in.patch];
        scalarField& kb = Kf.boundaryFieldRef()[in.patch];
        scalarField& kub = KUpf.boundaryFieldRef()[in.patch];
        forAll(fp, i)
        {
            const vector& Sf = fp.Sf()[i];
            int d = 0;
            for (int e = 1; e < D; ++e) if (mag(Sf[e]) > mag(Sf[d])) d = e;
            const auto k = internalFaceNear(fp.Cf()[i], d);
            kb[i] = Kf[faceLabel_[d][k]];
            // along +d on the internal face, along the boundary face's outward normal here
            const double up = KUpf[faceLabel_[d][k]]*faceSign_[d][k];
            kub[i] = Sf[d] > 0 ? up : -up;
        }
    }
}

//- Local index (dpm::faceStencil order) of the internal face normal to d nearest to x.
template<int D>
std::size_t phaseOf<D>::internalFaceNear(const vector& x, int d) const
{
    const auto m = dpm::internalFaceCounts(grid_, d);
    std::size_t index = 0, stride = 1;
    for (int e = 0; e < D; ++e)
    {
        const double s = (x[e] - grid_.lo[e])/grid_.h[e];
        const long i = e == d ? std::lround(s) - 1 : static_cast<long>(std::floor(s));
        index += static_cast<std::size_t>(std::clamp<long>(i, 0, m[e] - 1))*stride;
        stride *= m[e];
    }
    return index;
}

template<int D>
void phaseOf<D>::faceValues(const surfaceScalarField& field, bool oriented, bool perArea,
                            std::array<std::vector<double>, D>& values) const
{
    const scalarField& magSf = mesh_.magSf().primitiveField();
    for (int d = 0; d < D; ++d)
    {
        values[d].resize(faceLabel_[d].size());
        for (std::size_t k = 0; k < faceLabel_[d].size(); ++k)
        {
            const label f = faceLabel_[d][k];
            const double sign = oriented ? faceSign_[d][k] : 1.0;
            values[d][k] = field[f]*(perArea ? sign/magSf[f] : sign);
        }
    }
}

//- Internal faces in the order of dpm::faceStencil: along the normal d, face i lies at
//  lo + (i + 1) h; across, at the cell centres.
template<int D>
void phaseOf<D>::buildFaceMap()
{
    for (int d = 0; d < D; ++d)
    {
        if (grid_.periodic[d] || grid_.n[d] < 2)
        {
            fatal("faceMomentum needs at least two cells and no cyclic patches in every solved direction"
                  " (direction " + std::to_string(d) + "); use the cell form (faceMomentum no)");
        }
        const auto m = dpm::internalFaceCounts(grid_, d);
        std::size_t count = 1;
        for (int e = 0; e < D; ++e) count *= m[e];
        faceLabel_[d].assign(count, -1);
        faceSign_[d].assign(count, 0.0);
        faceVolume_[d].assign(count, cellVolume_);
        for (std::size_t k = 0; k < count; ++k)
        {
            std::size_t rest = k;
            for (int e = 0; e < d; ++e) rest /= m[e];
            const long along = static_cast<long>(rest % m[d]);
            if (along == 0) faceVolume_[d][k] += 0.5*cellVolume_;
            if (along == m[d] - 1) faceVolume_[d][k] += 0.5*cellVolume_;
        }
    }
    const vectorField& Sf = mesh_.Sf().primitiveField();
    const vectorField& Cf = mesh_.Cf().primitiveField();
    for (label f = 0; f < mesh_.nInternalFaces(); ++f)
    {
        int d = 0;
        for (int e = 1; e < D; ++e) if (mag(Sf[f][e]) > mag(Sf[f][d])) d = e;
        const std::size_t index = internalFaceNear(Cf[f], d);
        faceLabel_[d][index] = f;
        faceSign_[d][index] = Sf[f][d] > 0 ? 1.0 : -1.0;
    }
    for (int d = 0; d < D; ++d)
        for (const label f : faceLabel_[d])
            if (f < 0) fatal("faceMomentum: the mesh's internal faces do not match its uniform grid");
}

template<int D>
void phaseOf<D>::dragCoefficients(const volVectorField& U, const volScalarField& alpha,
                                  volScalarField& K, volVectorField& KUp)
{
    const auto t0 = steadyClock::now();
    const auto& p = sim_->particles();
    const std::size_t n = p.size();
    weights_.build(grid_, p.r);
    Kp_.assign(n, 0.0);
    epsP_.resize(n);
    weights_.interpolate(alpha.primitiveField().cdata(), epsP_);
    scalarField& k = K.primitiveFieldRef();
    vectorField& ku = KUp.primitiveFieldRef();
    k = 0;
    ku = Zero;
    const double* u = &U.primitiveField()[0][0];
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& st = weights_[i];
        double slip2 = 0;
        for (int d = 0; d < D; ++d)
        {
            const double s = st.interpolate(u, 3, d) - p.v[d][i];
            slip2 += s*s;
        }
        Kp_[i] = particleDragCoefficient(i, std::sqrt(slip2));
        st.spread(Kp_[i]/cellVolume_, k.data());
        for (int d = 0; d < D; ++d) st.spread(Kp_[i]*p.v[d][i]/cellVolume_, &ku[0][0], 3, d);
    }
    K.correctBoundaryConditions();
    KUp.correctBoundaryConditions();
    couplingSeconds_ += secondsSince(t0);
}

template<int D>
void phaseOf<D>::setInletVelocity(const volScalarField& alpha, volVectorField& U) const
{
    for (const Inflow& f : inflows_)
    {
        fvPatchVectorField& Ub = U.boundaryFieldRef()[f.patch];
        const labelUList& cells = mesh_.boundary()[f.patch].faceCells();
        const vectorField n(mesh_.boundary()[f.patch].nf());
        forAll(Ub, i)
        {
            const scalar eps = f.fixedEps > 0 ? f.fixedEps : alpha[cells[i]];
            Ub[i] = -n[i]*f.at(mesh_.time().value())/eps;
        }
    }
}

template<int D>
void phaseOf<D>::setGasForcesFromCells(const volVectorField& U, const volVectorField& gradP)
{
    const auto& part = sim_->particles();
    const double* u = &U.primitiveField()[0][0];
    const double* gp = &gradP.primitiveField()[0][0];
    // What the gas loses, sum over cells of V (K u - K Up), equals what the particles
    // gain, sum of Kp (u_p - v_p), because each particle's weights sum to one.
    for (std::size_t i = 0; i < part.size(); ++i)
    {
        const auto& st = weights_[i];
        const double Vp = dpm::sphereVolume(part.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const double ui = st.interpolate(u, 3, d);
            const double drag = Kp_[i]*(ui - part.v[d][i]);
            particleGain_[d] += drag;
            for (int k = 0; k < st.size; ++k) gasLoss_[d] += st.weight[k]*Kp_[i]*(u[3*st.cell[k] + d] - part.v[d][i]);
            dragForce_->a[d][i] = drag*part.invMass[i];
            pressureForce_->a[d][i] = -Vp*st.interpolate(gp, 3, d)*part.invMass[i];
        }
    }
}

template<int D>
void phaseOf<D>::setGasForcesFromFaces(const volScalarField& p, const surfaceScalarField& alphaPhi)
{
    const auto& part = sim_->particles();
    faceValues(alphaPhi, true, true, faceJ_);
    faceValues(surfaceScalarField(fvc::snGrad(p)), true, false, faceGrad_);
    // the particles: superficial face velocity over their void fraction, face pressure gradient
    for (std::size_t i = 0; i < part.size(); ++i)
    {
        const double Vp = dpm::sphereVolume(part.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            const double drag = Kp_[i]*(st.interpolate(faceJ_[d].data())/epsP_[i] - part.v[d][i]);
            particleGain_[d] += drag;
            dragForce_->a[d][i] = drag*part.invMass[i];
            pressureForce_->a[d][i] = -Vp*st.interpolate(faceGrad_[d].data())*part.invMass[i];
        }
    }
    // the gas: its face drag terms V (Kf u_f - KUpf) on the final face velocities
    const scalarField& Kf = Kf_->primitiveField();
    const scalarField& KUpf = KUpf_->primitiveField();
    const scalarField& alphaf = alphaf_->primitiveField();
    const scalarField& magSf = mesh_.magSf().primitiveField();
    for (int d = 0; d < D; ++d)
        for (std::size_t k = 0; k < faceLabel_[d].size(); ++k)
        {
            const label f = faceLabel_[d][k];
            const double uf = alphaPhi[f]/(alphaf[f]*magSf[f]);
            gasLoss_[d] += faceSign_[d][k]*faceVolume_[d][k]*(Kf[f]*uf - KUpf[f]);
        }
}

template<int D>
void phaseOf<D>::evolve(const volVectorField& U, const volScalarField& p, const surfaceScalarField& alphaPhi)
{
    const auto t0 = steadyClock::now();
    lastU_ = &U;
    lastAlphaPhi_ = &alphaPhi;
    auto& part = sim_->particles();
    const std::size_t n = part.size();
    rowDue_ = mesh_.time().value() + 0.5*settings_.deltaT >= nextRow_;
    // the cell pressure gradient: the cell form's particle force, and a column of the rows
    tmp<volVectorField> gradP;
    if (!faceMomentum_ || rowDue_) gradP = fvc::grad(p);
    if (rowDue_)
    {
        cellPressureForce_ = 0;
        for (int c = 0; c < grid_.nCells(); ++c)
            cellPressureForce_ -= cellVolume_*(1.0 - vf_.eps[c])*gradP().primitiveField()[c][D - 1];
    }
    for (int d = 0; d < D; ++d)
    {
        dragForce_->a[d].assign(n, 0.0);
        pressureForce_->a[d].assign(n, 0.0);
    }
    gasLoss_ = {};
    particleGain_ = {};
    if (faceMomentum_) setGasForcesFromFaces(p, alphaPhi); else setGasForcesFromCells(U, gradP());
    double mag2 = 0, diff2 = 0;
    for (int d = 0; d < D; ++d)
    {
        mag2 += particleGain_[d]*particleGain_[d];
        diff2 += (gasLoss_[d] - particleGain_[d])*(gasLoss_[d] - particleGain_[d]);
    }
    maxExchangeError_ = std::max(maxExchangeError_, mag2 > 0 ? std::sqrt(diff2/mag2) : 0.0);
    const double Ksum = std::max(1e-300, std::accumulate(Kp_.begin(), Kp_.end(), 0.0));
    for (int d = 0; d < D; ++d) meanSlip_[d] = particleGain_[d]/Ksum;   // drag-weighted u - v
    couplingSeconds_ += secondsSince(t0);
    const auto before = sim_->stats().collisions();
    try
    {
        if (frozen_) sim_->hold(); else sim_->step();
    }
    catch (const dpm::Error& e)
    {
        fatal(e.what());
    }
    double vmax = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < D; ++d) vmax = std::max(vmax, std::abs(part.v[d][i]));
    const double hMin = *std::min_element(grid_.h.begin(), grid_.h.end());
    if (vmax*settings_.deltaT > hMin)
    {
        WarningInFunction
            << "particles move up to " << vmax*settings_.deltaT << " m in one step, more than a cell ("
            << hMin << " m): reduce deltaT" << endl;
    }
    Info<< "Particles: " << label(sim_->stats().collisions() - before) << " collisions this step, "
        << label(sim_->stats().collisions()) << " in all" << endl;
    dp_ = bedPressureDrop(p);
    writeForceBalance();
    diagnostics_->sample(&vf_.eps);
    if (averages_ && statisticsStarted_ && rowDue_) accumulateAverages(U, p);   // every sampleInterval
    if (mesh_.time().writeTime())
    {
        updateParticleFields();
        updateAverageFields();
        try { diagnostics_->writeParticles(); }
        catch (const dpm::Error& e) { fatal(e.what()); }
    }
    if (mesh_.time().value() > statisticsStart_ + 0.5*settings_.deltaT)
    {
        dpSum_ += dp_;
        dpSum2_ += dp_*dp_;
        ++nDp_;
    }
}

template<int D>
double phaseOf<D>::bedPressureDrop(const volScalarField& p) const
{
    if (inletPatch_ < 0 || outletPatch_ < 0) return 0;
    auto patchMean = [&](label patch)
    {
        const scalarField& A = mesh_.magSf().boundaryField()[patch];
        return gSum(A*p.boundaryField()[patch])/gSum(A);
    };
    return patchMean(inletPatch_) - patchMean(outletPatch_);
}

template<int D>
double phaseOf<D>::ergunBedPressureDrop() const
{
    if (bedCellVoidFraction_.empty()) return 0;
    return dpm::layeredErgunPressureDrop(bedCellVoidFraction_, grid_.n[D - 1], grid_.h[D - 1], system_,
                                         superficialVelocity());
}


//- Vertical forces on the particles over the last step; the statistics window's
//  start is remembered for the time-averaged balance in summary.json.
template<int D>
void phaseOf<D>::writeForceBalance()
{
    const bool starting = !statisticsStarted_ && mesh_.time().value() + 0.5*settings_.deltaT >= statisticsStart_;
    if (!starting && !rowDue_) return;      // the snapshot costs a pass over the particles
    const dpm::MomentumSnapshot now = dpm::momentumSnapshot(*sim_);
    if (starting)
    {
        statisticsSnapshot_ = now;
        statisticsStarted_ = true;
        if (statisticsStart_ > 0) measureBed("at statisticsStartTime");   // the settled bed
    }
    if (!rowDue_) return;
    const dpm::ForceBalance b = dpm::meanForces(lastSnapshot_, now);
    lastSnapshot_ = now;
    const int up = D - 1;
    std::vector<double> row{mesh_.time().value()};
    for (const auto& f : b.forces) row.push_back(f.second[up]);
    double sides = 0;
    for (int d = 0; d < up; ++d) sides += b.wallsNormalTo(d)[up];
    for (double x : {b.walls[2*up][up], b.walls[2*up + 1][up], sides, b.momentumRate[up], b.residual[up],
                     cellPressureForce_, dp_*bottomArea_})
        row.push_back(x);
    dpm::writeTimeSeriesRow(forceFile_, row);
}

template<int D>
void phaseOf<D>::write()
{
    const double wall = clock_.elapsedTime();
    if (wall - lastProgress_ >= 10 || mesh_.time().value() + 0.5*settings_.deltaT >= mesh_.time().endTime().value())
    {
        lastProgress_ = wall;
        const double done = mesh_.time().value() - start_.startTime;
        const double left = mesh_.time().endTime().value() - mesh_.time().value();
        Info<< "Progress: t = " << mesh_.time().value() << " s, wall " << wall << " s, left ~ "
            << (done > 0 ? wall/done*left : 0.0) << " s, collisions/s "
            << sim_->stats().collisions()/std::max(wall, 1e-9) << endl;
    }
    const double mean = dpSum_/std::max(nDp_, 1L);
    const double var = std::max(dpSum2_/std::max(nDp_, 1L) - mean*mean, 0.0);
    if (rowDue_) writeRows(mean, std::sqrt(var));
    if (mesh_.time().writeTime()) saveState();
}

template<int D>
void phaseOf<D>::writeRows(double mean, double deviation)
{
    nextRow_ = mesh_.time().value() + rowInterval_;
    dpm::writeTimeSeriesRow(dpFile_, {mesh_.time().value(), dp_, mean, deviation, superficialVelocity(),
                                      ergunBedPressureDrop()});
    std::vector<double> row{mesh_.time().value()};
    for (int d = 0; d < D; ++d) row.push_back(gasLoss_[d]);
    for (int d = 0; d < D; ++d) row.push_back(particleGain_[d]);
    double m = 0, e = 0;
    for (int d = 0; d < D; ++d) { m += sqr(particleGain_[d]); e += sqr(gasLoss_[d] - particleGain_[d]); }
    row.push_back(m > 0 ? std::sqrt(e/m) : 0.0);
    dpm::writeTimeSeriesRow(exchangeFile_, row);
}

namespace
{

std::vector<double> flatten(const dpm::MomentumSnapshot& s)
{
    std::vector<double> v{s.time};
    v.insert(v.end(), s.momentum.begin(), s.momentum.end());
    for (const auto& w : s.walls) v.insert(v.end(), w.begin(), w.end());
    for (const auto& f : s.forces) v.insert(v.end(), f.second.begin(), f.second.end());
    return v;
}

//- The inverse of flatten, with the force names of `like`.
dpm::MomentumSnapshot unflatten(const std::vector<double>& v, const dpm::MomentumSnapshot& like)
{
    if (v.size() != 1 + 3 + 18 + 3*like.forces.size()) throw dpm::Error("state file: a momentum snapshot of the wrong length");
    dpm::MomentumSnapshot s = like;
    std::size_t k = 0;
    s.time = v[k++];
    for (double& x : s.momentum) x = v[k++];
    for (auto& w : s.walls) for (double& x : w) x = v[k++];
    for (auto& f : s.forces) for (double& x : f.second) x = v[k++];
    return s;
}

} // End anonymous namespace

//- <time>/uniform/dpmState.h5: the particle simulation, the diagnostics and what the
//  coupling accumulates, so that a restart from this write time continues bit-identically.
template<int D>
void phaseOf<D>::saveState() const
{
    const fileName file = stateFile(mesh_.time());
    mkDir(file.path());
    try
    {
        dpm::StateWriter w(file);
        sim_->save(w);
        diagnostics_->save(w);
        w.put("coupling.statistics", {dpSum_, dpSum2_, static_cast<double>(nDp_), maxExchangeError_,
                                      statisticsStarted_ ? 1.0 : 0.0, dp_, bedHeight_, bedVoidFraction_,
                                      uMfBed_, uMfLayered_, nextRow_});
        w.put("coupling.bedCellVoidFraction", bedCellVoidFraction_);
        w.put("coupling.statisticsSnapshot", flatten(statisticsSnapshot_));
        w.put("coupling.lastSnapshot", flatten(lastSnapshot_));
        if (averages_) averages_->save(w);
        w.commit();
    }
    catch (const dpm::Error& e)
    {
        fatal(e.what());
    }
}

template<int D>
void phaseOf<D>::restoreState()
{
    try
    {
        const dpm::StateReader r(stateFile(mesh_.time()));
        sim_->restore(r);
        diagnostics_->restore(r);
        const std::vector<double> c = r.get("coupling.statistics");
        if (c.size() != 11) throw dpm::Error("state file: coupling.statistics of the wrong length");
        dpSum_ = c[0];
        dpSum2_ = c[1];
        nDp_ = static_cast<long>(c[2]);
        maxExchangeError_ = c[3];
        statisticsStarted_ = c[4] != 0;
        dp_ = c[5];
        bedHeight_ = c[6];
        bedVoidFraction_ = c[7];
        uMfBed_ = c[8];
        uMfLayered_ = c[9];
        nextRow_ = c[10];
        bedCellVoidFraction_ = r.get("coupling.bedCellVoidFraction");
        const dpm::MomentumSnapshot like = dpm::momentumSnapshot(*sim_);
        statisticsSnapshot_ = unflatten(r.get("coupling.statisticsSnapshot"), like);
        lastSnapshot_ = unflatten(r.get("coupling.lastSnapshot"), like);
        if (averages_)
        {
            std::vector<std::string> names{"alpha", "solidsFraction", "Theta", "p"};
            for (int d = 0; d < D; ++d) { names.push_back(std::string("U") + "xyz"[d]); names.push_back(std::string("Us") + "xyz"[d]); }
            averages_->restore(r, names);
        }
        start_ = dpm::RunStart{sim_->energies(), 0.0, sim_->time()};
    }
    catch (const dpm::Error& e)
    {
        fatal(std::string(e.what()) + " (restart from " + stateFile(mesh_.time()) + ")");
    }
    Info<< "Restarted the particles from " << stateFile(mesh_.time()) << ": "
        << label(sim_->particles().size()) << " particles at t = " << sim_->time() << " s" << endl;
}

//- Layer means of the void fraction along the vertical (last) direction.
template<int D>
void phaseOf<D>::writeVoidFractionProfile() const
{
    OFstream os(mesh_.time().globalPath()/"postProcessing"/"voidFractionProfile.dat");
    os << "# height voidFraction (layer mean over the cells)" << nl;
    const int nz = grid_.n[D - 1], perLayer = grid_.nCells()/nz;
    for (int k = 0; k < nz; ++k)
    {
        double sum = 0;
        for (int c = k*perLayer; c < (k + 1)*perLayer; ++c) sum += vf_.eps[c];
        os << grid_.centre(D - 1, k) << ' ' << sum/perLayer << nl;
    }
}

template<int D>
void phaseOf<D>::writeSummary() const
{
    const auto& st = sim_->stats();
    const double wall = clock_.elapsedTime();
    const double simulated = sim_->time() - start_.startTime;
    const double mean = dpSum_/std::max(nDp_, 1L);
    const double var = std::max(dpSum2_/std::max(nDp_, 1L) - mean*mean, 0.0);
    dpm::Summary s;
    s.add("nParticles", static_cast<long long>(sim_->particles().size()));
    s.add("simulatedTime", simulated);
    s.add("wallTime", wall);
    s.add("wallSecondsPerSimulatedSecond", simulated > 0 ? wall/simulated : 0.0);
    s.add("collisions", static_cast<long long>(st.collisions()));
    s.add("particleParticleCollisions", static_cast<long long>(st.particleCollisions));
    s.add("particleWallCollisions", static_cast<long long>(st.wallCollisions));
    s.add("collisionsPerWallSecond", wall > 0 ? st.collisions()/wall : 0.0);
    // where the wall time goes: coupling kernels, the particle step's parts, the rest (gas)
    const double particleStep = st.predictSeconds + st.listSeconds + st.eventSeconds;
    s.add("couplingWallTime", couplingSeconds_);
    s.add("eventRepredictionWallTime", st.predictSeconds);
    s.add("neighbourListWallTime", st.listSeconds);
    s.add("collisionWallTime", st.eventSeconds);
    s.add("gasSolveAndOtherWallTime", wall - couplingSeconds_ - particleStep);
    s.add("gasDensity", gas.density);
    s.add("uMf", uMf_);
    s.add("terminalVelocity", uTerminal_);
    // the bed as measured at statisticsStartTime (or the start when that is 0)
    s.add("bedVoidFraction", bedVoidFraction_);
    s.add("uMfAtBedVoidFraction", uMfBed_);
    s.add("bedHeight", bedHeight_);
    s.add("uMfLayeredErgun", uMfLayered_);
    s.add("superficialVelocity", superficialVelocity());
    for (const Inflow& f : inflows_)
    {
        // superficial volume flow through the patch, sum of eps U.S over its faces
        const fvPatch& fp = mesh_.boundary()[f.patch];
        const vectorField& Ub = lastU_->boundaryField()[f.patch];
        const labelUList& cells = fp.faceCells();
        double q = 0;
        forAll(Ub, i)
        {
            const scalar eps = f.fixedEps > 0 ? f.fixedEps : vf_.eps[cells[i]];
            q -= eps*(Ub[i] & fp.Sf()[i]);
        }
        s.add("superficialInflow_" + fp.name(), q);
    }
    if (outletPatch_ >= 0 && lastAlphaPhi_)
    {
        // what leaves through the outlet, and the absolute pressures at both ends (with
        // densityModel idealGas the volume flow grows as the pressure falls)
        s.add("superficialOutflow_" + mesh_.boundary()[outletPatch_].name(),
              gSum(lastAlphaPhi_->boundaryField()[outletPatch_]));
        const auto& pb = mesh_.lookupObject<volScalarField>("p").boundaryField();
        auto patchMean = [&](label patch)
        {
            const scalarField& A = mesh_.magSf().boundaryField()[patch];
            return gSum(A*pb[patch])/gSum(A) + gas.operatingPressure;
        };
        if (inletPatch_ >= 0) s.add("inletPressureAbsolute", patchMean(inletPatch_));
        s.add("outletPressureAbsolute", patchMean(outletPatch_));
    }
    s.add("densityModel", std::string(gas.idealGas ? "idealGas" : "constant"));
    s.add("pressureDropMean", mean);
    s.add("pressureDropStd", std::sqrt(var));
    s.add("pressureDropLast", dp_);
    s.add("buoyantWeightPerArea", buoyantWeightPerArea_);
    s.add("pressureDropToWeightRatio", buoyantWeightPerArea_ > 0 ? mean/buoyantWeightPerArea_ : 0.0);
    s.add("maxMomentumExchangeRelativeError", maxExchangeError_);
    if (statisticsStarted_ && sim_->time() > statisticsSnapshot_.time)
    {
        // where the particles' weight goes over the statistics window (vertical, N)
        const dpm::ForceBalance b = dpm::meanForces(statisticsSnapshot_, dpm::momentumSnapshot(*sim_));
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
    const auto& part = sim_->particles();
    const char* axis[] = {"X", "Y", "Z"};
    for (int d = 0; d < D; ++d)
    {
        double mv = 0, m = 0;
        for (std::size_t i = 0; i < part.size(); ++i) { mv += part.mass[i]*part.v[d][i]; m += part.mass[i]; }
        s.add(std::string("meanParticleVelocity") + axis[d], m > 0 ? mv/m : 0.0);
        s.add(std::string("meanSlipVelocity") + axis[d], meanSlip_[d]);   // drag-weighted u - v
    }
    double epsSum = 0;
    for (double e : vf_.eps) epsSum += e;
    s.add("meanVoidFraction", vf_.eps.empty() ? 1.0 : epsSum/vf_.eps.size());
    s.add("dissipatedEnergy", st.dissipation.total());
    s.add("externalWork", sim_->externalWork());
    // the grid, for post-processing scripts (bin/plotBed)
    const char* axisName[] = {"X", "Y", "Z"};
    for (int d = 0; d < D; ++d)
    {
        s.add(std::string("gridCells") + axisName[d], static_cast<long long>(grid_.n[d]));
        s.add(std::string("domainMin") + axisName[d], grid_.lo[d]);
        s.add(std::string("domainMax") + axisName[d], grid_.hi[d]);
    }
    diagnostics_->addTo(s);
    s.write(mesh_.time().globalPath()/"postProcessing"/"summary.json");
    writeVoidFractionProfile();
}

} // End anonymous namespace


dpmCoupling::dpmCoupling(const fvMesh& mesh, const uniformDimensionedVectorField& g, bool faceMomentum)
{
    const gasProperties gp = readGasProperties(mesh.time());
    IOdictionary props
    (
        IOobject("dpmProperties", mesh.time().constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    const label dimension = props.get<label>("dimension");
    if (dimension == 2) phase_ = std::make_unique<phaseOf<2>>(mesh, props, g.value(), gp, faceMomentum);
    else if (dimension == 3) phase_ = std::make_unique<phaseOf<3>>(mesh, props, g.value(), gp, faceMomentum);
    else
    {
        FatalIOErrorInFunction(props) << "dimension must be 2 or 3" << exit(FatalIOError);
    }
}

dpmCoupling::~dpmCoupling() = default;

scalar dpmCoupling::gasDensity() const { return phase_->gas.density; }
scalar dpmCoupling::gasViscosity() const { return phase_->gas.viscosity; }
void dpmCoupling::voidFraction(volScalarField& alpha) { phase_->voidFraction(alpha); }
void dpmCoupling::dragCoefficients(const volVectorField& U, const volScalarField& alpha,
                                   volScalarField& K, volVectorField& KUp)
{ phase_->dragCoefficients(U, alpha, K, KUp); }
void dpmCoupling::setInletVelocity(const volScalarField& alpha, volVectorField& U) const
{ phase_->setInletVelocity(alpha, U); }
void dpmCoupling::faceDragCoefficients(const surfaceScalarField& alphaPhi, const volScalarField& alpha,
                                       surfaceScalarField& alphaf, surfaceScalarField& Kf,
                                       surfaceScalarField& KUpf)
{ phase_->faceDragCoefficients(alphaPhi, alpha, alphaf, Kf, KUpf); }
void dpmCoupling::evolve(const volVectorField& U, const volScalarField& p, const surfaceScalarField& alphaPhi)
{ phase_->evolve(U, p, alphaPhi); }
void dpmCoupling::write() { phase_->write(); }
void dpmCoupling::writeSummary() const { phase_->writeSummary(); }
bool dpmCoupling::restarted() const { return phase_->restarted(); }
void dpmCoupling::setGasDensity(const volScalarField& rho) { phase_->setGasDensity(rho); }
scalar dpmCoupling::compressibility() const { return phase_->gas.compressibility(); }
scalar dpmCoupling::operatingPressure() const { return phase_->gas.operatingPressure; }

} // End namespace Foam
