// A fatal error of the coupling with dpmLib's message (dpm::Error texts name the setting to change).
#ifndef couplingError_H
#define couplingError_H

#include "error.H"

#include <cstdlib>
#include <string>

namespace Foam
{

[[noreturn]] inline void couplingFatal(const std::string& what)
{
    FatalErrorInFunction << what << exit(FatalError);
    std::abort();
}

} // End namespace Foam

#endif
