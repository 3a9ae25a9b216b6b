// Flow-structure measures: cell motion, granular temperature, E_conv/E_gran, Froude numbers.
#include "dpm/diagnostics/flowStructure.hpp"

#include <cmath>

namespace dpm {

template<int D>
CellMotion<D> cellMotion(const FluidGrid<D>& grid, const ParticleStore<D>& p)
{
    const int nc = grid.nCells();
    CellMotion<D> c;
    c.count.assign(nc, 0);
    c.mass.assign(nc, 0.0);
    c.theta.assign(nc, 0.0);
    for (auto& v : c.meanVelocity) v.assign(nc, 0.0);
    std::vector<double> sumV2(nc, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = p.r[d][i];
        const int k = grid.cellOf(x);
        if (k < 0) continue;                        // outside (validated runs have none)
        ++c.count[k];
        c.mass[k] += p.mass[i];
        for (int d = 0; d < D; ++d)
        {
            c.meanVelocity[d][k] += p.mass[i]*p.v[d][i];
            sumV2[k] += p.mass[i]*p.v[d][i]*p.v[d][i];
        }
    }
    for (int k = 0; k < nc; ++k)
    {
        if (c.mass[k] == 0) continue;
        double mean2 = 0;
        for (int d = 0; d < D; ++d)
        {
            c.meanVelocity[d][k] /= c.mass[k];
            mean2 += c.meanVelocity[d][k]*c.meanVelocity[d][k];
        }
        // <|v - v_c|^2> = <|v|^2> - |v_c|^2 (mass-weighted), never below 0 by round-off
        c.theta[k] = std::max(0.0, sumV2[k]/c.mass[k] - mean2)/D;
    }
    return c;
}

template<int D>
FlowStructure flowStructure(const CellMotion<D>& cells, const ParticleStore<D>& p, int up,
                            double floor, double g)
{
    FlowStructure f;
    double M = 0, mh = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        M += p.mass[i];
        mh += p.mass[i]*(p.r[up][i] - floor);
    }
    for (std::size_t k = 0; k < cells.mass.size(); ++k)
    {
        double v2 = 0;
        for (int d = 0; d < D; ++d) v2 += cells.meanVelocity[d][k]*cells.meanVelocity[d][k];
        f.convective += 0.5*cells.mass[k]*v2;
        f.granular += 0.5*D*cells.mass[k]*cells.theta[k];
        f.theta += cells.mass[k]*cells.theta[k];
    }
    if (M > 0)
    {
        f.theta /= M;
        f.massCentre = mh/M;
    }
    f.froude = f.massCentre > 0 && g > 0 ? f.theta/(g*f.massCentre) : 0.0;
    return f;
}

double dissipationFroude(double dissipated, double dGranular, double dRotational, double dPotential)
{
    return dPotential != 0 ? (dissipated + dGranular + dRotational)/dPotential : 0.0;
}

double solidsFractionFluctuation(const std::vector<double>& voidFraction)
{
    if (voidFraction.empty()) return 0;
    double mean = 0;
    for (double e : voidFraction) mean += 1.0 - e;
    mean /= voidFraction.size();
    double s = 0;
    for (double e : voidFraction) s += (1.0 - e - mean)*(1.0 - e - mean);
    return s/voidFraction.size();
}

template CellMotion<2> cellMotion<2>(const FluidGrid<2>&, const ParticleStore<2>&);
template CellMotion<3> cellMotion<3>(const FluidGrid<3>&, const ParticleStore<3>&);
template FlowStructure flowStructure<2>(const CellMotion<2>&, const ParticleStore<2>&, int, double, double);
template FlowStructure flowStructure<3>(const CellMotion<3>&, const ParticleStore<3>&, int, double, double);

} // namespace dpm
