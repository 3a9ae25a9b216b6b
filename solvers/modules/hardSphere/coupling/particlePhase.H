// The particle side the coupling classes share: dpmLib settings, grid, simulation, gas forces, bed constants.
#ifndef particlePhase_H
#define particlePhase_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "gasProperties.H"
#include "couplingSettings.H"
#include "couplingKernels.H"

#include "dpm/closures/fluidization.hpp"
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/settings.hpp"
#include "dpm/models/simulation.hpp"

#include <chrono>
#include <memory>

namespace Foam
{

template<int D>
class particlePhase
{
public:
    //- Settings from dpmProperties with the mesh's domain, the initial particles, the
    //  gas forces (drag and -Vp grad p, set anew every step), and the bed's constants
    //  for the species the bed is made of.
    particlePhase(const fvMesh& mesh, const IOdictionary& props, const vector& g,
                  const gasProperties& gas, const couplingSettings& coupling);

    const fvMesh& mesh() const { return mesh_; }
    const gasProperties& gas() const { return gas_; }
    const couplingSettings& coupling() const { return coupling_; }
    const dpm::Settings& settings() const { return settings_; }
    const dpm::FluidGrid<D>& grid() const { return grid_; }
    dpm::Simulation<D>& sim() { return *sim_; }
    const dpm::Simulation<D>& sim() const { return *sim_; }
    dpm::ParticleAcceleration<D>& dragForce() { return *dragForce_; }
    dpm::ParticleAcceleration<D>& pressureForce() { return *pressureForce_; }
    //- The bed's particles and gas (Ergun, u_mf, terminal velocity).
    const dpm::GasParticleSystem& system() const { return system_; }
    //- u_mf by the Ergun force balance at minimumFluidizationVoidFraction, terminal velocity.
    double uMf() const { return uMf_; }
    double uTerminal() const { return uTerminal_; }
    //- Gas volume of a cell: 2-D the virtual depth of eq. 2.50, 3-D the cell volume.
    double cellVolume() const { return cellVolume_; }
    //- Floor area (2-D: width x virtual depth) and buoyant weight of the particles over it.
    double bottomArea() const { return bottomArea_; }
    double buoyantWeightPerArea() const { return buoyantWeightPerArea_; }
    double deltaT() const { return settings_.deltaT; }
    double now() const { return mesh_.time().value(); }
    //- Wall time spent in the coupling kernels (void fraction, weights, drag, gas forces), per kernel.
    const couplingTimes& couplingSeconds() const { return couplingSeconds_; }
    void addCouplingTime(couplingKernel k, std::chrono::steady_clock::time_point since)
    { couplingSeconds_.add(k, since); }

private:
    const fvMesh& mesh_;
    const gasProperties& gas_;
    const couplingSettings& coupling_;
    dpm::Settings settings_;
    dpm::FluidGrid<D> grid_;
    std::unique_ptr<dpm::Simulation<D>> sim_;
    dpm::ParticleAcceleration<D>* dragForce_ = nullptr;
    dpm::ParticleAcceleration<D>* pressureForce_ = nullptr;
    dpm::GasParticleSystem system_;
    double uMf_ = 0, uTerminal_ = 0, cellVolume_ = 1, bottomArea_ = 1, buoyantWeightPerArea_ = 0;
    couplingTimes couplingSeconds_;
};

} // End namespace Foam

#endif
