// Void-fraction probes: cell lookup, time series, histograms.
#include "dpm/diagnostics/probes.hpp"
#include "dpm/core/error.hpp"
#include "dpm/io/timeSeries.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dpm {

template<int D>
VoidFractionProbes<D>::VoidFractionProbes(const FluidGrid<D>& grid, const std::vector<std::array<double, 3>>& points,
                                          int bins, const std::string& dir)
:
    bins_(bins), dir_(dir)
{
    if (bins < 2) throw Error("diagnostics: histogramBins must be at least 2");
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = points[k][d];
        const int c = grid.cellOf(x);
        if (c < 0)
        {
            throw Error("diagnostics: probe " + std::to_string(k) + " at (" + std::to_string(points[k][0]) + " "
                        + std::to_string(points[k][1]) + " " + std::to_string(points[k][2])
                        + ") is outside the mesh");
        }
        cells_.push_back(c);
    }
    counts_.assign(cells_.size()*bins_, 0.0);
    sum_.assign(cells_.size(), 0.0);
    sum2_.assign(cells_.size(), 0.0);
}

template<int D>
void VoidFractionProbes<D>::open(double restartTime)
{
    if (cells_.empty()) return;
    std::vector<std::string> columns{"time"};
    for (std::size_t k = 0; k < cells_.size(); ++k) columns.push_back("probe" + std::to_string(k));
    file_ = openTimeSeries(dir_ + "/voidFractionProbes.dat", columns, restartTime);
}

template<int D>
void VoidFractionProbes<D>::sample(double time, const std::vector<double>& voidFraction)
{
    if (cells_.empty()) return;
    std::vector<double> row{time};
    for (std::size_t k = 0; k < cells_.size(); ++k)
    {
        const double e = voidFraction[cells_[k]];
        row.push_back(e);
        const int b = std::clamp(static_cast<int>(e*bins_), 0, bins_ - 1);
        counts_[k*bins_ + b] += 1;
        sum_[k] += e;
        sum2_[k] += e*e;
    }
    samples_ += 1;
    writeTimeSeriesRow(file_, row);
}

template<int D>
void VoidFractionProbes<D>::finish(Summary& s) const
{
    if (cells_.empty() || samples_ == 0) return;
    std::ostringstream os;
    os << "# voidFraction";
    for (std::size_t k = 0; k < cells_.size(); ++k) os << " probe" << k;
    os << '\n' << std::setprecision(10);
    for (int b = 0; b < bins_; ++b)
    {
        os << (b + 0.5)/bins_;
        for (std::size_t k = 0; k < cells_.size(); ++k) os << ' ' << counts_[k*bins_ + b]*bins_/samples_;
        os << '\n';
    }
    writeFileAtomically(dir_ + "/voidFractionHistograms.dat", os.str());
    for (std::size_t k = 0; k < cells_.size(); ++k)
    {
        const double mean = sum_[k]/samples_;
        s.add("probe" + std::to_string(k) + "MeanVoidFraction", mean);
        s.add("probe" + std::to_string(k) + "StdVoidFraction", std::sqrt(std::max(0.0, sum2_[k]/samples_ - mean*mean)));
    }
}

template<int D>
void VoidFractionProbes<D>::save(StateSink& w) const
{
    if (cells_.empty()) return;
    w.put("probes.counts", counts_);
    w.put("probes.sum", sum_);
    w.put("probes.sum2", sum2_);
    w.put("probes.samples", samples_);
}

template<int D>
void VoidFractionProbes<D>::restore(const StateSource& r)
{
    if (cells_.empty()) return;
    counts_ = r.get("probes.counts");
    sum_ = r.get("probes.sum");
    sum2_ = r.get("probes.sum2");
    samples_ = r.scalar("probes.samples");
    if (counts_.size() != cells_.size()*bins_ || sum_.size() != cells_.size())
        throw Error("state file " + r.path() + ": saved with other probes");
}

template class VoidFractionProbes<2>;
template class VoidFractionProbes<3>;

} // namespace dpm
