// Uniform Cartesian gas grid: validation and the check of a mesh's cell centres against it.
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <sstream>

namespace dpm {

template<int D>
FluidGrid<D>::FluidGrid(const std::array<double, D>& lo_, const std::array<double, D>& hi_,
                        const std::array<int, D>& n_, const std::array<bool, D>& periodic_,
                        double depth_)
    : lo(lo_), hi(hi_), n(n_), periodic(periodic_), depth(depth_)
{
    const char* axis = "xyz";
    for (int d = 0; d < D; ++d)
    {
        if (!(hi[d] > lo[d]))
        {
            std::ostringstream s;
            s << "Fluid grid: upper bound " << hi[d] << " not above lower bound " << lo[d]
              << " in " << axis[d];
            throw Error(s.str());
        }
        if (n[d] < 1)
        {
            std::ostringstream s;
            s << "Fluid grid: " << n[d] << " cells in " << axis[d] << " (need at least 1)";
            throw Error(s.str());
        }
        h[d] = (hi[d] - lo[d])/n[d];
        invH[d] = n[d]/(hi[d] - lo[d]);
    }
    if (!(depth > 0)) throw Error("Fluid grid: depth " + std::to_string(depth) + " must be positive");
}

template<int D>
void FluidGrid<D>::checkCellCentres(const double* xyz, std::size_t nGiven, int stride, double relTol) const
{
    if (nGiven != static_cast<std::size_t>(nCells()))
    {
        std::ostringstream s;
        s << "The mesh has " << nGiven << " cells, but a uniform Cartesian grid of " << n[0];
        for (int d = 1; d < D; ++d) s << " x " << n[d];
        s << " cells was expected: the particle coupling needs a single-block uniform blockMesh";
        throw Error(s.str());
    }
    const double tol = relTol*(*std::min_element(h.begin(), h.end()));
    for (int c = 0; c < nCells(); ++c)
    {
        const auto x = centre(c);
        const double* y = xyz + static_cast<std::size_t>(c)*stride;
        for (int d = 0; d < D; ++d)
        {
            if (std::abs(y[d] - x[d]) <= tol) continue;
            std::ostringstream s;
            s.precision(10);
            s << "Cell " << c << " of the mesh has its centre at (" << y[0];
            for (int e = 1; e < D; ++e) s << ' ' << y[e];
            s << "), but a uniform Cartesian grid numbered x fastest puts it at (" << x[0];
            for (int e = 1; e < D; ++e) s << ' ' << x[e];
            s << "): the particle coupling needs a single-block uniform blockMesh";
            throw Error(s.str());
        }
    }
}

template struct FluidGrid<2>;
template struct FluidGrid<3>;

} // namespace dpm
