// Setting the inflow patches' velocity from their superficial velocity and the void fraction next to them.
#include "inletVelocity.H"
#include "uniformDimensionedFields.H"

namespace Foam
{

inletVelocity::inletVelocity(const fvMesh& mesh, const couplingSettings& coupling, double uMf)
:
    mesh_(mesh), coupling_(coupling)
{
    for (const inflowSettings& f : coupling.inflows) scale_.push_back(f.uMfMultiple ? uMf : 1.0);
    // for 0/U's superficialInletVelocity with uMfMultiple: the u_mf the inflows scale with
    regIOobject::store
    (
        new uniformDimensionedScalarField
        (
            IOobject("uMf", mesh.time().constant(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            dimensionedScalar("uMf", dimVelocity, uMf)
        )
    );
}


double inletVelocity::superficial(double t) const
{
    return coupling_.inflows.empty() ? 0.0 : at(0, t);
}


void inletVelocity::set(const volScalarField& alpha, volVectorField& U) const
{
    for (std::size_t k = 0; k < coupling_.inflows.size(); ++k)
    {
        const inflowSettings& f = coupling_.inflows[k];
        if (f.fromBoundaryCondition)
        {
            // interstitialInletVelocity (U = inletVelocity/alpha) and superficialInletVelocity
            // (U = -n u_s(t)/eps) set U themselves: now, from this step's alpha, as the
            // patch given in dpmProperties is set
            U.boundaryFieldRef()[f.patch].updateCoeffs();
            continue;
        }
        fvPatchVectorField& Ub = U.boundaryFieldRef()[f.patch];
        const labelUList& cells = mesh_.boundary()[f.patch].faceCells();
        const vectorField n(mesh_.boundary()[f.patch].nf());
        forAll(Ub, i)
        {
            const scalar eps = f.fixedEps > 0 ? f.fixedEps : alpha[cells[i]];
            Ub[i] = -n[i]*at(k, mesh_.time().value())/eps;
        }
    }
}


void inletVelocity::addTo(dpm::Summary& s, const volVectorField& U, const std::vector<double>& eps) const
{
    for (const inflowSettings& f : coupling_.inflows)
    {
        const fvPatch& fp = mesh_.boundary()[f.patch];
        const vectorField& Ub = U.boundaryField()[f.patch];
        const labelUList& cells = fp.faceCells();
        double q = 0;
        forAll(Ub, i)
        {
            const scalar e = f.fixedEps > 0 ? f.fixedEps : eps[cells[i]];
            q -= e*(Ub[i] & fp.Sf()[i]);
        }
        s.add("superficialInflow_" + fp.name(), q);
    }
}

} // End namespace Foam
