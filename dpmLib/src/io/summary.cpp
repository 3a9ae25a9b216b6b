// JSON formatting and atomic writing of run summaries.
#include "dpm/io/summary.hpp"
#include "dpm/io/fileWrite.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dpm {

void Summary::add(const std::string& name, double value)
{
    std::ostringstream os;
    if (std::isfinite(value)) os << std::setprecision(17) << value;
    else os << "null";
    entries_.emplace_back(name, os.str());
}

void Summary::add(const std::string& name, long long value)
{
    entries_.emplace_back(name, std::to_string(value));
}

void Summary::add(const std::string& name, const std::string& value)
{
    std::string quoted = "\"";
    for (char c : value) quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    entries_.emplace_back(name, quoted + "\"");
}

std::string Summary::json() const
{
    std::ostringstream os;
    os << "{\n";
    for (std::size_t k = 0; k < entries_.size(); ++k)
        os << "  \"" << entries_[k].first << "\": " << entries_[k].second
           << (k + 1 < entries_.size() ? ",\n" : "\n");
    os << "}\n";
    return os.str();
}

void Summary::write(const std::string& path) const
{
    writeFileAtomically(path, json());
}

} // namespace dpm
