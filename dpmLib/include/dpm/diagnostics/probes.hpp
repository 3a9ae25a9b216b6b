// Void-fraction probes: the gas void fraction of the cells at fixed points over time, and
// its histogram (thesis Figs. 3.7, 3.20).
#pragma once
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/state.hpp"
#include "dpm/io/summary.hpp"
#include "dpm/io/timeSeries.hpp"

#include <array>
#include <fstream>
#include <string>
#include <vector>

namespace dpm {

template<int D>
class VoidFractionProbes
{
public:
    //- Throws dpm::Error for a probe outside the grid or fewer than two bins; opens nothing.
    VoidFractionProbes(const FluidGrid<D>& grid, const std::vector<std::array<double, 3>>& points,
                       int bins, const std::string& dir);
    //- Opens voidFractionProbes.dat (a restart keeps its rows up to restartTime).
    void open(double restartTime);
    void sample(double time, const std::vector<double>& voidFraction);
    //- voidFractionHistograms.dat (probability density per probe over [0, 1]) and the
    //  probes' mean and standard deviation in the summary.
    void finish(Summary& s) const;
    void save(StateSink& w) const;
    void restore(const StateSource& r);

private:
    std::vector<int> cells_;
    int bins_;
    std::string dir_;
    TimeSeriesFile file_;
    std::vector<double> counts_, sum_, sum2_;     // counts_[probe*bins + bin]
    double samples_ = 0;
};

} // namespace dpm
