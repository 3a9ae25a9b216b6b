# io: HDF5 restart state files and particle snapshots (XDMF), summary.json, .dat time series.
target_sources(dpm PRIVATE fileWrite.cpp particleOutput.cpp stateFile.cpp stateVersion0.cpp summary.cpp timeSeries.cpp)
