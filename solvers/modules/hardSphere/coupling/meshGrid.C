// The mesh checked as a uniform Cartesian grid (dimension, cell centres, cell volumes, cyclic directions).
#include "meshGrid.H"
#include "couplingError.H"
#include "couplingSettings.H"
#include "cyclicPolyPatch.H"
#include "volFields.H"

#include "dpm/core/error.hpp"

namespace Foam
{

template<int D>
dpm::FluidGrid<D> meshGrid(const fvMesh& mesh)
{
    const std::string needs2D =
        ": a 2-D case needs a one-cell-thick mesh with empty front and back normal to z (system/blockMeshDict:"
        " 1 cell in z, frontAndBack of type empty), or set dimension 3 in constant/dpmProperties";
    if (mesh.nSolutionD() != D || (D == 2 && mesh.solutionD()[vector::Z] != -1))
    {
        couplingFatal
        (
            "the case is " + std::to_string(D) + "-D (dimension " + std::to_string(D) + " in constant/dpmProperties)"
            " but the mesh solves " + std::to_string(mesh.nSolutionD()) + " directions"
          + (D == 2 ? needs2D : std::string(": a 3-D case needs a mesh without empty patches"))
        );
    }
    const boundBox& bb = mesh.bounds();
    const cell& c0 = mesh.cells()[0];
    const boundBox cb(c0.points(mesh.faces(), mesh.points()), false);
    const long nz = std::lround(bb.span()[vector::Z]/cb.span()[vector::Z]);
    if (D == 2 && nz != 1)
    {
        // empty front and back leave z unsolved, but the cells still stack in z
        couplingFatal
        (
            "the mesh is 3-D (" + std::to_string(nz) + " cells across z, from system/blockMeshDict's blocks)"
            " but the case is 2-D (dimension 2 in constant/dpmProperties)" + needs2D
        );
    }
    std::array<double, D> lo{}, hi{};
    std::array<int, D> n{};
    for (int d = 0; d < D; ++d)
    {
        lo[d] = bb.min()[d];
        hi[d] = bb.max()[d];
        n[d] = std::max(1L, std::lround((hi[d] - lo[d])/cb.span()[d]));
    }
    // a cyclic patch pair normal to a direction makes it periodic for gas and particles
    std::array<bool, D> periodic{};
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(pp) || pp.empty()) continue;
        const vector nf = pp.faceAreas()[0]/mag(pp.faceAreas()[0]);
        for (int d = 0; d < D; ++d) if (mag(nf[d]) > couplingTolerances::cyclicNormal) periodic[d] = true;
    }
    const double depth = bb.span()[vector::Z];
    dpm::FluidGrid<D> grid(lo, hi, n, periodic, depth);
    try
    {
        grid.checkCellCentres(&mesh.C().primitiveField()[0][0], mesh.nCells(), 3);
        const scalarField& V = mesh.V();
        for (label i = 0; i < mesh.nCells(); ++i)
        {
            if (mag(V[i] - grid.cellVolume()) > couplingTolerances::cellVolume*grid.cellVolume())
            {
                throw dpm::Error("cell " + std::to_string(i) + " has another volume than cell 0");
            }
        }
    }
    catch (const dpm::Error& e)
    {
        couplingFatal(std::string(e.what()) + " (hardSphereFoam needs a uniform Cartesian blockMesh mesh)");
    }
    return grid;
}


label patchIndex(const fvMesh& mesh, const dictionary& dict, const word& key)
{
    const word name = dict.get<word>(key);
    const label id = mesh.boundaryMesh().findPatchID(name);
    if (id < 0)
    {
        FatalIOErrorInFunction(dict)
            << key << ' ' << name << " in " << dict.name() << " is not a patch of the mesh; patches: "
            << mesh.boundaryMesh().names() << exit(FatalIOError);
    }
    return id;
}


template dpm::FluidGrid<2> meshGrid<2>(const fvMesh&);
template dpm::FluidGrid<3> meshGrid<3>(const fvMesh&);

} // End namespace Foam
