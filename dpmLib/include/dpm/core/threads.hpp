// The threads of the parallel parts (OpenMP) and how they wait between them.
#pragma once
#include <string>

namespace dpm {

//- The threads the re-prediction will use: nThreads (> 0), or OpenMP's default (OMP_NUM_THREADS or all cores).
int effectiveThreads(int nThreads);

//- nThreads when a case does not set it: 0 (OpenMP's default) where OMP_NUM_THREADS is set, else 1.
//  On the 2-core machine both models ran slower on two threads than on one (the bubbling bed's
//  developed window: hardSphere 106 against 98 wall s per simulated second, softSphere 13.0 against
//  6.5 s for 0.02 s; docs/user/running.md), so more threads are asked for, never assumed.
int defaultThreads();

//- What a run's log says of its threads: the count and where it came from, e.g. "2 (nThreads 2 in the
//  case)", "2 (OMP_NUM_THREADS=2)", "1 (the default without OMP_NUM_THREADS; ...)".
std::string threadsOrigin(int nThreads, bool fromCase);

//- With more than one thread and OpenMP's idle threads spinning (OMP_WAIT_POLICY not passive), a warning
//  naming the setting: an idle spinning thread burns its core between the parallel parts of each step,
//  which on a shared machine slows everything else (measured on the bubbling bed, 2 threads beside two
//  other runs: 6.7-6.9 CPU s for 4.9-5.1 wall s against 3.5-3.6 CPU s for 3.6-3.7 wall s passive).
//  "" otherwise.
std::string idleThreadWarning(int nThreads);

} // namespace dpm
