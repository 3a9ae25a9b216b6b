// SIGTERM and SIGINT as a request to stop after the current step; a second one ends the process at once.
#ifndef stopSignal_H
#define stopSignal_H

namespace Foam
{
namespace stopSignal
{

//- Installs the handlers (after argList, replacing OpenFOAM's SIGINT handler). The first
//  SIGTERM or SIGINT only sets a flag that the time loop reads after each step; a second
//  one restores the default action and raises it (the process ends at once).
void install();

//- The signal received (SIGTERM or SIGINT), 0 when none.
int received();

//- "SIGTERM", "SIGINT" or the number.
const char* name(int signal);

} // End namespace stopSignal
} // End namespace Foam

#endif
