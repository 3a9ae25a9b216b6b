// Bed-scale gas-solid relations: ideal-gas density, Ergun pressure gradient, u_mf, terminal velocity.
#pragma once
#include <vector>

namespace dpm {

//- Gas constant of the thesis (section 2.3.2.1), J/(mol K).
constexpr double thesisGasConstant = 8.314;
//- Mean molar mass of air (eq. 2.43), kg/mol, and the gas temperature of the thesis, K.
constexpr double airMolarMass = 28.8e-3;
constexpr double thesisGasTemperature = 293.0;

//- Ideal-gas density rho_g = M p/(R T) (eq. 2.43), kg/m^3. Pressure in Pa (1 bar = 1e5 Pa).
double idealGasDensity(double pressure, double molarMass = airMolarMass,
                       double temperature = thesisGasTemperature);

//- Equal spheres in a gas under gravity (SI units; every value > 0 except where noted).
struct GasParticleSystem
{
    double particleDiameter = 0.0;   // m
    double particleDensity = 0.0;    // kg/m^3, above the gas density
    double gasDensity = 0.0;         // kg/m^3 (idealGasDensity(p) at operating pressure p)
    double gasViscosity = 0.0;       // Pa s
    double gravity = 9.81;           // m/s^2, magnitude
};

//- Ergun's frictional pressure gradient of a fixed bed (Pa/m) at void fraction eps in
//  (0, 1) and superficial gas velocity U (Ergun 1952; eq. 2.35 is the same law per unit
//  slip, with U = eps |u - v|):
//      -dp/dz = 150 (1-eps)^2/eps^3 mu U/d^2 + 1.75 (1-eps)/eps^3 rho |U| U/d.
//  Odd in U: positive when the gas flows towards +z. Excludes the gas's own weight.
double ergunPressureGradient(double voidFraction, double superficialVelocity,
                             double diameter, double gasDensity, double gasViscosity);

//- Buoyant weight of the solids per unit bed volume (Pa/m), (1 - eps)(rho_p - rho_g) g:
//  the frictional pressure gradient of a fluidized bed at void fraction eps.
double buoyantWeightGradient(const GasParticleSystem& s, double voidFraction);

//- Minimum fluidization velocity (superficial, m/s) from the Ergun force balance:
//  ergunPressureGradient(eps_mf, u_mf) = buoyantWeightGradient(eps_mf). The quadratic
//  a u^2 + b u - c = 0 is solved exactly (in the cancellation-free form
//  u = 2c/(b + sqrt(b^2 + 4ac))). eps_mf in (0, 1); Table 3.1 uses 0.4.
double minimumFluidizationVelocity(const GasParticleSystem& s, double voidFractionMf);

//- Terminal velocity (m/s) of one sphere falling in the still gas with Schiller-Naumann
//  drag (eq. 2.37 with Re = rho_g u d/mu): Cd (pi/8) d^2 rho_g u^2 = (pi/6) d^3
//  (rho_p - rho_g) g, i.e. (Cd Re/24) u = u_Stokes = (rho_p - rho_g) g d^2/(18 mu).
//  Solved by Brent's bracketing method on [0, u_Stokes] to full double precision: the
//  left side grows with u, and Schiller-Naumann drag is never below Stokes drag, so the
//  root lies in that bracket. Cd jumps up by 0.4 % at Re = 1000; if the weight falls
//  inside that jump there is no exact root and the velocity at Re = 1000 is returned.
double terminalVelocity(const GasParticleSystem& s);

//- Ergun's fixed-bed pressure drop (Pa) of a bed given cell by cell: nLayers layers of
//  height layerHeight in series (cells numbered layer by layer), the cells of a layer in
//  parallel under one pressure gradient G, each passing the superficial velocity Ergun
//  gives it (G = A u + B u^2), their mean being u. A layer with an empty cell
//  (eps = 1) passes the flow freely. For a uniform bed: nLayers h ergunPressureGradient.
double layeredErgunPressureDrop(const std::vector<double>& cellVoidFraction, int nLayers, double layerHeight,
                                const GasParticleSystem& s, double superficialVelocity);

//- The superficial velocity in (0, uMax) at which layeredErgunPressureDrop reaches
//  weightPerArea (bisection); 0 if it does not within uMax.
double layeredMinimumFluidizationVelocity(const std::vector<double>& cellVoidFraction, int nLayers,
                                          double layerHeight, const GasParticleSystem& s,
                                          double weightPerArea, double uMax);

} // namespace dpm
