// Table A1's columns (thesis appendix 1) as time averages over a statistics window.
#include "dpm/diagnostics/tableA1.hpp"

namespace dpm {

template<int D>
double globalGranularTemperature(const ParticleStore<D>& p)
{
    // Eq. 2.52: "theta = (1/n) sum_1^N (C_k^2)/N", "N is particle number in a specified
    // volume"; eq. 3.7: "theta is the global granular temperature" - the specified volume
    // is the whole bed, C_k = v_k minus the mean velocity of all particles (eq. 2.53).
    double M = 0;
    std::array<double, D> mv{};
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        M += p.mass[i];
        for (int d = 0; d < D; ++d) mv[d] += p.mass[i]*p.v[d][i];
    }
    if (M == 0) return 0;
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < D; ++d)
        {
            const double c = p.v[d][i] - mv[d]/M;
            s += p.mass[i]*c*c;
        }
    return s/(D*M);
}

double massCentreAtMinimumFluidization(double particleVolume, double bottomArea, double voidFractionMf)
{
    if (bottomArea <= 0 || voidFractionMf >= 1) return 0;
    return 0.5*particleVolume/(bottomArea*(1.0 - voidFractionMf));
}

TableA1Window::TableA1Window(double start, double massCentreMf, double totalWeight, double floorPotential,
                             double g)
:
    start_(start), massCentreMf_(massCentreMf), weight_(totalWeight), floorPotential_(floorPotential), g_(g)
{}

void TableA1Window::add(const TableA1Sample& s)
{
    if (s.time < start_) return;
    if (n_ == 0)
    {
        t0_ = s.time;
        input0_ = s.input;
        dsp0_ = s.dissipated;
    }
    t1_ = s.time;
    input1_ = s.input;
    dsp1_ = s.dissipated;
    n_ += 1;
    sumKin_ += s.kinetic;
    sumRot_ += s.rotational;
    sumPot_ += s.potential;
    sumTheta_ += s.thetaGlobal;
    sumH_ += s.massCentre;
    initialTotal_ = s.initialTotal;
}

TableA1Row TableA1Window::row() const
{
    TableA1Row r;
    r.samples = static_cast<long long>(n_);
    r.massCentreMf = massCentreMf_;
    r.E_pot_mf = weight_*massCentreMf_ + floorPotential_;
    if (n_ == 0) return r;
    r.duration = t1_ - t0_;
    if (r.duration > 0)
    {
        // Eq. 6.7: "W_drg = E_dsp + dE_pot + dE_kin + dE_rot" - the work of the gas
        // (drag and -Vp grad p, eqs. 2.60-2.61); Table A1 gives it per second (J/s).
        r.W_drg = (input1_ - input0_)/r.duration;
        r.W_dsp = (dsp1_ - dsp0_)/r.duration;
    }
    r.E_kin = sumKin_/n_;
    r.E_rot = sumRot_/n_;
    r.E_pot = sumPot_/n_;
    r.E_tot = r.E_kin + r.E_rot + r.E_pot;          // eq. 2.63's sum, at each instant
    if (r.E_tot != 0)
    {
        r.E_kinToE_tot = r.E_kin/r.E_tot;
        r.E_potToE_tot = r.E_pot/r.E_tot;
        r.E_rotToE_tot = r.E_rot/r.E_tot;
    }
    if (r.E_pot != 0) r.E_kinRotToE_pot = (r.E_kin + r.E_rot)/r.E_pot;
    if (r.E_pot != r.E_pot_mf) r.E_kinRotToE_potMinusE_pot_mf = (r.E_kin + r.E_rot)/(r.E_pot - r.E_pot_mf);
    // The table's printed values of these two columns follow W_dsp x 1 s / (W_drg x 1 s +
    // E_tot^0) and (W_dsp x 1 s + E_tot)/(E_pot - E_pot,mf): in every row, these give
    // E_tot^0 = 6.4-7.2 mJ (a bed near rest) and E_pot,mf = 5.10-5.14 mJ (as the other
    // columns), and the ideal-collision rows (W_dsp = 0) print E_tot/(E_pot - E_pot,mf)
    // (2.678 = 8.315/3.10), not their (E_kin + E_rot)/(E_pot - E_pot,mf) (0.0347): the
    // second header leaves out E_pot. Eq. 2.64's f_dsp at the end is energy_fDsp.
    if (r.W_drg*1.0 + initialTotal_ != 0) r.W_dspToW_drgPlusE_tot0 = r.W_dsp*1.0/(r.W_drg*1.0 + initialTotal_);
    if (r.E_pot != r.E_pot_mf)
        r.W_dspPlusE_totToE_potMinusE_pot_mf = (r.W_dsp*1.0 + r.E_tot)/(r.E_pot - r.E_pot_mf);
    r.theta = sumTheta_/n_;
    r.massCentre = sumH_/n_;
    // Eq. 3.7: "Fr = E_gran/E_pot = theta/(g <h>)"; Table A1's fr columns:
    // <C^2>/(g <h>) and <C^2>/(g (<h> - <h_mf>)), ratios of the window means.
    if (r.massCentre > 0) r.fr = r.theta/(g_*r.massCentre);
    if (r.massCentre != massCentreMf_) r.frMf = r.theta/(g_*(r.massCentre - massCentreMf_));
    return r;
}

std::vector<std::pair<std::string, double*>> TableA1Window::entries()
{
    return {{"samples", &n_}, {"t0", &t0_}, {"t1", &t1_}, {"input0", &input0_}, {"input1", &input1_},
            {"dissipated0", &dsp0_}, {"dissipated1", &dsp1_}, {"sumKinetic", &sumKin_},
            {"sumRotational", &sumRot_}, {"sumPotential", &sumPot_}, {"sumTheta", &sumTheta_},
            {"sumMassCentre", &sumH_}, {"initialTotal", &initialTotal_}};
}

template double globalGranularTemperature<2>(const ParticleStore<2>&);
template double globalGranularTemperature<3>(const ParticleStore<3>&);

} // namespace dpm
