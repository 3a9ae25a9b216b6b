// Restart states of format version 0 (positional arrays) translated to the names of version 1.
#pragma once
#include "dpm/core/state.hpp"

#include <string>
#include <vector>

namespace dpm {

//- True for a state file written before entries were named one per value (version 0 with
//  the positional arrays sim.clock, sim.engine, ...: the builds up to commit 99c97f2).
bool hasPositionalEntries(const StateSource& old);

//- Puts every positional array of `old` (a version-0 file) into `out` under its version-1
//  names, and the entries version 0 did not have with the values its builds used (no
//  soft-sphere sub-steps, no stored elastic energy); Table A1's window, which version 0 did
//  not accumulate, starts again at the restart. `notes` gets one line per such choice.
void translateVersion0(const StateSource& old, MemoryState& out, std::vector<std::string>& notes);

} // namespace dpm
