# dpmLib: plain C++17 hard-sphere particle library (no OpenFOAM inside).
add_library(dpm STATIC
    src/cellAverages.cpp
    src/collision.cpp
    src/drag/beetstra.cpp
    src/drag/diFelice.cpp
    src/drag/dragCommon.cpp
    src/drag/dragLaw.cpp
    src/drag/ergunWenYu.cpp
    src/drag/happel.cpp
    src/drag/kochHill.cpp
    src/drag/modifiedHappel.cpp
    src/drag/wenYu.cpp
    src/diagnostics.cpp
    src/energyBudget.cpp
    src/eventEngine.cpp
    src/eventQueue.cpp
    src/externalForce.cpp
    src/fluidization.cpp
    src/flowStructure.cpp
    src/fluidGrid.cpp
    src/gridWeights.cpp
    src/initialParticles.cpp
    src/momentumBudget.cpp
    src/neighbourList.cpp
    src/particleOutput.cpp
    src/particleRun.cpp
    src/particles.cpp
    src/probes.cpp
    src/simulation.cpp
    src/stateFile.cpp
    src/summary.cpp
    src/timeSeries.cpp
    src/tracers.cpp
    src/voidFraction.cpp
)
target_include_directories(dpm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dpm PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# HDF5 (serial, C API) for the particle output; FindHDF5's C component needs C enabled.
# Public so that tests can read the files back with the same library.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
target_include_directories(dpm SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(dpm PUBLIC ${HDF5_C_LIBRARIES})
# No fused multiply-add contraction: the same pair prediction must round the same way
# wherever the compiler inlines it (trajectories must not depend on list sizes).
target_compile_options(dpm PRIVATE -Wall -Wextra -ffp-contract=off)
