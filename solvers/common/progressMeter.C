// The progress line: the cost per simulated second over the last wall minute and the time left at that cost.
#include "progressMeter.H"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "messageStream.H"

namespace Foam
{

progressMeter::progressMeter(double startTime, double endTime, double interval, double window)
:
    startTime_(startTime), endTime_(endTime), interval_(interval), window_(window)
{}


void progressMeter::step(double t, double wall, double collisions, bool last)
{
    if (samples_.empty()) samples_.push_back({0.0, startTime_, collisions});
    if (samples_.size() > 1 && samples_.back().wall - samples_[samples_.size() - 2].wall < 1) samples_.pop_back();
    samples_.push_back({wall, t, collisions});
    while (samples_.size() > 2 && wall - samples_[1].wall >= window_) samples_.pop_front();
    if (!last && wall - lastLine_ < interval_) return;
    lastLine_ = wall;
    Info<< line().c_str() << endl;
}


double progressMeter::recentCost() const
{
    if (samples_.size() < 2) return 0.0;
    const sample& a = samples_.front();
    const sample& b = samples_.back();
    return b.t > a.t ? (b.wall - a.wall)/(b.t - a.t) : 0.0;
}


std::string progressMeter::line() const
{
    const sample& a = samples_.front();
    const sample& b = samples_.back();
    const double span = endTime_ - startTime_, cost = recentCost(), dw = b.wall - a.wall;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "Progress: t = %.6g s of %.6g (%.1f%%), %.4g wall s per simulated s (last %.0f s), "
                  "left ~ %s, %.3g collisions per wall s",
                  b.t, endTime_, span > 0 ? 100*(b.t - startTime_)/span : 100.0, cost, dw,
                  cost > 0 ? duration(cost*std::max(endTime_ - b.t, 0.0)).c_str() : "?",
                  dw > 0 ? (b.collisions - a.collisions)/dw : 0.0);
    return buf;
}


std::string progressMeter::duration(double s)
{
    char buf[64];
    if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
    else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", int(s/60), int(std::fmod(s, 60)));
    else std::snprintf(buf, sizeof buf, "%d h %02d min", int(s/3600), int(std::fmod(s, 3600)/60));
    return buf;
}

} // End namespace Foam
