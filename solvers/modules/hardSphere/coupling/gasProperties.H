// Gas properties of constant/gasProperties (isothermal ideal gas, eq. 2.43), read into a plain struct.
#ifndef gasProperties_H
#define gasProperties_H

#include "Time.H"

namespace Foam
{

struct gasProperties
{
    scalar viscosity = 1.8e-5, molarMass = 28.8e-3, temperature = 293, operatingPressure = 1e5;
    scalar density = 0;         //- at the operating pressure, p0 M/(R T)
    bool idealGas = false;      //- densityModel idealGas: rho = (p0 + p) M/(R T) per cell

    //- d rho/d p of the ideal gas, M/(R T) (0 for a constant density)
    scalar compressibility() const
    { return idealGas ? density/operatingPressure : 0.0; }

    //- Read and check constant/gasProperties.
    static gasProperties read(const Time& runTime);
};

} // End namespace Foam

#endif
