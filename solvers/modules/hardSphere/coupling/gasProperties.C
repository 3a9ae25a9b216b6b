// Reading constant/gasProperties: viscosity, molar mass, temperature, operating pressure, density model.
#include "gasProperties.H"
#include "IOdictionary.H"
#include "dpmDictionary.H"

#include "dpm/closures/fluidization.hpp"

Foam::gasProperties Foam::gasProperties::read(const Time& runTime)
{
    IOdictionary dict
    (
        IOobject("gasProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    dpmDictionary::checkKeywords
    (
        dict, {"viscosity", "molarMass", "temperature", "operatingPressure", "densityModel"}
    );
    const word model = dict.getOrDefault<word>("densityModel", "constant");
    if (model != "constant" && model != "idealGas")
    {
        FatalIOErrorInFunction(dict)
            << "densityModel " << model << " in " << dict.name() << " must be constant (rho = p0 M/(R T)"
            << " at the operating pressure, eq. 2.43) or idealGas (rho = (p0 + p) M/(R T) per cell)"
            << exit(FatalIOError);
    }
    gasProperties g;
    g.idealGas = model == "idealGas";
    g.viscosity = dict.getOrDefault<scalar>("viscosity", g.viscosity);
    g.molarMass = dict.getOrDefault<scalar>("molarMass", g.molarMass);
    g.temperature = dict.getOrDefault<scalar>("temperature", g.temperature);
    g.operatingPressure = dict.getOrDefault<scalar>("operatingPressure", g.operatingPressure);
    if (!(g.viscosity > 0 && g.molarMass > 0 && g.temperature > 0 && g.operatingPressure > 0))
    {
        FatalIOErrorInFunction(dict)
            << "viscosity, molarMass, temperature and operatingPressure in " << dict.name()
            << " must be > 0" << exit(FatalIOError);
    }
    g.density = dpm::idealGasDensity(g.operatingPressure, g.molarMass, g.temperature);
    return g;
}
