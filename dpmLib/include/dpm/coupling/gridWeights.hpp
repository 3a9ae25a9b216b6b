// Area weighting (eqs. 2.39-2.40; trilinear in 3-D) of cell-centred gas values, and its transpose.
#pragma once
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/particles.hpp"

#include <array>
#include <vector>

namespace dpm {

//- The 2^D cell centres around a point and their weights. Along each direction the point
//  lies between centres i and i+1 at fraction f = delta/DX in [0, 1]; the weights are the
//  products of (1 - f) and f, which is eq. 2.40 divided by DX DY (eq. 2.39). The thesis
//  interpolates on its staggered grid; here every value is cell-centred (OpenFOAM), so the
//  nodes are the cell centres. Between a non-periodic boundary and the first (last) row of
//  centres, f is clamped, so the value is that of the nearest centre row (zero-gradient
//  extrapolation) and the weight stays inside the domain. Periodic directions wrap.
//  Weights are >= 0 and sum to 1 to round-off.
template<int D>
struct InterpolationStencil
{
    static constexpr int size = 1 << D;
    std::array<int, size> cell{};
    std::array<double, size> weight{};

    //- Value at the point of a cell field; component `comp` of a field stored with
    //  `stride` doubles per cell (stride 3 reads an OpenFOAM vectorField's x, y or z).
    double interpolate(const double* field, int stride = 1, int comp = 0) const
    {
        double s = 0;
        for (int k = 0; k < size; ++k) s += weight[k]*field[static_cast<std::size_t>(cell[k])*stride + comp];
        return s;
    }
    //- Transpose of interpolate: field[cell] += weight * value. The cells receive exactly
    //  weight_k value, summing to value to round-off (Newton's third law, eq. 2.49).
    void spread(double value, double* field, int stride = 1, int comp = 0) const
    {
        for (int k = 0; k < size; ++k) field[static_cast<std::size_t>(cell[k])*stride + comp] += weight[k]*value;
    }
};

//- Stencil of point x on grid g.
template<int D>
InterpolationStencil<D> interpolationStencil(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x);

//- Internal faces normal to direction `normal`: counts per direction (n, with n - 1
//  along the normal). Face (i, j[, k]) of that set lies at lo + (i + 1) h along the
//  normal and at the cell centres across; it is numbered i + m0 (j + m1 k).
template<int D>
std::array<int, D> internalFaceCounts(const FluidGrid<D>& g, int normal);

//- Stencil of point x over the internal faces normal to `normal` (a staggered grid, as the
//  thesis's, for face-normal gas velocities): the same products of (1 - f) and f, clamped
//  to the first and last internal face along the normal, so that nothing lands on a
//  boundary face (whose value a boundary condition fixes). Throws for a periodic direction
//  or one with fewer than two cells.
template<int D>
InterpolationStencil<D> faceStencil(const FluidGrid<D>& g, const typename FluidGrid<D>::Point& x, int normal);

//- Face stencils of all particles, one set per direction.
template<int D>
class FaceWeights
{
public:
    void build(const FluidGrid<D>& g, const typename FluidGrid<D>::Coordinates& r);
    const InterpolationStencil<D>& at(int normal, std::size_t p) const { return stencil_[normal][p]; }
    std::size_t size() const { return stencil_[0].size(); }

private:
    std::array<std::vector<InterpolationStencil<D>>, D> stencil_;
};

//- Stencils of all particles, made once per step and used both ways: gas values at the
//  particles (drag, eq. 2.34) and the particles' reaction forces back on the gas (eq. 2.49).
template<int D>
class GridWeights
{
public:
    void build(const FluidGrid<D>& g, const typename FluidGrid<D>::Coordinates& r);
    //- From the lazily advanced positions of a particle store at time T.
    void buildAt(const FluidGrid<D>& g, const ParticleStore<D>& p, double T);

    std::size_t size() const { return stencil_.size(); }
    const InterpolationStencil<D>& operator[](std::size_t p) const { return stencil_[p]; }

    //- out[p] = field interpolated at particle p (strided component as in the stencil).
    void interpolate(const double* field, std::vector<double>& out, int stride = 1, int comp = 0) const;
    //- field[c] += sum over particles of weight value[p]; field is not cleared.
    void spread(const std::vector<double>& value, double* field, int stride = 1, int comp = 0) const;
    //- Force per unit volume of the particles on the gas: field[c] -= sum weight force[p]/cellVolume,
    //  the reaction -F_p to the drag force F_p on each particle (Newton's third law). This is the
    //  term -S_p of eq. 2.42 with S_p = (1/V) sum F_p; eq. 2.49 as printed carries an extra minus
    //  sign, which would let the gas gain the particles' drag. In 2-D, pass the cell volume in use
    //  (the mesh's, or virtualCellVolume of eq. 2.50).
    void spreadReaction(const std::vector<double>& force, double cellVolume, double* field,
                        int stride = 1, int comp = 0) const;

private:
    std::vector<InterpolationStencil<D>> stencil_;
};

} // namespace dpm
