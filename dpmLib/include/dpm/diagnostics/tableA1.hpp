// Table A1 of the thesis (appendix 1, "Energy budget analysis of particles in dense
// gas-fluidized beds"): time averages of the energy budget over a statistics window.
#pragma once
#include "dpm/core/particles.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dpm {

//- What one sample of the window needs (J, m, (m/s)^2, s).
struct TableA1Sample
{
    double time = 0;
    double kinetic = 0, rotational = 0, potential = 0;  // eqs. 2.57-2.59
    double input = 0;           // E_drag + E_buoy since any fixed origin (eqs. 2.60, 2.61)
    double dissipated = 0;      // E_dsp since the same origin (eqs. 2.27-2.29)
    double thetaGlobal = 0;     // globalGranularTemperature()
    double massCentre = 0;      // <h>, eq. 3.8, above the floor
    double initialTotal = 0;    // E_tot^0, eq. 2.63
};

//- The columns of Table A1 over a window (SI units; the table prints mJ and mJ/s).
struct TableA1Row
{
    double W_drg = 0;           // mean power of drag and -Vp grad p, J/s
    double W_dsp = 0;           // mean dissipation rate, J/s
    double E_kin = 0, E_rot = 0, E_pot = 0, E_tot = 0;  // window means, J
    double E_kinToE_tot = 0, E_potToE_tot = 0, E_rotToE_tot = 0;
    double E_kinRotToE_pot = 0;             // (E_kin + E_rot)/E_pot
    double E_pot_mf = 0;                    // M g (floor + <h_mf>), J
    double E_kinRotToE_potMinusE_pot_mf = 0;// (E_kin + E_rot)/(E_pot - E_pot,mf)
    // the two columns that add a rate to an energy, as the table's values do, with the
    // rates taken over 1 s (see tableA1.cpp):
    double W_dspToW_drgPlusE_tot0 = 0;      // "W_dsp,t/(W_drg,t + E_tot^0)"
    double W_dspPlusE_totToE_potMinusE_pot_mf = 0;  // "(W_dsp + E_kin + E_rot)/(E_pot - E_pot,mf)"
    double theta = 0;           // window mean of the global granular temperature, (m/s)^2
    double massCentre = 0;      // window mean of <h>, m
    double massCentreMf = 0;    // <h_mf>, m
    double fr = 0;              // <C^2>/(g <h>): theta/(g <h>), eq. 3.7
    double frMf = 0;            // <C^2>/(g (<h> - <h_mf>))
    double duration = 0;        // s covered by the window
    long long samples = 0;
};

//- Eq. 2.52 with the whole assembly as the "specified volume": mass-weighted
//  sum |v - V|^2 / (D M), V the mass-mean velocity. In 2-D (n = D = 2) it equals
//  (E_kin - M V^2/2)/M, so that eq. 3.7's E_gran/E_pot "=" theta/(g <h>) holds exactly.
template<int D>
double globalGranularTemperature(const ParticleStore<D>& p);

//- <h_mf>: the mass centre above the floor of the particles' volume packed at eps_mf
//  over the bottom area, half its height. 2-D: the bottom is width x one particle
//  diameter (`depth`), the layer of the disks. Table A1's own columns imply
//  E_pot,mf = 5.10-5.16 mJ (<h_mf> = 0.0623-0.0631 m) in every row: this gives 5.17 mJ
//  (0.0629 m) for Table 3.1's 16,000 particles at eps_mf = 0.4.
double massCentreAtMinimumFluidization(double particleVolume, double bottomArea, double voidFractionMf);

//- Accumulates samples from `start` on; the work and dissipation rates are the changes
//  between the first and the last sample over the time between them.
class TableA1Window
{
public:
    TableA1Window(double start = 0, double massCentreMf = 0, double totalWeight = 0,
                  double floorPotential = 0, double g = 9.81);
    void add(const TableA1Sample& s);
    TableA1Row row() const;
    //- The accumulators, each with its state-entry name (restart).
    std::vector<std::pair<std::string, double*>> entries();

private:
    double start_, massCentreMf_, weight_, floorPotential_, g_;
    double n_ = 0, t0_ = 0, t1_ = 0, input0_ = 0, input1_ = 0, dsp0_ = 0, dsp1_ = 0;
    double sumKin_ = 0, sumRot_ = 0, sumPot_ = 0, sumTheta_ = 0, sumH_ = 0, initialTotal_ = 0;
};

} // namespace dpm
