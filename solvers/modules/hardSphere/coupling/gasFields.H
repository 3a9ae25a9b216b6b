// The gas fields the coupling reads and writes each step, passed as one set (made in createFields.H).
#ifndef gasFields_H
#define gasFields_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

struct gasFields
{
    volVectorField& U;              //- interstitial gas velocity
    volScalarField& p;              //- pressure relative to the operating pressure
    surfaceScalarField& phi;        //- interstitial face flux
    volScalarField& alpha;          //- void fraction
    surfaceScalarField& alphaf;     //- face void fraction
    surfaceScalarField& alphaPhi;   //- superficial face flux, alphaf phi
    volScalarField& dragK;          //- cell form: sum Vp beta/(1 - eps) w / V
    volVectorField& dragKUp;        //- cell form: the same times the particle velocity
    surfaceScalarField& dragKf;     //- face form: the same on the face-normal velocities
    surfaceScalarField& dragKUpf;   //- face form: times the particle velocity's normal part
    const volScalarField& rhoGas;   //- the gas density (local with densityModel idealGas)
};

} // End namespace Foam

#endif
