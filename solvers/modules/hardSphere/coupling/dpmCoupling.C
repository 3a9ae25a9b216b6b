// Making the coupling: gas properties, dpmProperties, the dimension, the restart file, then dpmCouplingOf<D>.
#include "dpmCoupling.H"
#include "dpmCouplingOf.H"
#include "couplingError.H"
#include "IOdictionary.H"
#include "OSspecific.H"

std::unique_ptr<Foam::dpmCoupling> Foam::dpmCoupling::New
(
    const fvMesh& mesh, const uniformDimensionedVectorField& g, bool faceMomentum
)
{
    const gasProperties gas = gasProperties::read(mesh.time());
    if (gas.idealGas && !faceMomentum)
    {
        couplingFatal("densityModel idealGas (constant/gasProperties) needs the face-momentum form:"
                      " faceMomentum yes in the PIMPLE dictionary of system/fvSolution");
    }
    mkDir(mesh.time().globalPath()/"postProcessing");
    IOdictionary props
    (
        IOobject("dpmProperties", mesh.time().constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    const label dimension = props.get<label>("dimension");
    if (dimension == 2) return std::make_unique<dpmCouplingOf<2>>(mesh, props, g.value(), gas, faceMomentum);
    if (dimension != 3)
    {
        FatalIOErrorInFunction(props) << "dimension must be 2 or 3" << exit(FatalIOError);
    }
    return std::make_unique<dpmCouplingOf<3>>(mesh, props, g.value(), gas, faceMomentum);
}
