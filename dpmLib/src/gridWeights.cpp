// Area-weighting stencils of particles on the cell-centred gas grid.
#include "dpm/gridWeights.hpp"
#include "dpm/error.hpp"

#include <cmath>
#include <string>

namespace dpm {

template<int D>
InterpolationStencil<D> interpolationStencil(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x)
{
    std::array<int, D> i{}, j{};
    std::array<double, D> f{};
    for (int d = 0; d < D; ++d)
    {
        // Centre of cell k is at lo + (k + 1/2) h: position in centre units.
        const double s = (x[d] - g.lo[d])*g.invH[d] - 0.5;
        const double fl = std::floor(s);
        int a = static_cast<int>(fl);
        double t = s - fl;
        if (g.periodic[d])
        {
            i[d] = g.fold(d, a);
            j[d] = g.fold(d, a + 1);
        }
        else if (a < 0 || g.n[d] == 1)
        {
            i[d] = j[d] = 0; t = 0;                 // before the first centre row
        }
        else if (a >= g.n[d] - 1)
        {
            i[d] = j[d] = g.n[d] - 1; t = 0;        // beyond the last centre row
        }
        else
        {
            i[d] = a;
            j[d] = a + 1;
        }
        f[d] = t;
    }
    InterpolationStencil<D> st;
    for (int k = 0; k < st.size; ++k)
    {
        std::array<int, D> c{};
        double w = 1;
        for (int d = 0; d < D; ++d)
        {
            const bool up = (k >> d) & 1;
            c[d] = up ? j[d] : i[d];
            w *= up ? f[d] : 1.0 - f[d];
        }
        st.cell[k] = g.index(c);
        st.weight[k] = w;
    }
    return st;
}

template<int D>
void GridWeights<D>::build(const FluidGrid<D>& g, const typename FluidGrid<D>::Coordinates& r)
{
    const std::size_t n = r[0].size();
    for (int d = 1; d < D; ++d)
        if (r[d].size() != n)
            throw Error("GridWeights: " + std::to_string(r[d].size()) + " coordinates in direction "
                        + std::to_string(d) + " for " + std::to_string(n) + " particles");
    stencil_.resize(n);
    for (std::size_t p = 0; p < n; ++p)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = r[d][p];
        stencil_[p] = interpolationStencil(g, x);
    }
}

template<int D>
void GridWeights<D>::buildAt(const FluidGrid<D>& g, const ParticleStore<D>& ps, double T)
{
    stencil_.resize(ps.size());
    for (std::size_t p = 0; p < ps.size(); ++p)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = ps.positionAt(d, p, T);
        stencil_[p] = interpolationStencil(g, x);
    }
}

template<int D>
void GridWeights<D>::interpolate(const double* field, std::vector<double>& out, int stride, int comp) const
{
    out.resize(stencil_.size());
    for (std::size_t p = 0; p < stencil_.size(); ++p) out[p] = stencil_[p].interpolate(field, stride, comp);
}

template<int D>
void GridWeights<D>::spread(const std::vector<double>& value, double* field, int stride, int comp) const
{
    if (value.size() != stencil_.size())
        throw Error("GridWeights::spread: " + std::to_string(value.size()) + " values for "
                    + std::to_string(stencil_.size()) + " particles");
    for (std::size_t p = 0; p < stencil_.size(); ++p) stencil_[p].spread(value[p], field, stride, comp);
}

template<int D>
void GridWeights<D>::spreadReaction(const std::vector<double>& force, double cellVolume, double* field,
                                    int stride, int comp) const
{
    if (!(cellVolume > 0)) throw Error("GridWeights::spreadReaction: cell volume must be positive");
    if (force.size() != stencil_.size())
        throw Error("GridWeights::spreadReaction: " + std::to_string(force.size()) + " forces for "
                    + std::to_string(stencil_.size()) + " particles");
    const double s = -1.0/cellVolume;
    for (std::size_t p = 0; p < stencil_.size(); ++p) stencil_[p].spread(s*force[p], field, stride, comp);
}

template InterpolationStencil<2> interpolationStencil<2>(const FluidGrid<2>&, const FluidGrid<2>::Point&);
template InterpolationStencil<3> interpolationStencil<3>(const FluidGrid<3>&, const FluidGrid<3>::Point&);
template class GridWeights<2>;
template class GridWeights<3>;

} // namespace dpm
