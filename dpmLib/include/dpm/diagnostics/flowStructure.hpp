// Flow-structure measures of the particle phase: granular temperature (2.51-2.54),
// E_conv and E_gran (3.2-3.5), Froude numbers (3.6, 3.7), bed mass centre (3.8),
// solids fraction fluctuation (2.55).
#pragma once
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/particles.hpp"

#include <array>
#include <vector>

namespace dpm {

//- Particles of each cell (by centre): count, mass, mean velocity and granular
//  temperature theta_c = <|v - v_c|^2>/D with v_c the cell's mass-weighted mean
//  velocity (eqs. 2.51-2.53; 2.54 in 2-D).
template<int D>
struct CellMotion
{
    std::vector<int> count;
    std::vector<double> mass, theta;
    std::array<std::vector<double>, D> meanVelocity;
};

template<int D>
CellMotion<D> cellMotion(const FluidGrid<D>& grid, const ParticleStore<D>& p);

//- Global measures at one instant.
struct FlowStructure
{
    double theta = 0;           // mass-weighted mean of |v - v_cell|^2 / D over particles (2.54)
    double convective = 0;      // E_conv, eq. 3.4: sum of 1/2 M_c |v_c|^2
    double granular = 0;        // E_gran, eq. 3.5: sum of D/2 M_c theta_c (so that 3.2 holds)
    double massCentre = 0;      // <h>, eq. 3.8: mean height above the floor (mass-weighted)
    double froude = 0;          // eq. 3.7: theta / (g <h>)
};

//- `up` is the vertical direction, `floor` its lower bound, g the gravity magnitude.
template<int D>
FlowStructure flowStructure(const CellMotion<D>& cells, const ParticleStore<D>& p, int up,
                            double floor, double g);

//- Eq. 3.6: (E_dsp + dE_gran + dE_rot) / (E_pot - E_pot^0), 0 while the denominator is 0.
double dissipationFroude(double dissipated, double dGranular, double dRotational, double dPotential);

//- Eq. 2.55: mean over all cells of (f_s - <f_s>)^2, f_s = 1 - eps.
double solidsFractionFluctuation(const std::vector<double>& voidFraction);

} // namespace dpm
