// Restart state: the checked one-value read shared by every state source.
#include "dpm/core/state.hpp"
#include "dpm/core/error.hpp"

namespace dpm {

double StateSource::scalar(const std::string& name) const
{
    const std::vector<double> v = get(name);
    if (v.size() != 1) throw Error("state file " + path() + ": " + name + " is not a single value");
    return v[0];
}

} // namespace dpm
