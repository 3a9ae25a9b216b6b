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

#include "dpm/diagnostics.hpp"
#include "dpm/drag/dragLaw.hpp"
#include "dpm/error.hpp"
#include "dpm/fluidGrid.hpp"
#include "dpm/fluidization.hpp"
#include "dpm/gridWeights.hpp"
#include "dpm/momentumBudget.hpp"
#include "dpm/particleRun.hpp"
#include "dpm/simulation.hpp"
#include "dpm/summary.hpp"
#include "dpm/voidFraction.hpp"

namespace Foam
{

//- Gas properties of constant/gasProperties (isothermal ideal gas, eq. 2.43).
struct gasProperties
{
    scalar viscosity, molarMass, temperature, operatingPressure, density;
};

class dpmCoupling::phase
{
public:
    gasProperties gas;
    virtual ~phase() = default;
    virtual void voidFraction(volScalarField& alpha) = 0;
    virtual void dragCoefficients(const volVectorField&, const volScalarField&, volScalarField&, volVectorField&) = 0;
    virtual void setInletVelocity(const volScalarField& alpha, volVectorField& U) const = 0;
    virtual void evolve(const volVectorField& U, const volScalarField& p) = 0;
    virtual void write() = 0;
    virtual void writeSummary() const = 0;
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
    if (model != "constant")
    {
        FatalIOErrorInFunction(dict)
            << "densityModel " << model << " in " << dict.name() << " is not available: only"
            << " constant (rho = p0 M / (R T) at the operating pressure, eq. 2.43)" << exit(FatalIOError);
    }
    gasProperties g;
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
    phaseOf(const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gp);

    void voidFraction(volScalarField& alpha) override;
    void dragCoefficients(const volVectorField& U, const volScalarField& alpha,
                          volScalarField& K, volVectorField& KUp) override;
    void setInletVelocity(const volScalarField& alpha, volVectorField& U) const override;
    void evolve(const volVectorField& U, const volScalarField& p) override;
    void write() override;
    void writeSummary() const override;

private:
    void readCoupling(const dictionary& dict);
    double bedPressureDrop(const volScalarField& p) const;
    //- The distributor's superficial velocity now (the first inflow; 0 if none).
    double superficialVelocity() const
    { return inflows_.empty() ? 0.0 : inflows_[0].at(mesh_.time().value()); }
    void writeForceBalance();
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
    double statisticsStart_ = 0, bedVoidFraction_ = -1, uMfBed_ = 0;     // void fraction, drag coefficients, particle forces
    dpm::RunStart start_;
    clockTime clock_;
    std::unique_ptr<OFstream> dpFile_, exchangeFile_, forceFile_;
    dpm::MomentumSnapshot lastSnapshot_, statisticsSnapshot_;
    bool statisticsStarted_ = false;
    //- Vertical -sum over cells of (1 - eps) V grad p: the pressure force the particles
    //  would get if their volume were spread as the void fraction spreads it.
    double cellPressureForce_ = 0;
    std::unique_ptr<dpm::Diagnostics<D>> diagnostics_;
    std::unique_ptr<volScalarField> theta_, solidsFraction_;
    std::unique_ptr<volVectorField> Us_;
};

template<int D>
phaseOf<D>::phaseOf(const fvMesh& mesh, const IOdictionary& props, const vector& g, const gasProperties& gp)
:
    mesh_(mesh),
    settings_(dpmDictionary::readSettings(props, g, mesh.time().deltaTValue(), {"coupling"})),
    grid_(meshGrid<D>(mesh))
{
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
    double weight = 0;
    const auto& p = sim_->particles();
    for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i]*(1.0 - gas.density/rhoP)*mag(g);
    const double width = grid_.hi[0] - grid_.lo[0];
    const double bottomArea = D == 2 ? width*dpm::virtualDepth(dp) : width*(grid_.hi[1] - grid_.lo[1]);
    buoyantWeightPerArea_ = weight/bottomArea;
    bottomArea_ = bottomArea;
    start_ = dpm::RunStart{sim_->energies(), 0.0, sim_->time()};
    {
        dpm::computeVoidFraction(grid_, sim_->particles().r, sim_->particles().radius, vf_);
        double sum = 0;
        long count = 0;
        for (double e : vf_.eps) if (e < 0.8) { sum += e; ++count; }
        bedVoidFraction_ = count > 0 ? sum/count : 1.0;
        if (bedVoidFraction_ < 1.0)
        {
            try { uMfBed_ = dpm::minimumFluidizationVelocity(system_, bedVoidFraction_); }
            catch (const dpm::Error&) { uMfBed_ = 0; }
        }
        Info<< "Initial bed void fraction (cells below 0.8): " << bedVoidFraction_
            << ", u_mf at it: " << uMfBed_ << " m/s" << endl;
    }
    Info<< "Particles: " << label(p.size()) << ", gas density " << gas.density << " kg/m3"
        << ", u_mf (Ergun force balance) = " << uMf_ << " m/s, terminal velocity "
        << uTerminal_ << " m/s"
        << ", inlet superficial velocity " << superficialVelocity() << " m/s" << nl
        << "Buoyant weight per area: " << buoyantWeightPerArea_ << " Pa" << endl;
    mkDir(mesh.time().globalPath()/"postProcessing");
    dpFile_ = std::make_unique<OFstream>(mesh.time().globalPath()/"postProcessing"/"bedPressureDrop.dat");
    *dpFile_ << "# time pressureDrop runningMean runningStd superficialVelocity" << endl;
    exchangeFile_ = std::make_unique<OFstream>(mesh.time().globalPath()/"postProcessing"/"momentumExchange.dat");
    *exchangeFile_ << "# time gasLoss(x y[ z]) particleGain(x y[ z]) relativeDifference" << endl;
    forceFile_ = std::make_unique<OFstream>(mesh.time().globalPath()/"postProcessing"/"particleForceBalance.dat");
    *forceFile_ << "# time";
    for (const std::string& name : sim_->forceNames()) *forceFile_ << ' ' << name.c_str();
    *forceFile_ << " floor lid sideWalls momentumRate residual cellPressureForce pressureDropForce"
                << " (N, vertical components, means over the step)" << endl;
}

template<int D>
void phaseOf<D>::startDiagnostics(const IOdictionary& props)
{
    const dpm::DiagnosticsSettings ds = dpmDictionary::readDiagnostics(props, {"particleFields"});
    try
    {
        diagnostics_ = std::make_unique<dpm::Diagnostics<D>>
        (
            ds, *sim_, &grid_, mesh_.time().globalPath()/"postProcessing"
        );
    }
    catch (const dpm::Error& e)
    {
        fatal(std::string(e.what()) + " (diagnostics in constant/dpmProperties)");
    }
    if (!props.subOrEmptyDict("diagnostics").getOrDefault<Switch>("particleFields", false)) return;
    auto io = [&](const word& name)
    {
        return IOobject(name, mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::AUTO_WRITE);
    };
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

template<int D>
void phaseOf<D>::voidFraction(volScalarField& alpha)
{
    const auto t0 = steadyClock::now();
    // particles are all at the current time between steps (no lazy offsets)
    dpm::computeVoidFraction(grid_, sim_->particles().r, sim_->particles().radius, vf_);
    if (D == 2 && virtualDepthVoidFraction_)
    {
        // eps = 1 - particle volume / virtual cell volume (eq. 2.50) instead of eq. 2.48:
        // the same volumes the particles' buoyancy -Vp grad p is counted with
        dpm::particleVolumePerCell(vf_.weights, sim_->particles().radius, grid_.nCells(), work_);
        for (int c = 0; c < grid_.nCells(); ++c) vf_.eps[c] = 1.0 - work_[c]/cellVolume_;
    }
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
        const double eps = std::min(epsP_[i], maxVoidFractionForDrag_);
        const double Vp = dpm::sphereVolume(p.radius[i]);
        dpm::DragState state;
        state.voidFraction = eps;
        state.slip = std::sqrt(slip2);
        state.diameter = 2*p.radius[i];
        state.gasDensity = gas.density;
        state.gasViscosity = gas.viscosity;
        Kp_[i] = Vp*drag_->betaOverSolidsFraction(state);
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
void phaseOf<D>::evolve(const volVectorField& U, const volScalarField& p)
{
    const auto t0 = steadyClock::now();
    lastU_ = &U;
    auto& part = sim_->particles();
    const std::size_t n = part.size();
    const volVectorField gradP(fvc::grad(p));
    const double* u = &U.primitiveField()[0][0];
    const double* gp = &gradP.primitiveField()[0][0];
    cellPressureForce_ = 0;
    for (int c = 0; c < grid_.nCells(); ++c) cellPressureForce_ -= cellVolume_*(1.0 - vf_.eps[c])*gp[3*c + D - 1];
    for (int d = 0; d < D; ++d)
    {
        dragForce_->a[d].assign(n, 0.0);
        pressureForce_->a[d].assign(n, 0.0);
    }
    gasLoss_ = {};
    particleGain_ = {};
    // What the gas loses, sum over cells of V (K u - K Up), equals what the particles
    // gain, sum of Kp (u_p - v_p), because each particle's weights sum to one.
    for (std::size_t i = 0; i < n; ++i)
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
    if (mesh_.time().writeTime())
    {
        updateParticleFields();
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

//- Vertical forces on the particles over the last step; the statistics window's
//  start is remembered for the time-averaged balance in summary.json.
template<int D>
void phaseOf<D>::writeForceBalance()
{
    const dpm::MomentumSnapshot now = dpm::momentumSnapshot(*sim_);
    const dpm::ForceBalance b = dpm::meanForces(lastSnapshot_, now);
    lastSnapshot_ = now;
    if (!statisticsStarted_ && mesh_.time().value() + 0.5*settings_.deltaT >= statisticsStart_)
    {
        statisticsSnapshot_ = now;
        statisticsStarted_ = true;
    }
    const int up = D - 1;
    *forceFile_ << mesh_.time().value();
    for (const auto& f : b.forces) *forceFile_ << ' ' << f.second[up];
    double sides = 0;
    for (int d = 0; d < up; ++d) sides += b.wallsNormalTo(d)[up];
    *forceFile_ << ' ' << b.walls[2*up][up] << ' ' << b.walls[2*up + 1][up] << ' ' << sides
                << ' ' << b.momentumRate[up] << ' ' << b.residual[up] << ' ' << cellPressureForce_
                << ' ' << dp_*bottomArea_ << endl;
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
    *dpFile_ << mesh_.time().value() << ' ' << dp_ << ' ' << mean << ' ' << std::sqrt(var)
             << ' ' << superficialVelocity() << endl;
    *exchangeFile_ << mesh_.time().value();
    for (int d = 0; d < D; ++d) *exchangeFile_ << ' ' << gasLoss_[d];
    for (int d = 0; d < D; ++d) *exchangeFile_ << ' ' << particleGain_[d];
    double m = 0, e = 0;
    for (int d = 0; d < D; ++d) { m += sqr(particleGain_[d]); e += sqr(gasLoss_[d] - particleGain_[d]); }
    *exchangeFile_ << ' ' << (m > 0 ? std::sqrt(e/m) : 0.0) << endl;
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
    s.add("initialBedVoidFraction", bedVoidFraction_);
    s.add("uMfAtInitialBedVoidFraction", uMfBed_);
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


dpmCoupling::dpmCoupling(const fvMesh& mesh, const uniformDimensionedVectorField& g)
{
    const gasProperties gp = readGasProperties(mesh.time());
    IOdictionary props
    (
        IOobject("dpmProperties", mesh.time().constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    const label dimension = props.get<label>("dimension");
    if (dimension == 2) phase_ = std::make_unique<phaseOf<2>>(mesh, props, g.value(), gp);
    else if (dimension == 3) phase_ = std::make_unique<phaseOf<3>>(mesh, props, g.value(), gp);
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
void dpmCoupling::evolve(const volVectorField& U, const volScalarField& p) { phase_->evolve(U, p); }
void dpmCoupling::write() { phase_->write(); }
void dpmCoupling::writeSummary() const { phase_->writeSummary(); }

} // End namespace Foam
