// Area-weighting stencils of particles on the cell-centred gas grid.
#include "dpm/coupling/gridWeights.hpp"
#include "dpm/core/error.hpp"

#include <cmath>
#include <string>

namespace dpm {

namespace {

//- Along one direction: nodes at lo + (k + offset) h, k = 0 .. m - 1. Position s (in units
//  of h from lo) lies between nodes i and j at fraction t; clamped beyond the end nodes,
//  wrapped when periodic.
struct AxisWeights { int i, j; double t; };

AxisWeights axisWeights(double s, double offset, int m, bool periodic, int n)
{
    const double u = s - offset;
    const double fl = std::floor(u);
    const int a = static_cast<int>(fl);
    const double t = u - fl;
    if (periodic) return {((a % n) + n) % n, ((a + 1) % n + n) % n, t};
    if (a < 0 || m == 1) return {0, 0, 0.0};                  // before the first node
    if (a >= m - 1) return {m - 1, m - 1, 0.0};                 // beyond the last node
    return {a, a + 1, t};
}

//- Tensor-product stencil from per-direction weights; nodes numbered i + m0 (j + m1 k).
template<int D>
InterpolationStencil<D> tensorStencil(const std::array<AxisWeights, D>& w, const std::array<int, D>& m)
{
    InterpolationStencil<D> st;
    for (int k = 0; k < st.size; ++k)
    {
        int index = 0, stride = 1;
        double weight = 1;
        for (int d = 0; d < D; ++d)
        {
            const bool up = (k >> d) & 1;
            index += (up ? w[d].j : w[d].i)*stride;
            stride *= m[d];
            weight *= up ? w[d].t : 1.0 - w[d].t;
        }
        st.cell[k] = index;
        st.weight[k] = weight;
    }
    return st;
}

} // namespace

template<int D>
InterpolationStencil<D> interpolationStencil(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x)
{
    // Centre of cell k is at lo + (k + 1/2) h.
    std::array<AxisWeights, D> w{};
    for (int d = 0; d < D; ++d)
        w[d] = axisWeights((x[d] - g.lo[d])*g.invH[d], 0.5, g.n[d], g.periodic[d], g.n[d]);
    return tensorStencil<D>(w, g.n);
}

template<int D>
std::array<int, D> internalFaceCounts(const FluidGrid<D>& g, int normal)
{
    std::array<int, D> m = g.n;
    m[normal] = g.n[normal] - 1;
    return m;
}

namespace {

template<int D>
void checkFaceDirection(const FluidGrid<D>& g, int normal)
{
    if (g.periodic[normal] || g.n[normal] < 2)
        throw Error("faceStencil: direction " + std::to_string(normal)
                    + " needs at least two cells and no periodicity");
}

//- faceStencil without its check of the direction (done once per build, not per particle).
template<int D>
inline InterpolationStencil<D> faceStencilOf(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x, int normal)
{
    // internal faces normal to `normal` at lo + (k + 1) h; cell centres across
    std::array<AxisWeights, D> w{};
    for (int d = 0; d < D; ++d)
    {
        const double s = (x[d] - g.lo[d])*g.invH[d];
        w[d] = d == normal ? axisWeights(s, 1.0, g.n[d] - 1, false, g.n[d])
                           : axisWeights(s, 0.5, g.n[d], g.periodic[d], g.n[d]);
    }
    return tensorStencil<D>(w, internalFaceCounts(g, normal));
}

} // namespace

template<int D>
InterpolationStencil<D> faceStencil(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x, int normal)
{
    checkFaceDirection(g, normal);
    return faceStencilOf<D>(g, x, normal);
}

template<int D>
void FaceWeights<D>::build(const FluidGrid<D>& g, const typename FluidGrid<D>::Coordinates& r)
{
    const std::size_t n = r[0].size();
    for (int d = 0; d < D; ++d)
    {
        checkFaceDirection(g, d);
        stencil_[d].resize(n);
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = r[d][p];
        for (int d = 0; d < D; ++d) stencil_[d][p] = faceStencilOf<D>(g, x, d);
    }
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
template InterpolationStencil<2> faceStencil<2>(const FluidGrid<2>&, const FluidGrid<2>::Point&, int);
template InterpolationStencil<3> faceStencil<3>(const FluidGrid<3>&, const FluidGrid<3>::Point&, int);
template std::array<int, 2> internalFaceCounts<2>(const FluidGrid<2>&, int);
template std::array<int, 3> internalFaceCounts<3>(const FluidGrid<3>&, int);
template class FaceWeights<2>;
template class FaceWeights<3>;
template InterpolationStencil<3> interpolationStencil<3>(const FluidGrid<3>&, const FluidGrid<3>::Point&);
template class GridWeights<2>;
template class GridWeights<3>;

} // namespace dpm
