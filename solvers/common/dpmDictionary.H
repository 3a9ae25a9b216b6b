/*---------------------------------------------------------------------------*\
Namespace
    Foam::dpmDictionary

Description
    Translates constant/dpmProperties (OpenFOAM dictionary syntax) into dpmLib's
    plain C++ settings. Unknown keywords and out-of-range values are fatal IO
    errors naming the file, the keyword and the allowed values or range.

SourceFiles
    dpmDictionary.C
\*---------------------------------------------------------------------------*/

#ifndef dpmDictionary_H
#define dpmDictionary_H

#include "dictionary.H"
#include "polyMesh.H"
#include "vector.H"
#include "wordList.H"

#include "dpm/diagnostics/diagnostics.hpp"
#include "dpm/core/settings.hpp"

#include <map>
#include <string>

namespace Foam
{
namespace dpmDictionary
{

//- Fatal error naming the keyword and line if a number in `file` lies beyond the range of a
//  double (e.g. 1e400): read as is, OpenFOAM's parser stops on a floating-point exception.
void checkNumberRange(const fileName& file);

//- Fatal error unless every component of the acceleration `name` (m/s^2, read from `file`)
//  lies in [-1e15, 1e15] (beyond, the kicks overflow).
void checkAcceleration(const vector& a, const word& name, const fileName& file);

//- The time step against the free-fall time over the smallest diameter, sqrt(d/|g|)
//  (g with externalAcceleration): the gravity kicks' splitting error grows with DT/sqrt(d/|g|)
//  (measured in docs/user/faults.md). Above `warn` a loud warning, above `refuse` fatal.
namespace timeStepBounds
{
    constexpr scalar warn = 0.1;
    constexpr scalar refuse = 1;
}
void checkTimeStep(const dpm::Settings& settings);

//- Fatal IO error if `dict` holds a keyword not in `allowed`.
void checkKeywords(const dictionary& dict, const wordList& allowed);
//- particleFlux: the drains and feeds on the faces of the box (fluxDictionary.C); the
//  ranges are checked by dpm::FluxRules when the simulation is made. With a mesh (hardSphereFoam)
//  a rule may name a patch instead of a face: the face of the box the patch lies on.
void readParticleFlux(const dictionary& dict, dpm::Settings& s, const polyMesh* mesh = nullptr);

//- Where the particles' box comes from: the domain entry (dpmRun), or the mesh
//  (hardSphereFoam, which refuses a domain entry: the caller sets the domain).
enum class DomainFrom { dictionary, mesh };

//- Particle settings from dpmProperties, gravity g and the time step deltaT.
//  `extraKeywords` are top-level entries the calling application reads itself.
dpm::Settings readSettings
(
    const dictionary& dpmProperties,
    const vector& g,
    scalar deltaT,
    const wordList& extraKeywords = wordList(),
    DomainFrom domainFrom = DomainFrom::dictionary,
    const polyMesh* mesh = nullptr
);

//- progressInterval in dpmProperties: wall seconds between progress lines (default 10).
scalar readProgressInterval(const dictionary& dpmProperties);

//- A dictionary of scalar coefficients (e.g. a drag law's <name>Coeffs) as a map.
std::map<std::string, double> readCoefficients(const dictionary& dict);

//- The optional diagnostics sub-dictionary: energyBudget, flowStructure,
//  particleOutput (switches, default off), sampleInterval (s, default 0: every step).
//  `extraSwitches` are further switches the application reads itself.
dpm::DiagnosticsSettings readDiagnostics
(
    const dictionary& dpmProperties,
    const wordList& extraSwitches = wordList()
);

//- The initialParticles sub-dictionary.
dpm::InitialFill readInitialFill(const dictionary& dpmProperties, const dpm::Settings& settings);

} // End namespace dpmDictionary
} // End namespace Foam

#endif
