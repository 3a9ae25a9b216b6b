// Building the staggered-face map of the mesh and reading surface fields in its order.
#include "faceMap.H"
#include "couplingError.H"

#include "dpm/coupling/gridWeights.hpp"

namespace Foam
{

template<int D>
faceMap<D>::faceMap(const fvMesh& mesh, const dpm::FluidGrid<D>& grid, double cellVolume)
:
    mesh_(mesh), grid_(grid)
{
    for (int d = 0; d < D; ++d)
    {
        if (grid_.periodic[d] || grid_.n[d] < 2)
        {
            couplingFatal("faceMomentum needs at least two cells and no cyclic patches in every solved direction"
                          " (direction " + std::to_string(d) + "); use the cell form (faceMomentum no)");
        }
        const auto m = dpm::internalFaceCounts(grid_, d);
        std::size_t count = 1;
        for (int e = 0; e < D; ++e) count *= m[e];
        label_[d].assign(count, -1);
        sign_[d].assign(count, 0.0);
        volume_[d].assign(count, cellVolume);
        for (std::size_t k = 0; k < count; ++k)
        {
            std::size_t rest = k;
            for (int e = 0; e < d; ++e) rest /= m[e];
            const long along = static_cast<long>(rest % m[d]);
            if (along == 0) volume_[d][k] += 0.5*cellVolume;
            if (along == m[d] - 1) volume_[d][k] += 0.5*cellVolume;
        }
    }
    const vectorField& Sf = mesh_.Sf().primitiveField();
    const vectorField& Cf = mesh_.Cf().primitiveField();
    for (Foam::label f = 0; f < mesh_.nInternalFaces(); ++f)
    {
        int d = 0;
        for (int e = 1; e < D; ++e) if (mag(Sf[f][e]) > mag(Sf[f][d])) d = e;
        const std::size_t index = nearest(Cf[f], d);
        label_[d][index] = f;
        sign_[d][index] = Sf[f][d] > 0 ? 1.0 : -1.0;
    }
    for (int d = 0; d < D; ++d)
        for (const Foam::label f : label_[d])
            if (f < 0) couplingFatal("faceMomentum: the mesh's internal faces do not match its uniform grid");
}


template<int D>
std::size_t faceMap<D>::nearest(const vector& x, int d) const
{
    const auto m = dpm::internalFaceCounts(grid_, d);
    std::size_t index = 0, stride = 1;
    for (int e = 0; e < D; ++e)
    {
        const double s = (x[e] - grid_.lo[e])/grid_.h[e];
        const long i = e == d ? std::lround(s) - 1 : static_cast<long>(std::floor(s));
        index += static_cast<std::size_t>(std::clamp<long>(i, 0, m[e] - 1))*stride;
        stride *= m[e];
    }
    return index;
}


template<int D>
void faceMap<D>::values(const surfaceScalarField& field, bool oriented, bool perArea,
                        std::array<std::vector<double>, D>& values) const
{
    const scalarField& magSf = mesh_.magSf().primitiveField();
    for (int d = 0; d < D; ++d)
    {
        values[d].resize(label_[d].size());
        for (std::size_t k = 0; k < label_[d].size(); ++k)
        {
            const Foam::label f = label_[d][k];
            const double sign = oriented ? sign_[d][k] : 1.0;
            values[d][k] = field[f]*(perArea ? sign/magSf[f] : sign);
        }
    }
}


template class faceMap<2>;
template class faceMap<3>;

} // End namespace Foam
