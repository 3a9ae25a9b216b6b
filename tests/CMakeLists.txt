# Unit tests (GoogleTest) of dpmLib and case-level tests of the OpenFOAM applications.
find_package(GTest REQUIRED)
include(GoogleTest)

set(DPM_UNIT_TESTS
    collisionTest
    dynamicsTest
    eventQueueTest
    engineTest
    initialParticlesTest
    kineticTheoryTest
)
foreach(name ${DPM_UNIT_TESTS})
    add_executable(${name} unit/${name}.cpp)
    target_link_libraries(${name} PRIVATE dpm GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# Case-level tests of the OpenFOAM applications (built by Allwmake into platforms/bin).
set(CASE ${CMAKE_CURRENT_SOURCE_DIR}/cases/caseTest.sh)
set(DPM ${CMAKE_CURRENT_SOURCE_DIR}/../tutorials)
function(case_test name)
    add_test(NAME ${name} COMMAND ${CASE} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

set(GAS constant/dpmProperties)
# Elastic periodic gas: energy conserved, nothing dissipated.
case_test(dpmRun.granularGas granularGas dpmRun ok
    --check "s['nParticles'] > 1000 and s['collisions'] > 50000"
    --check "s['dissipatedEnergy'] == 0"
    --check "abs(s['kineticEnergyEnd']/s['kineticEnergyStart'] - 1) < 1e-10")
# Settling bed: comes to rest, potential energy falls, collisions per step bounded.
case_test(dpmRun.settlingBed settlingBed dpmRun ok
    --check "s['potentialEnergyEnd'] < s['potentialEnergyStart']"
    --check "s['granularTemperatureEnd'] < 1e-5"
    --check "s['maxCollisionsInStep'] < 200*s['nParticles']"
    --check "s['dissipatedEnergy'] > 0")

# Bad input: a clear error naming file and keyword, non-zero exit, earlier summary kept.
# (@SEMI@ stands for a semicolon, which CMake would split on.)
case_test(dpmRun.badRestitution granularGas dpmRun fail --keep-summary
    --edit "s/particleParticle { e 1@SEMI@/particleParticle { e 1.5@SEMI@/" ${GAS}
    --log "e = 1.5 .*outside its range \\[0, 1\\]" --log "dpmProperties")
case_test(dpmRun.negativeFriction granularGas dpmRun fail --keep-summary
    --edit "s/particleWall     { e 1@SEMI@ mu 0@SEMI@/particleWall     { e 1@SEMI@ mu -0.1@SEMI@/" ${GAS}
    --log "mu = -0.1 .*outside its range" --log "particleWall")
case_test(dpmRun.unknownKeyword granularGas dpmRun fail --keep-summary
    --edit "s/^dimension /restitution 0.9@SEMI@\\ndimension /" ${GAS}
    --log "Unknown keyword restitution" --log "Valid keywords")
case_test(dpmRun.zeroSkin granularGas dpmRun fail --keep-summary
    --edit "s/skin            0.3@SEMI@/skin 0@SEMI@/" ${GAS}
    --log "neighbour list too small")
case_test(dpmRun.unknownFillType granularGas dpmRun fail --keep-summary
    --edit "s/type                randomFill@SEMI@/type hexFill@SEMI@/" ${GAS}
    --log "hexFill" --log "randomFill")
case_test(dpmRun.overlappingParticles granularGas dpmRun fail --keep-summary
    --edit "s/type                randomFill@SEMI@/type list@SEMI@ positions ((0.01 0.01 0) (0.0105 0.01 0))@SEMI@/" ${GAS}
    --log "initial particles 0 and 1 overlap")
case_test(dpmRun.particleOutsideDomain settlingBed dpmRun fail --keep-summary
    --edit "s/type                randomFill@SEMI@/type list@SEMI@ positions ((0.01 0.01 0) (0.0202 0.01 0))@SEMI@/" ${GAS}
    --log "particle 1 lies outside the domain")
case_test(dpmRun.tooManyParticles settlingBed dpmRun fail --keep-summary
    --edit "s/nParticles          200@SEMI@/nParticles 2000@SEMI@/" ${GAS}
    --log "do not fit")
case_test(dpmRun.neighbourListCapacityTooSmall granularGas dpmRun fail --keep-summary
    --edit "s/skin            0.3@SEMI@/skin 0.3@SEMI@ size 2@SEMI@/" ${GAS}
    --log "neighbour list too small for the particles")
