// What particleModel auto chose: the summary's keys and the log's line.
#pragma once
#include "dpm/io/summary.hpp"
#include "dpm/models/modelChoice.hpp"

#include <string>

namespace dpm {

//- autoScene, autoWhy, autoChoice, autoAccuracy, autoRequiredAccuracy, autoMeasuredCost,
//  autoMeasured (0: no measured choice met the accuracy, the exact model ran); nothing without auto.
void addChoiceSummary(Summary& s, const ModelChoice* c);
//- One line for the log: the choice, the scene and the indicators, the measured cost and error.
std::string describeChoice(const ModelChoice& c);

} // namespace dpm
