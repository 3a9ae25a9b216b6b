# run: a particle-only run with its diagnostics and summary (dpmRun's handle).
target_sources(dpm PRIVATE particleRun.cpp)
