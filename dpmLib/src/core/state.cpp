// Restart state: the checked one-value read shared by every state source; states in memory.
#include "dpm/core/state.hpp"
#include "dpm/core/error.hpp"

namespace dpm {

double StateSource::scalar(const std::string& name) const
{
    const std::vector<double> v = get(name);
    if (v.size() != 1) throw Error("state file " + path() + ": " + name + " is not a single value");
    return v[0];
}

std::vector<double> MemoryState::get(const std::string& name) const
{
    const auto it = reals_.find(name);
    if (it != reals_.end()) return it->second;
    const auto n = ints_.find(name);        // converted, as an HDF5 file's read converts
    if (n == ints_.end()) throw Error("state " + where_ + " has no entry " + name);
    return std::vector<double>(n->second.begin(), n->second.end());
}

std::vector<std::int64_t> MemoryState::ints(const std::string& name) const
{
    const auto it = ints_.find(name);
    if (it != ints_.end()) return it->second;
    const auto x = reals_.find(name);
    if (x == reals_.end()) throw Error("state " + where_ + " has no entry " + name);
    std::vector<std::int64_t> v;
    for (double d : x->second) v.push_back(static_cast<std::int64_t>(d));
    return v;
}

} // namespace dpm
