// Uniform Cartesian gas grid (origin, cell size, cell counts), numbered x fastest as blockMesh does.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace dpm {

//- The gas-phase mesh as the coupling kernels see it: D = 2 (x-y; the one-cell-thick
//  OpenFOAM mesh has thickness `depth` in z) or D = 3. Cell (i, j[, k]) has linear
//  index i + n[0]*(j + n[1]*k), the numbering of a single blockMesh block. A periodic
//  direction wraps cell indices; a non-periodic one is closed at lo and hi.
template<int D>
struct FluidGrid
{
    using Point = std::array<double, D>;
    using Coordinates = std::array<std::vector<double>, D>;   // particle centres, one array per direction
    std::array<double, D> lo{}, hi{}, h{}, invH{};
    std::array<int, D> n{};
    std::array<bool, D> periodic{};
    double depth = 1.0;    // 2-D only: mesh thickness in z (OpenFOAM's cell volume is h0 h1 depth)

    FluidGrid() = default;
    //- Throws dpm::Error unless hi > lo, n >= 1 and depth > 0.
    FluidGrid(const std::array<double, D>& lo, const std::array<double, D>& hi,
              const std::array<int, D>& n, const std::array<bool, D>& periodic = {},
              double depth = 1.0);

    int nCells() const { int c = 1; for (int d = 0; d < D; ++d) c *= n[d]; return c; }
    //- Cell area (2-D) or volume (3-D): the measure the solids fraction refers to.
    double cellMeasure() const { double m = 1; for (int d = 0; d < D; ++d) m *= h[d]; return m; }
    //- Cell volume of the OpenFOAM mesh (2-D: area times depth).
    double cellVolume() const { return D == 2 ? cellMeasure()*depth : cellMeasure(); }

    int index(const std::array<int, D>& ijk) const
    {
        int c = ijk[D - 1];
        for (int d = D - 2; d >= 0; --d) c = c*n[d] + ijk[d];
        return c;
    }
    std::array<int, D> ijk(int cell) const
    {
        std::array<int, D> r{};
        for (int d = 0; d < D; ++d) { r[d] = cell % n[d]; cell /= n[d]; }
        return r;
    }
    //- Unbounded cell coordinate of x along d: floor((x - lo)/h).
    int rawCell(int d, double x) const { return static_cast<int>(std::floor((x - lo[d])*invH[d])); }
    //- Wrap a cell coordinate in a periodic direction, clamp it to [0, n-1] otherwise.
    int fold(int d, int i) const
    {
        if (periodic[d]) { i %= n[d]; return i < 0 ? i + n[d] : i; }
        return i < 0 ? 0 : (i >= n[d] ? n[d] - 1 : i);
    }
    //- Cell containing point x (hi itself belongs to the last cell); -1 when x lies
    //  outside in a non-periodic direction.
    int cellOf(const std::array<double, D>& x) const
    {
        std::array<int, D> c{};
        for (int d = 0; d < D; ++d)
        {
            const int i = rawCell(d, x[d]);
            if (!periodic[d] && (x[d] < lo[d] || x[d] > hi[d])) return -1;
            c[d] = fold(d, i);
        }
        return index(c);
    }
    double centre(int d, int i) const { return lo[d] + (i + 0.5)*h[d]; }
    std::array<double, D> centre(int cell) const
    {
        const auto c = ijk(cell);
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = centre(d, c[d]);
        return x;
    }

    //- Check a mesh against this grid: nCells centres, x y z interleaved with `stride`
    //  doubles per cell (3 for OpenFOAM's vectorField), in the mesh's cell order. Throws
    //  dpm::Error naming the first cell whose centre is further than relTol*min(h)
    //  from centre(cell), or a wrong cell count: the coupling needs this exact grid.
    void checkCellCentres(const double* xyz, std::size_t nCells, int stride, double relTol = 1e-6) const;
};

} // namespace dpm
