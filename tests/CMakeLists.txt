# Unit tests (GoogleTest) of dpmLib and case-level tests of the OpenFOAM applications.
find_package(GTest REQUIRED)
include(GoogleTest)

set(DPM_UNIT_TESTS
    collisionTest
    dynamicsTest
    eventQueueTest
    engineTest
)
foreach(name ${DPM_UNIT_TESTS})
    add_executable(${name} unit/${name}.cpp)
    target_link_libraries(${name} PRIVATE dpm GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
