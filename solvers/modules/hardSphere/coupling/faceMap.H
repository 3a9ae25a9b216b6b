// The mesh's internal faces in dpmLib's staggered-face order (dpm::faceStencil), with normals and volumes.
#ifndef faceMap_H
#define faceMap_H

#include "fvMesh.H"
#include "surfaceFields.H"

#include "dpm/coupling/fluidGrid.hpp"

#include <array>
#include <vector>

namespace Foam
{

//- Along the normal d, local face i lies at lo + (i + 1) h; across, at the cell centres.
template<int D>
class faceMap
{
public:
    //- A fatal error unless every solved direction has two cells or more and no cyclics.
    faceMap(const fvMesh& mesh, const dpm::FluidGrid<D>& grid, double cellVolume);

    //- Mesh face label and the sign of its normal along +d, of local face k normal to d.
    Foam::label faceLabel(int d, std::size_t k) const { return label_[d][k]; }
    double sign(int d, std::size_t k) const { return sign_[d][k]; }
    std::size_t size(int d) const { return label_[d].size(); }
    const std::vector<Foam::label>& labels(int d) const { return label_[d]; }
    //- Volume of a face's staggered control volume: a cell volume, and half more for the
    //  first and last internal face along the normal, whose volumes take in the half
    //  cells by the boundary (the stencils clamp to them).
    double volume(int d, std::size_t k) const { return volume_[d][k]; }

    //- Local index of the internal face normal to d nearest to x.
    std::size_t nearest(const vector& x, int d) const;

    //- values[d][k] = field on face k normal to d; an oriented field (a flux, a normal
    //  gradient) is turned to +d, and divided by |Sf| if perArea.
    void values(const surfaceScalarField& field, bool oriented, bool perArea,
                std::array<std::vector<double>, D>& values) const;

private:
    const fvMesh& mesh_;
    const dpm::FluidGrid<D>& grid_;
    std::array<std::vector<Foam::label>, D> label_;
    std::array<std::vector<double>, D> sign_, volume_;
};

} // End namespace Foam

#endif
