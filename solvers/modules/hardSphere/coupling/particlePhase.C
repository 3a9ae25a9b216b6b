// Building the particle phase from dpmProperties and the mesh: fill, simulation, gas forces, bed constants.
#include "particlePhase.H"
#include "couplingError.H"
#include "dpmDictionary.H"
#include "meshGrid.H"

#include "dpm/core/error.hpp"
#include "dpm/coupling/voidFraction.hpp"

namespace Foam
{

template<int D>
particlePhase<D>::particlePhase(const fvMesh& mesh, const IOdictionary& props, const vector& g,
                                const gasProperties& gas, const couplingSettings& coupling)
:
    mesh_(mesh),
    gas_(gas),
    coupling_(coupling),
    settings_(dpmDictionary::readSettings
    (
        props, g, mesh.time().deltaTValue(), {"coupling"}, dpmDictionary::DomainFrom::mesh, &mesh
    )),
    grid_(meshGrid<D>(mesh))
{
    for (int d = 0; d < D; ++d)
    {
        settings_.domain.lo[d] = grid_.lo[d];
        settings_.domain.hi[d] = grid_.hi[d];
        settings_.domain.periodic[d] = grid_.periodic[d];
    }
    const dpm::InitialFill fill = dpmDictionary::readInitialFill(props, settings_);
    const dpm::Species& sp = settings_.species[fill.species];    // the bed's species
    system_.particleDiameter = 2*sp.radius;
    system_.particleDensity = sp.density;
    system_.gasDensity = gas_.density;
    system_.gasViscosity = gas_.viscosity;
    system_.gravity = mag(vector(settings_.gravity[0], settings_.gravity[1], settings_.gravity[2]));
    try
    {
        uMf_ = dpm::minimumFluidizationVelocity(system_, coupling_.minimumFluidizationVoidFraction);
        uTerminal_ = dpm::terminalVelocity(system_);
        settings_.autoModel.gas = true;     // particleModel auto: a gas-fluidized scene or a bed below u_mf
        if (coupling_.inletGiven && !coupling_.inflows[0].fromBoundaryCondition)
        {
            const inflowSettings& in = coupling_.inflows[0];
            settings_.autoModel.uOverUmf =
                in.superficial->value(mesh.time().value())*(in.uMfMultiple ? uMf_ : 1.0)/uMf_;
        }
        const bool rotation = dpm::needsRotation(settings_);
        auto particles = fill.type == dpm::InitialFill::Type::list
            ? dpm::listedParticles<D>(settings_, fill, rotation) : dpm::generateParticles<D>(settings_, fill, rotation);
        sim_ = std::make_unique<dpm::Simulation<D>>(settings_, std::move(particles), mesh.time().value());
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(std::string(e.what()) + " (constant/dpmProperties)");
    }
    auto addGasForce = [&](dpm::ForceRole role)
    {
        return static_cast<dpm::ParticleAcceleration<D>*>
        (
            &sim_->addForce(std::make_unique<dpm::ParticleAcceleration<D>>(role))
        );
    };
    dragForce_ = addGasForce(dpm::ForceRole::drag);
    pressureForce_ = addGasForce(dpm::ForceRole::pressureGradient);
    const double dp = system_.particleDiameter;
    cellVolume_ = D == 2 ? dpm::virtualCellVolume(grid_.h[0], grid_.h[1], dp) : grid_.cellVolume();
    double weight = 0;
    const auto& p = sim_->particles();
    for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i]*(1.0 - gas_.density/sp.density)*mag(g);
    const double width = grid_.hi[0] - grid_.lo[0];
    bottomArea_ = D == 2 ? width*dpm::virtualDepth(dp) : width*(grid_.hi[1] - grid_.lo[1]);
    buoyantWeightPerArea_ = weight/bottomArea_;
}


template class particlePhase<2>;
template class particlePhase<3>;

} // End namespace Foam
