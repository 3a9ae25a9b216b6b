# hardSphereFoam: dpmLib (hard-sphere particle library), its unit tests and benchmarks.
cmake_minimum_required(VERSION 3.18)
project(hardSphereFoam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Tuning for the build machine's CPU (about 13% more collisions per second measured on
# one machine): off by default, so that binaries and measured figures are not tied to a CPU.
option(DPM_NATIVE_ARCH "Compile dpmLib for this machine's CPU (-march=native)" OFF)
if(DPM_NATIVE_ARCH)
    add_compile_options(-march=native)
endif()
# Address and undefined-behaviour sanitizers (the Debug build of ./Alltest's sanitize label).
option(DPM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DPM_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()
# Where the shared libraries go: Allwmake points it at platforms/lib, where the
# OpenFOAM applications find them at run time.
set(DPM_LIBRARY_DIR ${CMAKE_BINARY_DIR}/lib CACHE PATH "Output folder of libdpm and libdpmEngine")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

add_subdirectory(dpmLib)

option(DPM_BUILD_TESTS "Build the unit tests and benchmarks" ON)
if(DPM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
    add_subdirectory(bench)
endif()
