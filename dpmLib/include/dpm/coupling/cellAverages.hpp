// Running time averages of per-cell quantities (for time-averaged fields).
#pragma once
#include "dpm/core/state.hpp"

#include <map>
#include <string>
#include <vector>

namespace dpm {

//- Sums of named per-cell arrays over samples; mean = sum / samples. All arrays are added
//  once per sample (call add for each, then endSample).
class CellAverages
{
public:
    void add(const std::string& name, const std::vector<double>& values);
    void endSample() { ++samples_; }
    double samples() const { return samples_; }
    //- The mean so far (zeros before the first sample); throws for an unknown name.
    std::vector<double> mean(const std::string& name) const;
    void save(StateSink& w, const std::string& prefix = "averages.") const;
    //- Restores the arrays the writer saved under `names`.
    void restore(const StateSource& r, const std::vector<std::string>& names,
                 const std::string& prefix = "averages.");

private:
    std::map<std::string, std::vector<double>> sums_;
    double samples_ = 0;
};

} // namespace dpm
