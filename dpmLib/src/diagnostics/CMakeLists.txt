# diagnostics: energy and momentum budgets, flow structure, probes, tracers, particle fluxes, their series.
target_sources(dpm PRIVATE diagnostics.cpp energyBudget.cpp flowStructure.cpp fluxSummary.cpp choiceSummary.cpp momentumBudget.cpp probes.cpp tableA1.cpp tracers.cpp)
