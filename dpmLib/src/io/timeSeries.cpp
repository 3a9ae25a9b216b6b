// Time-series files: header, rows, and truncation to the restart time.
#include "dpm/io/timeSeries.hpp"
#include "dpm/core/error.hpp"

#include <iomanip>
#include <sstream>

namespace dpm {

std::ofstream openTimeSeries(const std::string& path, const std::vector<std::string>& columns,
                             double restartTime)
{
    std::string kept;
    if (restartTime >= 0)
    {
        std::ifstream in(path);
        std::string line;
        while (std::getline(in, line))
        {
            double t = 0;
            std::istringstream is(line);
            const bool header = line.empty() || line[0] == '#';
            if (header || ((is >> t) && t <= restartTime*(1 + 1e-12) + 1e-300)) kept += line + '\n';
        }
    }
    std::ofstream os(path, std::ios::trunc);
    if (!os) throw Error("cannot write " + path);
    if (kept.empty())
    {
        os << '#';
        for (const auto& c : columns) os << ' ' << c;
        os << '\n';
    }
    else
    {
        os << kept;
    }
    os << std::setprecision(15);
    return os;
}

void writeTimeSeriesRow(std::ofstream& os, const std::vector<double>& values)
{
    for (std::size_t k = 0; k < values.size(); ++k) os << (k ? " " : "") << values[k];
    os << '\n';
    os.flush();
}

} // namespace dpm
