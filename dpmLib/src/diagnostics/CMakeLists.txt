# diagnostics: energy and momentum budgets, flow structure, probes, tracers, their series.
target_sources(dpm PRIVATE diagnostics.cpp energyBudget.cpp flowStructure.cpp momentumBudget.cpp probes.cpp tableA1.cpp tracers.cpp)
