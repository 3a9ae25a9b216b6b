// Time-series files: header, rows, and truncation to the restart time.
#include "dpm/io/timeSeries.hpp"
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dpm {

TimeSeriesFile openTimeSeries(const std::string& path, const std::vector<std::string>& columns,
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
    if (kept.empty())
    {
        kept = "#";
        for (const auto& c : columns) kept += " " + c;
        kept += '\n';
    }
    return TimeSeriesFile(path, kept);
}

void writeTimeSeriesRow(TimeSeriesFile& file, const std::vector<double>& values)
{
    std::ostringstream os;
    os << std::setprecision(15);
    for (std::size_t k = 0; k < values.size(); ++k) os << (k ? " " : "") << values[k];
    os << '\n';
    file.append(os.str());
}

} // namespace dpm
