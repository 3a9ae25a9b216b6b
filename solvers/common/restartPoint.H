// Which time directory a run starts from: complete restart points only, endTime checked, field dimensions checked.
#ifndef restartPoint_H
#define restartPoint_H

#include "argList.H"
#include "GeometricField.H"
#include "Time.H"
#include "autoPtr.H"

namespace Foam
{
namespace restartPoint
{

//- The gas fields every write time holds and a restart reads.
const wordList& gasFields();

//- The gas fields the case's earliest time directory (0/) holds: what a new run starts from
//  (U and p for hardSphereFoam, none for dpmRun).
wordList startFields(const Time& runTime);

//- What the time directory `dir` lacks to be a restart point (gas fields,
//  uniform/dpmState.h5). Empty when it is complete, or when it is the start of a new
//  run: no uniform/time and no state file, as 0/, and every field of newRunFields (a kill
//  after the directory was made, before OpenFOAM wrote uniform/time, leaves fewer).
wordList missing(const fileName& dir, const wordList& newRunFields);

//- The run's Time, as createTime.H, but a time directory that a stopped or killed run
//  left incomplete is never started from: with startFrom latestTime the latest complete
//  one is taken, each skipped one named in a warning; otherwise a fatal error names what
//  the directory lacks and how to restart.
autoPtr<Time> createTime(const argList& args);

//- endTime before the start time is a fatal error; a run already at its endTime says
//  so and returns false (nothing to do: no output is touched).
bool anythingToDo(const Time& runTime);

//- A fatal IO error unless the field read from its file has dimensions `dims`.
template<class Field>
void checkDimensions(const Field& f, const dimensionSet& dims, const char* what)
{
    if (f.dimensions() != dims)
    {
        FatalErrorInFunction
            << f.objectPath() << ": dimensions " << f.dimensions() << " but " << f.name() << " is "
            << what << ", dimensions " << dims << exit(FatalError);
    }
}

//- A fatal error unless every component of the field, in its cells and on its patches,
//  lies in [-bound, bound] (e.g. 0/U of 1e30 m/s, far beyond what the solver can take).
template<class Field>
void checkComponents(const Field& f, scalar bound, const char* boundText, const char* unit)
{
    auto check = [&](const auto& values, const word& where)
    {
        forAll(values, i)
        {
            if (!(cmptMax(cmptMag(values[i])) <= bound))
            {
                FatalErrorInFunction
                    << f.objectPath() << ": " << f.name() << " = " << values[i] << ' ' << unit << " in "
                    << where << ' ' << i << ": each component must lie in [-" << boundText << ", "
                    << boundText << "] " << unit << exit(FatalError);
            }
        }
    };
    check(f.primitiveField(), "internalField, cell");
    forAll(f.boundaryField(), patchi)
    {
        check(f.boundaryField()[patchi], "boundaryField " + f.boundaryField()[patchi].patch().name() + ", face");
    }
}

} // End namespace restartPoint
} // End namespace Foam

#endif
