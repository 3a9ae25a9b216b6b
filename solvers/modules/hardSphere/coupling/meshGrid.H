// The uniform Cartesian grid of the mesh for dpmLib, checked cell by cell, and patch lookup by name.
#ifndef meshGrid_H
#define meshGrid_H

#include "fvMesh.H"

#include "dpm/coupling/fluidGrid.hpp"

namespace Foam
{

//- The mesh as dpmLib's uniform grid (cyclic patches make directions periodic); a fatal
//  error unless it is a uniform Cartesian blockMesh mesh of dimension D (2-D: one cell
//  thick with empty front and back normal to z).
template<int D>
dpm::FluidGrid<D> meshGrid(const fvMesh& mesh);

//- The patch named by dict's `key`; a fatal IO error listing the patches if there is none.
label patchIndex(const fvMesh& mesh, const dictionary& dict, const word& key);

} // End namespace Foam

#endif
