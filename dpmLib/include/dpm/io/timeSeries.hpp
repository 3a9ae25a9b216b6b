// Time-series output files (.dat, one header line naming the columns) that survive restarts.
#pragma once
#include <fstream>
#include <string>
#include <vector>

namespace dpm {

//- Open `path` for rows of numbers whose first column is the time. A new run
//  (restartTime < 0) starts the file with `# c1 c2 ...`; a restart keeps the header and the
//  rows up to restartTime and appends after them. 15 significant digits.
std::ofstream openTimeSeries(const std::string& path, const std::vector<std::string>& columns,
                             double restartTime = -1);

//- Write one row (space-separated) and flush.
void writeTimeSeriesRow(std::ofstream& os, const std::vector<double>& values);

} // namespace dpm
