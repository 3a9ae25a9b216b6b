// One progress line for hardSphereFoam and dpmRun: simulated time, the recent cost, the time left.
#ifndef progressMeter_H
#define progressMeter_H

#include <deque>
#include <string>

namespace Foam
{

//- Prints, at most every `interval` wall seconds and always at the end,
//    Progress: t = 1.2345 s of 2.5 (49.4%), 192 wall s per simulated s (last 60 s),
//    left ~ 4 min 03 s, 3.21e+05 collisions per wall s
//  The cost per simulated second and the collision rate are measured over the last
//  `window` wall seconds (the
//  cost of a bubbling bed changes 100-fold from its start-up to bubbling: the mean since
//  the start would mislead); the time left is that cost times the simulated time left.
//  Numbers are printed with fixed digits, whatever the log's precision.
class progressMeter
{
public:
    progressMeter(double startTime, double endTime, double interval, double window = 60);

    //- After a step: the particle time, the wall time since the start, the collisions
    //  so far (a restart's count may start anywhere); `last` forces a line.
    void step(double t, double wall, double collisions, bool last = false);

    //- A new end time (a controlDict modified during the run).
    void setEndTime(double endTime) { endTime_ = endTime; }

    //- The line step prints, for the samples so far.
    std::string line() const;

    //- Wall seconds per simulated second over the window (the whole run until one
    //  window has passed); 0 before any simulated time has passed.
    double recentCost() const;

    //- "4 min 03 s", "2 h 05 min", "12.3 s".
    static std::string duration(double seconds);

private:
    const double startTime_;
    double endTime_;
    const double interval_, window_;
    double lastLine_ = 0;
    struct sample { double wall, t, collisions; };
    std::deque<sample> samples_;        //- one a wall second over the window, and the last

};

} // End namespace Foam

#endif
