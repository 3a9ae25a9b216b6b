// foamRun's time loop over a solver module, shared by foamRun and the applications that wrap one module.
#ifndef runModule_H
#define runModule_H

#include "argList.H"
#include "word.H"

namespace Foam
{

//- The `solver` entry of the case's system/controlDict (OpenFOAM.org's foamRun
//  convention); a fatal error naming the valid modules when it is missing.
word solverModuleName(const argList& args);

//- Run the case of args with the named module: Time (never from an incomplete
//  restart point), the module, its time loop (solverModule.H), a signal's stop.
//  Returns the exit status; a signal exits with 128 + its number.
int runModule(const argList& args, const word& moduleName);

} // End namespace Foam

#endif
