# coupling: the fluid grid, interpolation/spreading weights, void fraction, cell averages.
target_sources(dpmEngine PRIVATE cellAverages.cpp cellOverlap.cpp fluidGrid.cpp gridWeights.cpp voidFraction.cpp)
