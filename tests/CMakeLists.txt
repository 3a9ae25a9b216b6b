# Unit tests (GoogleTest) of dpmLib and case-level tests of the OpenFOAM applications.
find_package(GTest REQUIRED)
include(GoogleTest)

set(DPM_UNIT_TESTS
    collisionTest
    couplingKernelsTest
    dragTest
    dynamicsTest
    energyBudgetTest
    eventQueueTest
    engineTest
    flowStructureTest
    fluidizationTest
    initialParticlesTest
    kineticTheoryTest
    momentumBudgetTest
    particleOutputTest
    restartTest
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
    --check "s['dissipatedEnergy'] > 0"
    --check "s['energy_maxClosureError'] < 1e-9"
    --check "abs(s['energy_splittingError']) < 0.005 and s['energy_fDsp'] > 0"
    --check "s['froudeTheta'] < 1e-3")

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

# hardSphereFoam validation cases (tests/cases/<name>).
set(HSF blockMesh+hardSphereFoam)
set(PLOT ${CMAKE_CURRENT_SOURCE_DIR}/../bin/plotBed:.)
# A single 100 um sphere released in still air reaches the Schiller-Naumann terminal
# velocity (eq. 2.37) within 1%; the momentum exchange balances to round-off.
case_test(hardSphereFoam.terminalVelocity tests/cases/terminalVelocity ${HSF} ok
    --check "abs(s['meanSlipVelocityZ']/s['terminalVelocity'] - 1) < 0.01"
    --check "s['maxMomentumExchangeRelativeError'] < 1e-12")
# A frozen bed (periodic sideways) gives Ergun's pressure drop for its measured void
# fraction within 2% (plus the gas's own weight), at 1 bar and at 21 bar.
set(ERGUN "abs(s['pressureDropLast']/(0.02*(150*(1-s['meanVoidFraction'])**2/s['meanVoidFraction']**3*1.8e-5*0.5/0.949e-3**2 + 1.75*(1-s['meanVoidFraction'])/s['meanVoidFraction']**3*s['gasDensity']*0.25/0.949e-3) + s['gasDensity']*9.81*0.02*s['meanVoidFraction']) - 1) < 0.02")
case_test(hardSphereFoam.fixedBedErgun1bar tests/cases/fixedBed ${HSF} ok --check "${ERGUN}")
case_test(hardSphereFoam.fixedBedErgun21bar tests/cases/fixedBed ${HSF} ok
    --edit "s/operatingPressure 1e5/operatingPressure 21e5/" constant/gasProperties
    --check "s['gasDensity'] > 24" --check "${ERGUN}")
# Bad input to the coupled solver.
case_test(hardSphereFoam.unknownDragLaw tests/cases/fixedBed ${HSF} fail
    --edit "s/dragModel ErgunWenYu/dragModel stokesDrag/" constant/dpmProperties
    --log "Unknown drag law stokesDrag" --log "WenYu")
case_test(hardSphereFoam.nonUniformMesh tests/cases/fixedBed ${HSF} fail
    --edit "s/simpleGrading (1 1 1)/simpleGrading (1 1 2)/" system/blockMeshDict
    --log "uniform Cartesian")
case_test(hardSphereFoam.gridTooFine tests/cases/fixedBed ${HSF} fail
    --edit "s/(4 4 8)/(16 16 32)/" system/blockMeshDict
    --log "too fine for the particles")
case_test(hardSphereFoam.wrongDimension tests/cases/fixedBed ${HSF} fail
    --edit "s/^dimension 3/dimension 2/" constant/dpmProperties
    --log "a 2-D case needs a one-cell-thick")
# The bubbling bed's first 100 steps: the momentum the gas loses equals what the particles
# gain to round-off in every step; the bed starts lifting (pressure drop above zero); the
# particles' momentum budget (gravity, drag, -Vp grad p, walls) closes to round-off; the
# energy budget (eq. 2.62) closes; two particle snapshots and the pictures are written.
case_test(hardSphereFoam.bubblingBedFirstSteps bubblingBed ${HSF}+${PLOT} ok
    --edit "s/^endTime         10@SEMI@/endTime 0.01@SEMI@/" system/controlDict
    --edit "s/^writeInterval   0.05@SEMI@/writeInterval 0.005@SEMI@/" system/controlDict
    --check "s['maxMomentumExchangeRelativeError'] < 1e-12"
    --check "s['nParticles'] == 16000 and s['pressureDropLast'] > 0"
    --check "abs(s['uMf']/0.3010 - 1) < 0.01"
    --check "abs(s['forceBalanceResidual']) < 1e-12"
    --check "s['energy_maxClosureError'] < 1e-9 and s['energy_Edrag'] != 0 and s['energy_Ebuoy'] != 0"
    --check "s['particleSnapshots'] == 2 and s['granularTemperature'] > 0"
    --check "s['tracerSamples'] > 0 and -1 <= s['tracerPearsonAccelerationVoidFraction'] <= 1"
    --check "0 < s['probe0MeanVoidFraction'] < 1 and __import__('os').path.isfile('0.01/alphaMean')"
    --check "all(__import__('os').path.getsize('postProcessing/' + f + '.png') > 10000 for f in ('particles', 'voidFraction', 'pressureDrop', 'energyFractions', 'granularTemperature', 'voidFractionHistograms'))")
# densityModel idealGas: a frozen bed at 0.1 bar with a pressure drop of 2.5% of it; the
# gas expands on its way up: outflow/inflow = p_in/p_out (isothermal ideal gas, mass
# conserved; measured to 4e-7). The cell form refuses the local density.
case_test(hardSphereFoam.idealGasExpansion tests/cases/idealGasBed ${HSF} ok
    --check "abs((s['superficialOutflow_outlet']/s['superficialInflow_inlet'])/(s['inletPressureAbsolute']/s['outletPressureAbsolute']) - 1) < 1e-5"
    --check "s['pressureDropLast']/1e4 > 0.02 and s['densityModel'] == 'idealGas'")
case_test(hardSphereFoam.idealGasNeedsFaceMomentum bubblingBed ${HSF} fail
    --edit "s/    faceMomentum        yes@SEMI@/    faceMomentum        no@SEMI@/" system/fvSolution
    --edit "s/^densityModel .*/densityModel idealGas@SEMI@/" constant/gasProperties
    --log "densityModel idealGas .*needs the face-momentum form")
# A probe outside the mesh and a tracer id no particle has are refused before the run.
case_test(hardSphereFoam.probeOutsideMesh bubblingBed ${HSF} fail
    --edit "s/(0.05 0.05 0) (0.05 0.1 0)/(0.05 0.5 0) (0.05 0.1 0)/" constant/dpmProperties
    --log "probe 0 at .* is outside the mesh")
case_test(hardSphereFoam.unknownTracer bubblingBed ${HSF} fail
    --edit "s/tracers         (0 4000 8000 12000)/tracers (0 16000)/" constant/dpmProperties
    --log "tracer id 16000 is not a particle")
# An unknown diagnostic is refused before the run starts.
case_test(hardSphereFoam.unknownDiagnostic bubblingBed ${HSF} fail
    --edit "s/    energyBudget    yes@SEMI@/    energyBalance yes@SEMI@/" constant/dpmProperties
    --log "Unknown keyword energyBalance" --log "flowStructure")
# A nozzle patch next to the distributor gets its own superficial velocity (a jet).
case_test(hardSphereFoam.jetPatch tests/cases/jetColumn blockMesh+topoSet+createPatch:-overwrite+hardSphereFoam ok
    --check "abs(s['superficialInflow_jet']/(2*0.005**2) - 1) < 1e-9"
    --check "abs(s['superficialInflow_inlet']/(0.2*(0.01**2 - 0.005**2)) - 1) < 1e-9")
case_test(hardSphereFoam.unknownVoidFraction2D bubblingBed ${HSF} fail
    --edit "s/    voidFraction2D  virtualDepth@SEMI@/    voidFraction2D  areaOnly@SEMI@/" constant/dpmProperties
    --log "voidFraction2D areaOnly" --log "virtualDepth")
# The face-momentum form needs walls (no cyclic patches) in every direction: refused.
case_test(hardSphereFoam.faceMomentumRefusesCyclic tests/cases/fixedBed ${HSF} fail
    --edit "s/    momentumPredictor   yes@SEMI@/    momentumPredictor no@SEMI@ faceMomentum yes@SEMI@/" system/fvSolution
    --log "faceMomentum needs")
# The classic fluidization curve (u ramped 0.3 -> 1.8 u_mf through a settled 640-particle
# bed, face momentum, about 2 minutes): the fixed-bed branch follows Ergun for the bed's
# measured cells within 10%, the plateau is the buoyant weight per area within 5%, and the
# u_mf read off the curve is within 5% of the code's Ergun value (measured: 0.988, 1.017,
# +3.6%; tests/cases/minimumFluidization/fluidizationCurve.py prints them).
case_test(hardSphereFoam.minimumFluidizationCurve tests/cases/minimumFluidization
    ${HSF}+/usr/bin/python3:fluidizationCurve.py ok
    --check "s['uMfLayeredErgun'] > 0 and abs(s['forceBalanceResidual']) < 1e-12"
    --check "s['energy_maxClosureError'] < 0.005 and s['energy_Edrag'] > 0")
set_tests_properties(hardSphereFoam.minimumFluidizationCurve PROPERTIES LABELS "case;validation")
# bin/plotBed on a small synthetic case: five PNGs that show the bed; missing data named.
add_test(NAME plotBedScript COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot/testPlotBed.py)
set_tests_properties(plotBedScript PROPERTIES LABELS unit)
# Exact restart: 0 -> 0.004 s straight, and 0 -> 0.002 s then restarted to 0.004 s, end
# with byte-identical particle state, gas fields and energy-budget rows.
add_test(NAME hardSphereFoam.restartIdentity COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartIdentity.sh)
set_tests_properties(hardSphereFoam.restartIdentity PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# Documentation: every dictionary keyword the readers accept (solvers/, and the drag laws'
# coefficient lists in dpmLib/src/) is documented in docs/user/*.md; the self test proves
# that the check fails when a reader gains an undocumented keyword.
set(DOCS_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/docs)
add_test(NAME docs.keywords COMMAND /usr/bin/python3 ${DOCS_CHECK}/checkKeywordDocs.py
    ${CMAKE_CURRENT_SOURCE_DIR}/../solvers ${CMAKE_CURRENT_SOURCE_DIR}/../dpmLib/src
    ${CMAKE_CURRENT_SOURCE_DIR}/../docs/user)
add_test(NAME docs.keywordsSelfTest COMMAND /usr/bin/python3 ${DOCS_CHECK}/testCheckKeywordDocs.py)
set_tests_properties(docs.keywords docs.keywordsSelfTest PROPERTIES LABELS unit)
