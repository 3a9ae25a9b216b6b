// Running time averages of per-cell arrays.
#include "dpm/coupling/cellAverages.hpp"
#include "dpm/core/error.hpp"

namespace dpm {

void CellAverages::add(const std::string& name, const std::vector<double>& values)
{
    std::vector<double>& s = sums_[name];
    if (s.empty()) s.assign(values.size(), 0.0);
    if (s.size() != values.size()) throw Error("CellAverages: " + name + " changed its size");
    for (std::size_t c = 0; c < values.size(); ++c) s[c] += values[c];
}

std::vector<double> CellAverages::mean(const std::string& name) const
{
    const auto it = sums_.find(name);
    if (it == sums_.end()) throw Error("CellAverages: no average " + name);
    std::vector<double> m = it->second;
    if (samples_ > 0) for (double& x : m) x /= samples_;
    return m;
}

void CellAverages::save(StateSink& w, const std::string& prefix) const
{
    for (const auto& [name, s] : sums_) w.put(prefix + name, s);
    w.put(prefix + "samples", samples_);
}

void CellAverages::restore(const StateSource& r, const std::vector<std::string>& names, const std::string& prefix)
{
    sums_.clear();
    samples_ = r.scalar(prefix + "samples");
    for (const std::string& n : names)
        if (r.has(prefix + n)) sums_[n] = r.get(prefix + n);
}

} // namespace dpm
