// The log's numbers at OpenFOAM's default 6 digits, whatever writePrecision says (Time gives the log its precision).
#ifndef logPrecision_H
#define logPrecision_H

#include "IOstreams.H"

namespace Foam
{

//- Time::readDict sets the precision of Info and the error streams to writePrecision (17
//  for an exact ASCII restart), so every log number would print 17 digits
//  ("ExecutionTime = 0.23999999999999999 s"). After the Time is made or re-read (a
//  modified controlDict), this puts the log back to OpenFOAM's default; fields are written
//  with writePrecision all the same (IOstream::defaultPrecision is left alone).
inline void restoreLogPrecision()
{
    constexpr unsigned logDigits = 6;
    Sout.precision(logDigits);
    Serr.precision(logDigits);
    FatalError().precision(logDigits);
    FatalIOError.error::operator()().precision(logDigits);
}

} // End namespace Foam

#endif
