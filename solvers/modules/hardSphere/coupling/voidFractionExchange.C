// The void-fraction exchange: exact particle-cell overlaps, the 2-D transform, checks, fixed inflow rows.
#include "voidFractionExchange.H"
#include "couplingError.H"

namespace Foam
{

template<int D>
void voidFractionExchange<D>::compute()
{
    const auto& p = phase_.sim().particles();
    const auto& grid = phase_.grid();
    dpm::computeVoidFraction(grid, p.r, p.radius, vf_);
    if (D == 2 && phase_.coupling().virtualDepthVoidFraction)
    {
        dpm::particleVolumePerCell(vf_.weights, p.radius, grid.nCells(), volume_);
        for (int c = 0; c < grid.nCells(); ++c) vf_.eps[c] = 1.0 - volume_[c]/phase_.cellVolume();
    }
}


template<int D>
void voidFractionExchange<D>::write(volScalarField& alpha)
{
    const auto t0 = std::chrono::steady_clock::now();
    compute();
    const scalar minEps = phase_.coupling().minVoidFraction;
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, c)
    {
        a[c] = vf_.eps[c];
        if (a[c] < minEps)
        {
            couplingFatal
            (
                "void fraction " + std::to_string(a[c]) + " in cell " + std::to_string(c)
              + " is below minVoidFraction " + std::to_string(minEps)
              + ": the grid is too fine for the particles (cells must hold several particles)"
            );
        }
    }
    for (const inflowSettings& f : phase_.coupling().inflows)
    {
        if (f.fixedEps <= 0) continue;
        for (const label c : phase_.mesh().boundary()[f.patch].faceCells()) a[c] = f.fixedEps;
    }
    alpha.correctBoundaryConditions();
    phase_.addCouplingTime(couplingKernel::voidFraction, t0);
}


template class voidFractionExchange<2>;
template class voidFractionExchange<3>;

} // End namespace Foam
