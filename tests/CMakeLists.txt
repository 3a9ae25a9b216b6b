# Unit tests (GoogleTest) of dpmLib and case-level tests of the OpenFOAM applications.
find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests by folder, as dpmLib's: tests/unit/<folder>/<name>.cpp. The engine's folders
# link dpmEngine alone (no HDF5); the others link dpm.
set(DPM_UNIT_TESTS_ENGINE
    core/boxTest
    core/initialParticlesTest
    core/threadsTest
    engine/collisionTest
    engine/dynamicsTest
    engine/engineTest
    engine/tcModelTest
    engine/storageOrderTest
    engine/neighbourListTest
    engine/eventQueueTest
    engine/kineticTheoryTest
    coupling/overlapTest
    coupling/voidFractionTest
    coupling/gridWeightsTest
    drag/dragTest
    drag/dragValuesTest
    closures/fluidizationTest
)
set(DPM_UNIT_TESTS_FILES
    diagnostics/energyBudgetTest
    diagnostics/flowStructureTest
    diagnostics/momentumBudgetTest
    diagnostics/tableA1Test
    io/particleOutputTest
    io/restartTest
)
list(APPEND DPM_UNIT_TESTS_ENGINE models/modelChoiceTest models/particleModelTest models/softSphereTest models/hertzContactTest models/softSpherePackingTest)
list(APPEND DPM_UNIT_TESTS_FILES models/particleExchangeTest)
# Every unit test runs with floating-point traps on (unit/trappingMain.cpp).
add_library(trappingMain OBJECT unit/trappingMain.cpp)
target_link_libraries(trappingMain PRIVATE GTest::gtest)
function(dpm_unit_test path library)
    get_filename_component(name ${path} NAME)
    add_executable(${name} unit/${path}.cpp $<TARGET_OBJECTS:trappingMain>)
    target_link_libraries(${name} PRIVATE ${library} GTest::gtest)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()
foreach(path ${DPM_UNIT_TESTS_ENGINE})
    dpm_unit_test(${path} dpmEngine)
endforeach()
foreach(path ${DPM_UNIT_TESTS_FILES})
    dpm_unit_test(${path} dpm)
endforeach()
# The case tests need the OpenFOAM applications; a sanitizer build has only unit tests.
if(DPM_SANITIZE)
    return()
endif()
# The unit tests again in a Debug build with address and undefined-behaviour sanitizers
# (build-sanitize/, a few minutes); ./Alltest -LE sanitize leaves it out.
add_test(NAME sanitize.unitTests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/unitTestsSanitized.sh)
set_tests_properties(sanitize.unitTests PROPERTIES LABELS sanitize TIMEOUT 1800)

# Case-level tests of the OpenFOAM applications (built by Allwmake into platforms/bin).
# Each copies a case (tutorials/<name> or tests/cases/<name>), edits the copy with
# foamDictionary, runs the case's own Allrun and checks its logs and summary.json
# (tests/cases/caseTest.sh). The checks (tests/cases/caseCheck.py) take their expected
# values from the summary, from the case's dictionaries (d, rho_p, mu, g, foam(file, entry))
# and from analytic formulas; each tolerance says why it is what it is, with the value
# measured at the commit that set it.
set(CASE ${CMAKE_CURRENT_SOURCE_DIR}/cases/caseTest.sh)
function(case_test name)
    add_test(NAME ${name} COMMAND ${CASE} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

# Long checks (developed beds, soaks: minutes to an hour) run only with HSF_LONG=1
# (tests/cases/longTest.sh); otherwise ctest reports them as skipped.
set(LONG ${CMAKE_CURRENT_SOURCE_DIR}/cases/longTest.sh)
function(long_test name timeout)
    add_test(NAME ${name} COMMAND ${LONG} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS long SKIP_RETURN_CODE 77 TIMEOUT ${timeout}
                         ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

set(P constant/dpmProperties)
set(GASP constant/gasProperties)
# Elastic periodic gas (granularGas, 0.2 s).
case_test(dpmRun.granularGas granularGas ok
    # the fill rounds solidsFraction x area / disk area to the nearest particle (1592)
    --check "abs(s['nParticles'] - foam('${P}', 'initialParticles/solidsFraction')*L[0]*L[1]/(pi/4*d**2)) <= 0.5"
    # Enskog's collision frequency with Henderson's contact value at the fill's area fraction:
    # 3% as the unit test (Henderson's g is about 0.5% high at 0.5; the random fill's
    # structure relaxes over the first collisions); measured -1.5%
    --check "near(s['collisionFrequencyPerParticle'], enskog_frequency_2d(s['nParticles']/(L[0]*L[1]), d, s['nParticles']*pi/4*d**2/(L[0]*L[1]), s['granularTemperatureStart']), 0.03)"
    # e = 1, mu = 0: every collision is elastic and smooth, so nothing at all is dissipated;
    # periodic in x and y: no wall to hit
    --check "s['dissipatedEnergy'] == 0 and s['particleWallCollisions'] == 0"
    # each collision conserves the pair's energy to rounding; 1.1e5 collisions walk about
    # sqrt(1.1e5) x 1e-16 = 3e-14 (measured 3.5e-15); 1e-12 catches any systematic error
    --check "less(abs(s['kineticEnergyEnd']/s['kineticEnergyStart'] - 1), 1e-12)")
# A hopper (tests/cases/hopper, dpmRun, 0.3 s): beads fed at the top at 200 a second and drained at
# the floor. Mass conservation exactly: the initial particle plus those fed less those drained are
# those present. The feed's count: 200/s x 0.3 s = 60 less the carried fraction (one at most;
# measured 59). The hold-up: 200/s x the 58.5 ms from the feed to the drain (free fall from 4.75 cm at
# 0.5 m/s to 2 mm, t = (sqrt(v0^2 + 2 g dh) - v0)/g, plus half an exchange interval): 11.7; arrivals
# come one every 5 ms, so the instant count lies within 2 of it (measured 11). The energy budget
# with the fed and drained energies (eq. 6.8) closes to round-off (measured 7e-15).
case_test(dpmRun.hopper tests/cases/hopper ok
    --check "s['nParticles'] == 1 + s['particlesIn'] - s['particlesOut']"
    --check "between(58.5, s['particlesIn'], 60.5)"
    --check "between(11.7 - 2, s['nParticles'], 11.7 + 2)"
    --check "near(s['massIn'], s['particlesIn']*2500*4/3*pi*(0.5e-3)**3, 1e-12)"
    --check "less(s['energy_maxClosureError'], 1e-12)")
# The hopper with its feed recycling the floor's drain (recycle floor instead of massFlux) and 20 beads:
# the count stays 20, what arrives is what left (count and mass exactly), and each bead falls the 4.5 cm
# to the drain (free fall about 0.1 s from rest, 58 ms from the feed at 0.5 m/s) at least twice in 0.3 s
# (measured 88 out and in, 4.4 each). The budget closes to round-off (measured 5e-15).
case_test(dpmRun.hopperRecycle tests/cases/hopper ok
    --set constant/dpmProperties initialParticles/nParticles 20
    --remove constant/dpmProperties particleFlux/top/massFlux
    --set constant/dpmProperties particleFlux/top/recycle floor
    --check "s['nParticles'] == 20 and s['particlesIn'] == s['particlesOut']"
    --check "s['particlesOut'] >= 40"
    --check "s['massIn'] == s['massOut'] and s['particlesOwed'] == 0 and s['particlesOwedMost'] == 0"
    --check "less(s['energy_maxClosureError'], 1e-12)")
# A feed needs one of massFlux and recycle.
case_test(dpmRun.hopperRecycleAndMassFlux tests/cases/hopper fail
    --set constant/dpmProperties particleFlux/top/recycle floor
    --log "needs one of massFlux .* and recycle")
# A particle feed whose particles per exchange cannot fit in its zone is refused before the run.
case_test(dpmRun.hopperFluxTooLarge tests/cases/hopper fail
    --set constant/dpmProperties particleFlux/top/massFlux 1e5
    --log "particle feed top: .* do not fit in its zone" --log "raise zone")
# A particle feed on a face the box does not have, and a rule of an unknown type, are refused by name.
case_test(dpmRun.hopperUnknownFace tests/cases/hopper fail
    --set constant/dpmProperties particleFlux/top/face zMax
    --log "face zMax .* is not a face of the 2-D box" --log "xMin")
# minco gDT: the normal speed gravity gives in one step, |g| DT = 9.81e-4 m/s here (10 times the
# tutorial's 1e-4). The bed settles within the same packing bounds as dpmRun.settlingBed (measured mass
# centre 4.52 mm against 4.56 with 1e-4, 0.8% lower), keeps fluctuations below minco^2 (measured
# 0.06 minco^2) and needs fewer collisions to rest (measured 5.86e6 against 8.86e6 with 1e-4: the
# bound of 0.8 times the tutorial's count leaves the scatter of a changed trajectory).
case_test(dpmRun.settlingBedMincoGDT settlingBed ok
    --set constant/dpmProperties collision/minco gDT
    --log "minco gDT: 0.000981 m/s"
    --check "between(0.80, s['nParticles']*pi/4*d**2/(L[0]*2*s['bedMassCentre']), pi/(2*sqrt(3)))"
    --check "less(s['granularTemperatureEnd'], (9.81*1e-4)**2)"
    --check "less(s['collisions'], 0.8*8.86e6)")
# minco gDT without gravity, and a word that is not gDT, are refused naming what minco takes.
case_test(dpmRun.granularGasMincoGDTWithoutGravity granularGas fail
    --set constant/dpmProperties collision/minco gDT
    --log "minco gDT in .* needs gravity")
case_test(dpmRun.settlingBedMincoUnknownWord settlingBed fail
    --set constant/dpmProperties collision/minco fast
    --log "minco fast in .*: give a normal speed .* or gDT")
# Settling bed (settlingBed, 0.3 s): the beads come to rest.
case_test(dpmRun.settlingBed settlingBed ok
    # the settled bed's solids area fraction, its particles' area over width x twice the mass
    # centre height (eq. 3.8): at most hexagonal packing pi/(2 sqrt 3) = 0.907, at least
    # 0.80, below the random close packing of disks (0.82-0.84), as friction packs looser;
    # a bed still settling stands taller. Measured 0.841
    --check "between(0.80, s['nParticles']*pi/4*d**2/(L[0]*2*s['bedMassCentre']), pi/(2*sqrt(3)))"
    # at rest: impacts slower than minco are elastic, so the bed keeps fluctuations of
    # order minco^2 and no more (measured 1.5 minco^2 = 1.5e-8 (m/s)^2, from 0.01 at the start)
    --check "less(s['granularTemperatureEnd'], 10*foam('${P}', 'collision/minco')**2)"
    # inelastic collapse shows as collisions per step growing without bound; MINCO keeps the
    # resting bed near 35 collisions per particle per step (measured 34.7)
    --check "less(s['maxCollisionsInStep'], 100*s['nParticles'])"
    # a bed at rest has dissipated its kinetic energy and all the potential energy it lost;
    # within 1%, about twice the gravity kicks' splitting error below (measured +0.45%)
    --check "near(s['dissipatedEnergy'], s['kineticEnergyStart'] + s['potentialEnergyStart'] - s['potentialEnergyEnd'], 0.01)"
    # eq. 2.62 closes to rounding: at worst one rounding (1.1e-16) per collision,
    # 8.9e6 collisions = 1e-9 (measured 6.9e-14)
    --check "less(s['energy_maxClosureError'], 1e-9)"
    # the gravity kicks' splitting error, first order in DT = 1e-4 s: measured 0.0036
    --check "less(abs(s['energy_splittingError']), 0.005)"
    # eq. 3.7: Fr = theta/(g <h>), the summary's own values, to rounding
    --check "near(s['froudeTheta'], s['granularTemperature']/(g*s['bedMassCentre']), 1e-12)")

# The settling bed with particleModel softSphere (kn for a 1% overlap at 0.5 m/s): it packs
# as the hard-sphere bed does (the same bounds), comes to rest (measured 5.7e-9 (m/s)^2),
# keeps its largest overlap below twice the 1% target (measured 1.7%, the fill falls from
# up to 2 cm), and its energy budget closes to the integrator's error (measured 0.0065 of
# the budget's denominator at 20 sub-steps per contact; second order, see softSphereTest).
case_test(dpmRun.settlingBedSoftSphere settlingBed ok
    --set ${P} particleModel softSphere
    --set ${P} softSphereCoeffs {}
    --set ${P} softSphereCoeffs/impactVelocity 0.5
    --check "s['particleModel'] == 'softSphere' and s['model_subSteps'] > 0"
    --check "between(0.80, s['nParticles']*pi/4*d**2/(L[0]*2*s['bedMassCentre']), pi/(2*sqrt(3)))"
    --check "less(s['granularTemperatureEnd'], 1e-6)"
    --check "less(s['model_maxOverlapFraction'], 0.02)"
    --check "less(s['energy_maxClosureError'], 0.02)")

# particleModel auto (issue 13): the cheapest choice of studies/speedAccuracy/modelChoices.csv
# within the default accuracy (2%) on the nearest measured scene. An elastic granular gas
# (no gravity) is the enskogGas scene, where the exact model is both the cheapest and the most
# accurate row; the settling bed (particles falling in the box, T/(g h) < 1 with h their mass centre above the floor) is the settlingBed
# scene, whose cheapest row within 2% is the soft spheres at 4% overlap (1.0% lower bed, 5.7
# times cheaper): it packs within the exact model's bounds (dpmRun.settlingBed above).
case_test(dpmRun.granularGasAuto granularGas ok
    --set ${P} particleModel auto
    --log "particleModel auto: hardSphere, for the nearest measured scene enskogGas"
    --check "s['autoScene'] == 'enskogGas' and s['autoChoice'] == 'hardSphere' and s['particleModel'] == 'hardSphere'"
    --check "s['autoMeasured'] == 1 and s['autoAccuracy'] == 0.02")
case_test(dpmRun.settlingBedAuto settlingBed ok
    --set ${P} particleModel auto
    --log "particleModel auto: softSphere 4%, for the nearest measured scene settlingBed"
    --check "s['autoScene'] == 'settlingBed' and s['autoChoice'] == 'softSphere 4%' and s['particleModel'] == 'softSphere'"
    --check "less(s['autoRequiredAccuracy'], s['autoAccuracy'])"
    --check "between(0.80, s['nParticles']*pi/4*d**2/(L[0]*2*s['bedMassCentre']), pi/(2*sqrt(3)))")
# With an accuracy tighter than every cheaper row meets (the closest, MINCO 1e-3, is 0.016% off),
# the same bed runs the exact model.
case_test(dpmRun.settlingBedAutoTight settlingBed ok
    --set ${P} particleModel auto
    --set ${P} autoCoeffs {}
    --set ${P} autoCoeffs/accuracy 1e-4
    --check "s['autoChoice'] == 'hardSphere' and s['particleModel'] == 'hardSphere' and s['autoAccuracy'] == 1e-4")
# The bubbling bed (u = 3 u_mf) is the bubblingBed scene, whose cheapest row within 2% is the TC
# model with 1e-5 s (95 against 122 CPU s per simulated s, no measure beyond two standard errors of
# the exact model's long run): the first 100 steps with it, the momentum exchange exact.
case_test(hardSphereFoam.bubblingBedAuto bubblingBed ok --args 0.01
    --set ${P} coupling/statisticsStartTime 0
    --set system/controlDict functions/average/timeStart 0
    --set ${P} particleModel auto
    --log "particleModel auto: hardSphere tc 1e-5, for the nearest measured scene bubblingBed: a gas-fluidized bed .u/u_mf = 3"
    --check "s['autoScene'] == 'bubblingBed' and s['autoChoice'] == 'hardSphere tc 1e-5' and s['particleModel'] == 'hardSphere'"
    --check "s['tcElasticCollisions'] > 0"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)")

# Where the soft spheres fail (studies/speedAccuracy/stability.py): with 1 or 2 sub-steps per
# contact the settling bed's energy budget closed only to 187% and the bed never came to rest, a
# silent bad result, now refused at the start; a target overlap at the overlap limit would stop at
# the first fast impact, also refused at the start.
case_test(dpmRun.softSphereTooFewSubSteps settlingBed fail
    --set ${P} particleModel softSphere
    --set ${P} softSphereCoeffs {}
    --set ${P} softSphereCoeffs/stepsPerContact 2
    --log "stepsPerContact 2 is below 5: a contact resolved in fewer sub-steps gains or loses energy")
case_test(dpmRun.softSphereOverlapAtLimit settlingBed fail
    --set ${P} particleModel softSphere
    --set ${P} softSphereCoeffs {}
    --set ${P} softSphereCoeffs/maxOverlap 0.2
    --log "maxOverlap 0.2.* is not below overlapLimit 0.1")

# Bad input: a clear error naming file and keyword, non-zero exit, earlier summary kept.
case_test(dpmRun.badRestitution granularGas fail --keep-summary
    --set ${P} collision/particleParticle/e 1.5
    --log "e = 1.5 .*outside its range \\[0, 1\\]" --log "dpmProperties")
case_test(dpmRun.negativeFriction granularGas fail --keep-summary
    --set ${P} collision/particleWall/mu -0.1
    --log "mu = -0.1 .*outside its range" --log "particleWall")
case_test(dpmRun.unknownKeyword granularGas fail --keep-summary
    --set ${P} restitution 0.9
    --log "Unknown keyword restitution" --log "Valid keywords")
case_test(dpmRun.zeroSkin granularGas fail --keep-summary
    --set ${P} neighbourList/skin 0
    --log "neighbour list too small")
case_test(dpmRun.unknownFillType granularGas fail --keep-summary
    --set ${P} initialParticles/type hexFill
    --log "hexFill" --log "randomFill")
case_test(dpmRun.overlappingParticles granularGas fail --keep-summary
    --set ${P} initialParticles/type list
    --set ${P} initialParticles/positions "((0.01 0.01 0) (0.0105 0.01 0))"
    --log "initial particles 0 and 1 overlap")
case_test(dpmRun.particleOutsideDomain settlingBed fail --keep-summary
    --set ${P} initialParticles/type list
    --set ${P} initialParticles/positions "((0.01 0.01 0) (0.0202 0.01 0))"
    --log "particle 1 lies outside the domain")
# One particle with a granular temperature: refused by name (it was a floating-point trap)
case_test(dpmRun.singleParticleTemperature settlingBed fail
    --set constant/dpmProperties initialParticles/nParticles 1
    --log "granularTemperature .* needs at least two particles")
case_test(dpmRun.tooManyParticles settlingBed fail --keep-summary
    --set ${P} initialParticles/nParticles 2000
    --log "do not fit")
case_test(dpmRun.neighbourListCapacityTooSmall granularGas fail --keep-summary
    --set ${P} neighbourList/size 2
    --log "neighbour list too small for the particles")
case_test(dpmRun.negativeSortInterval granularGas fail --keep-summary
    --set ${P} neighbourList/sortInterval -1
    --log "sortInterval -1" --log "0: never")

# hardSphereFoam validation cases (tests/cases/<name>).
# The gas density of eq. 2.43 at the case's operating pressure, exactly (the same formula).
set(IDEAL_GAS "near(s['gasDensity'], ideal_gas_density(p0, M, T), 1e-12)")
# A single 100 um sphere released in still air (0.25 s).
case_test(hardSphereFoam.terminalVelocity tests/cases/terminalVelocity ok
    --check "${IDEAL_GAS}"
    # the code's terminal velocity is the Schiller-Naumann balance (eq. 2.37) solved here
    # independently: equal but for rounding (measured 2e-16)
    --check "near(s['terminalVelocity'], terminal_velocity(d, rho_p, s['gasDensity'], mu, g), 1e-9)"
    # the sphere's slip approaches it as exp(-t/tau), tau <= u_t/g = 25 ms: after 0.25 s
    # (10 tau, e^-10 = 5e-5) within 1e-3, the rest for the gas the sphere sets moving in its
    # cell (measured -2.5e-5)
    --check "near(s['meanSlipVelocityZ'], s['terminalVelocity'], 1e-3)"
    # gas loss and particle gain are the same force summed twice: rounding (measured 5e-16)
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)")
# A frozen bed (periodic sideways, cell form) against Ergun layer by layer
# (cases/fixedBed/layerErgun.py): each layer's Ergun for its cells in parallel, the half
# cells by inlet and outlet included, and the first layer's superficial velocity at its
# cell centres. Issue 9: the inlet half cell carried the gas's weight alone (0.0145 Pa
# against 2.29), the first layer's centres 0.40 m/s with 0.50 through them, which the mean
# void fraction's Ergun (the test before, 2%) hid behind the looser end layers. Tolerances
# (measured at the fix; 2.5 mm cells at 1 bar, 21 bar; 5 mm cells): the cell form
# interpolates rAU between layers of different void fraction (design/coupling.md), which
# costs the end layers most, the outlet's half cell too (its fixed-value treatment is
# OpenFOAM's, unchanged): half cells 25% (inlet 0.83, 0.81, 0.94; outlet 0.82, 0.80,
# 0.94), layers 6% (0.940-0.999), first layer's velocity 5% (+4.6%, +2.4% at 5 mm), whole
# bed 5% (0.970, 0.969 at 5 mm); the inlet half cell is now treated as the outlet's: their
# ratios within 3% (0.8%, 2.0%, 0.4%).
set(LAYER_ERGUN "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/fixedBed/layerErgun.py")
case_test(hardSphereFoam.fixedBedErgun1bar tests/cases/fixedBed ok
    --set system/controlDict writeInterval 500 --run "${LAYER_ERGUN}" --check "${IDEAL_GAS}")
case_test(hardSphereFoam.fixedBedErgun21bar tests/cases/fixedBed ok
    --set ${GASP} operatingPressure 21e5
    --set system/controlDict writeInterval 500 --run "${LAYER_ERGUN}" --check "${IDEAL_GAS}")
# the issue's 5 mm cells (whole bed 0.887 of the layered Ergun before the fix, 0.969 after)
case_test(hardSphereFoam.fixedBedLayers5mmCells tests/cases/fixedBed ok
    --edit "s/(4 4 8)/(2 2 4)/" system/blockMeshDict
    --set system/controlDict writeInterval 500 --run "${LAYER_ERGUN}")
# A settling layer in a closed column of 1 x 1 x 25 cells, cell form (cases/closedColumn):
# adjustPhi balanced fluxes that held eps g.Sf, unequal at floor and lid, and stopped with
# "Continuity error cannot be removed by adjusting the outflow" in the first step (issue 9);
# the body forces now come after it, as DPMFoam's. The run must reach its end time, and the
# momentum exchange stay exact (rounding, measured 3.5e-15).
case_test(hardSphereFoam.closedColumnCellForm tests/cases/closedColumn ok
    --check "near(s['simulatedTime'], foam('system/controlDict', 'endTime'), 1e-12)"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)")
# A steady riser's hold-up against mass conservation (issue 15; cases/steadyRiser): the riser
# study's particles, feed, gas and drain in a 2 x 30 cm column, 1.2 s: the count is initial + fed -
# drained at every snapshot exactly, the outflow equals the inflow over 0.6-1.2 s within counting
# noise (measured 778 against 773), and the hold-up equals the feed rate times the mean residence
# time (Little's law) within 5% (measured 440.2 against 439.5 particles).
add_test(NAME hardSphereFoam.steadyRiser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/steadyRiser/steadyRiser.sh)
set_tests_properties(hardSphereFoam.steadyRiser PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# The same sphere with the face form (faceMomentum yes) in its closed box: adjustPhi once balanced
# the fluxes with eps g in them and stopped with "Continuity error cannot be removed by adjusting
# the outflow" in the first step (the speed-accuracy study's terminalVelocity scene); the slip
# reaches the terminal velocity as with the cell form (same tolerance, same reason).
case_test(hardSphereFoam.terminalVelocityFaceForm tests/cases/terminalVelocity ok
    --set system/fvSolution PIMPLE/faceMomentum yes
    --check "near(s['meanSlipVelocityZ'], s['terminalVelocity'], 1e-3)"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)")
# Bad input to the coupled solver (blockMesh lists: sed, which foamDictionary cannot reach).
case_test(hardSphereFoam.unknownDragLaw tests/cases/fixedBed fail
    --set ${P} coupling/dragModel stokesDrag
    --log "Unknown drag law stokesDrag" --log "WenYu")
case_test(hardSphereFoam.nonUniformMesh tests/cases/fixedBed fail
    --edit "s/simpleGrading (1 1 1)/simpleGrading (1 1 2)/" system/blockMeshDict
    --log "uniform Cartesian")
case_test(hardSphereFoam.gridTooFine tests/cases/fixedBed fail
    --edit "s/(4 4 8)/(16 16 32)/" system/blockMeshDict
    --log "too fine for the particles")
case_test(hardSphereFoam.wrongDimension tests/cases/fixedBed fail
    --set ${P} dimension 2
    --log "a 2-D case needs a one-cell-thick")
# The thesis's way of sampling the gas at a particle (issue 9: particleGasVelocity
# interstitial, particleVoidFraction cell) keeps the exchange exact: the momentum the gas
# loses is what the particles gain in every step (rounding, 1e-12; measured 1e-14); the
# cell form refuses particleGasVelocity interstitial.
case_test(hardSphereFoam.thesisGasAtParticle bubblingBed ok --args 0.005
    --set ${P} coupling/particleGasVelocity interstitial
    --set ${P} coupling/particleVoidFraction cell
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12) and near(s['simulatedTime'], 0.005, 1e-12)")
case_test(hardSphereFoam.interstitialNeedsFaceForm bubblingBed fail --keep-summary
    --set ${P} coupling/particleGasVelocity interstitial
    --set system/fvSolution PIMPLE/faceMomentum no
    --log "particleGasVelocity interstitial .* needs the face form")
# The bubbling bed's first 100 steps through the tutorial's own Allrun with an end time (as
# the top-level ./Allrun uses it), then bin/plotBed on the result.
# The coupled solver with particles leaving and arriving (particleFlux): the bubbling bed's first 10 ms
# with a drain at the floor (the centres within a diameter of the distributor: its first layer)
# and a feed into the freeboard; every per-particle array of the coupling follows the changing count:
# the count is conserved exactly, both rules acted (measured 56 out, 36 in), the momentum exchange
# stays exact (measured 1e-14)
# and the energy budget closes to round-off with the fed and drained energies.
case_test(hardSphereFoam.particleFluxFirstSteps bubblingBed ok --args 0.01
    --set system/controlDict writeInterval 0.005
    --set ${P} coupling/statisticsStartTime 0
    --set system/controlDict functions/average/timeStart 0
    --set ${P} particleFlux "{ interval 2e-3@SEMI@ floor { type drain@SEMI@ face yMin@SEMI@ zone 1@SEMI@ } top { type feed@SEMI@ face yMax@SEMI@ zone 3@SEMI@ massFlux 20@SEMI@ velocity (0 -0.5 0)@SEMI@ depth 9.49e-4@SEMI@ } }"
    --check "s['nParticles'] == 16000 + s['particlesIn'] - s['particlesOut']"
    --check "s['particlesOut'] > 20 and s['particlesIn'] > 10"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)"
    --check "less(s['energy_maxClosureError'], 1e-10)")
# The same rules by patch (hardSphereFoam: the box face the patch lies on): the same run, the
# counts of the face form (56 out, 36 in: deterministic); the walls patch covers two faces, and
# a patch the mesh lacks is named with the mesh's patches.
case_test(hardSphereFoam.particleFluxByPatch bubblingBed ok --args 0.01
    --set system/controlDict writeInterval 0.005
    --set ${P} coupling/statisticsStartTime 0
    --set system/controlDict functions/average/timeStart 0
    --set ${P} particleFlux "{ interval 2e-3@SEMI@ floor { type drain@SEMI@ patch inlet@SEMI@ zone 1@SEMI@ } top { type feed@SEMI@ patch outlet@SEMI@ zone 3@SEMI@ massFlux 20@SEMI@ velocity (0 -0.5 0)@SEMI@ depth 9.49e-4@SEMI@ } }"
    --check "s['particlesOut'] == 56 and s['particlesIn'] == 36")
case_test(hardSphereFoam.particleFluxPatchOnTwoFaces bubblingBed fail --args 0.01
    --set ${P} particleFlux "{ side { type drain@SEMI@ patch walls@SEMI@ } }"
    --log "patch walls in .* does not lie on one face of the mesh's box")
case_test(hardSphereFoam.particleFluxUnknownPatch bubblingBed fail --args 0.01
    --set ${P} particleFlux "{ side { type drain@SEMI@ patch top@SEMI@ } }"
    --log "patch top in .* is not a patch of the mesh" --log "outlet")
case_test(hardSphereFoam.bubblingBedFirstSteps bubblingBed ok --args 0.01
    --set system/controlDict writeInterval 0.005
    # statistics from the start (the tutorial's start at 2 s, the developed bed)
    --set ${P} coupling/statisticsStartTime 0
    --set system/controlDict functions/average/timeStart 0
    --run "${CMAKE_CURRENT_SOURCE_DIR}/../bin/plotBed ."
    # -postProcess: OpenFOAM's function objects on the written times, with their fields
    # (nothing else runs: the series keep their rows)
    --run "hardSphereFoam -postProcess -func 'mag(U)' -latestTime > log.postProcess 2>&1"
    --check "isfile(args[0] + '/mag(U)') and len(open('postProcessing/bedPressureDrop.dat').readlines()) == 1 + round(float(args[0])/foam('${P}', 'diagnostics/sampleInterval'))"
    # ./Allrun 0.01 stopped there; the particle snapshots at every write time
    --check "near(s['simulatedTime'], float(args[0]), 1e-12) and isfile(args[0] + '/alphaMean')"
    --check "s['particleSnapshots'] == round(s['simulatedTime']/foam('system/controlDict', 'writeInterval'))"
    --check "s['nParticles'] == foam('${P}', 'initialParticles/nParticles')"
    # the particles as an OpenFOAM cloud at every write time (diagnostics.cloud): the same
    # particles in the same order as the HDF5 snapshots, positions to the rounding of
    # OpenFOAM's barycentric round trip (measured 8e-17 m), velocities exactly (17 digits),
    # every disk in the slab's mid-plane; foamToVTK (OpenFOAM's reader) sees all of them
    --check "(lambda c: c['times'] == s['particleSnapshots'] and c['ids'] and less(c['dx'], 1e-12) and c['dv'] == 0 and c['z'] == {round(mesh_mid_z(), 12)})(cloud_vs_snapshots('particles'))"
    --check "vtk_cloud_points('particles') == s['nParticles']"
    # the momentum the gas loses is what the particles gain, in every step: rounding of the
    # cell sums (measured 1e-14)
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)"
    # u_mf is Ergun's force balance at eps_mf for the case's particles and gas (solved here
    # independently, rounding only); the inlet blows uMfMultiple times it
    --check "near(s['uMf'], u_mf_ergun(foam('${P}', 'coupling/minimumFluidizationVoidFraction'), d, rho_p, s['gasDensity'], mu, g), 1e-9)"
    --check "near(s['superficialVelocity'], foam('${P}', 'coupling/inlet/uMfMultiple')*s['uMf'], 1e-12)"
    # the bed starts packed and lifts: its pressure drop starts at Ergun's fixed-bed value and
    # falls towards the buoyant weight as it expands, which 10 ms are too short to reach
    # (measured 986 < 2493 < 3658 Pa)
    --check "between(s['buoyantWeightPerArea'], s['pressureDropLast'], s['bedHeight']*ergun_gradient(s['bedVoidFraction'], s['superficialVelocity'], d, s['gasDensity'], mu))"
    # the particles' momentum budget (gravity, drag, -Vp grad p, walls) closes: rounding of
    # sums over 16000 particles and 100 steps, relative to their weight (measured 3e-13)
    --check "less(abs(s['forceBalanceResidual']), 1e-11*abs(s['meanForce_gravity']))"
    # eq. 2.62 closes: at worst one rounding per collision and per particle kick,
    # (1.9e4 + 1.6e6) x 1.1e-16 = 2e-10 (measured 1.4e-16)
    --check "less(s['energy_maxClosureError'], 1e-9)"
    # every force is drag, -Vp grad p or gravity: no work lands in "other" (a force under
    # another name would move its work there)
    --check "s['energy_Eother'] == 0"
    # the bed rises as a block in its first 10 ms (every particle near one velocity), so the
    # work of drag and of -Vp grad p stand as their mean forces (measured -2.1%)
    --check "near(s['energy_Edrag']/s['energy_Ebuoy'], s['meanForce_drag']/s['meanForce_pressureGradient'], 0.05)"
    # about 2.4 collisions per particle in 10 ms are too few for e = 0.9 to cool the bed or
    # for the gas to agitate it: near the fill's temperature (measured 1.18 T0)
    --check "between(0.5, s['granularTemperature']/foam('${P}', 'initialParticles/granularTemperature'), 2)"
    # accelerations from successive rows (one per sampleInterval): one sample fewer than rows
    --check "s['tracerSamples'] == len(foam('${P}', 'diagnostics/tracers'))*(round(s['simulatedTime']/foam('${P}', 'diagnostics/sampleInterval')) - 1)"
    # while the block lifts, where the void fraction is higher the drag is lower and so is the
    # upward acceleration (the corner tracer 0 in the loosest cell): negative, at least two
    # standard errors ((1 - r^2)/sqrt(36) = 0.12) below 0 (measured -0.55)
    --check "less(s['tracerPearsonAccelerationVoidFraction'], -0.25)"
    # the gas-force acceleration alone (drag and -Vp grad p over mass) the same way, from every
    # row ((1 - r^2)/sqrt(40) = 0.10; measured -0.63 with 40 samples)
    --check "less(s['tracerPearsonGasAccelerationVoidFraction'], -0.3) and s['tracerGasSamples'] == s['tracerSamples'] + len(foam('${P}', 'diagnostics/tracers'))"
    # the probe at mid-height inside the bed sees the packed bed: within 0.02 of the bed's
    # void fraction (which counts the looser wall and top cells; measured -0.011), and the
    # packed bed hardly moves (the tracers rose about 1 mm; measured std 0.0014)
    --check "less(abs(s['probe0MeanVoidFraction'] - s['bedVoidFraction']), 0.02) and less(s['probe0StdVoidFraction'], 0.01)"
    # the pictures show something: a blank or one-colour picture has RGB std near 0
    # (measured 0.13 to 0.35; the threshold of tests/plot/testPlotBed.py)
    --check "all(picture_contrast('postProcessing/' + f + '.png') > 0.05 for f in ('particles', 'voidFraction', 'pressureDrop', 'energyFractions', 'granularTemperature', 'voidFractionHistograms', 'bedHeight', 'bubbles'))"
    # 10 ms hold 10 pressure-drop samples (sampleInterval 1 ms), too few for a spectrum
    # (plotBed needs 32 and notes it): no pressureSpectrum.png; plotBed.json still written
    --check "not isfile('postProcessing/pressureSpectrum.png') and isfile('postProcessing/plotBed.json')")
# The main job's start: the shipped developed bed (developed/2, the tutorial's state at 2 s)
# continued for 250 steps (to its first write time) through Allrun -developed, then plotBed --from 2. The state loads
# with this build and is a bubbling bed: bubbles at every write time (the 2-D bed bubbles
# from about 0.5 s; measured 2.6 on average over 2-2.5 s) and the statistics from 2 s.
case_test(hardSphereFoam.bubblingBedDeveloped bubblingBed ok --args "-developed 2.025"
    --run "${CMAKE_CURRENT_SOURCE_DIR}/../bin/plotBed --from 2 ."
    --log "Restarted the particles from"
    --check "near(s['simulatedTime'], 0.025, 1e-9) and s['statisticsStartTime'] == 2"
    --check "(lambda v: v['regime'] in ('bubbling', 'slugging') and v['meanBubbleCount'] >= 1)(plotbed_json()['verdict'])"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)")
# The bubbling bed's first 100 steps with particleModel softSphere (kn for a 2% overlap at
# 1 m/s, 34 sub-steps per DT): the momentum exchange is exact in every step (rounding,
# measured 1e-14) and the particles' momentum budget closes (measured 3e-13 of the weight):
# the coupling does not depend on the particle model; the overlaps stay small (measured
# 0.3% of a diameter) and the energy budget closes to the integrator's error (measured 1e-7).
case_test(hardSphereFoam.bubblingBedSoftSphereFirstSteps bubblingBed ok --args 0.01
    --set ${P} coupling/statisticsStartTime 0
    --set ${P} particleModel softSphere
    --set ${P} softSphereCoeffs {}
    --set ${P} softSphereCoeffs/maxOverlap 0.02
    --check "s['particleModel'] == 'softSphere'"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)"
    --check "less(abs(s['forceBalanceResidual']), 1e-11*abs(s['meanForce_gravity']))"
    --check "less(s['model_maxOverlapFraction'], 0.02)"
    --check "less(s['energy_maxClosureError'], 1e-4)")

# densityModel idealGas: a frozen bed at 0.1 bar; the gas expands on its way up.
case_test(hardSphereFoam.idealGasExpansion tests/cases/idealGasBed ok
    # isothermal ideal gas, mass conserved: outflow/inflow = p_in/p_out, to the pressure
    # solver's tolerance (measured 4e-7)
    --check "near(s['superficialOutflow_outlet']/s['superficialInflow_inlet'], s['inletPressureAbsolute']/s['outletPressureAbsolute'], 1e-5)"
    # the expansion the test resolves (measured 2.5%) is over 1000 times that tolerance, so a
    # constant density would fail it; the density at the outlet is eq. 2.43's
    --check "s['inletPressureAbsolute']/s['outletPressureAbsolute'] - 1 > 1000*1e-5 and s['densityModel'] == 'idealGas'"
    --check "${IDEAL_GAS}")
# The developed soft-sphere bubbling bed (issue 12): 2.5 s with softSphere (maxOverlap 0.02
# at 1 m/s: kn 727 N/m, 34 sub-steps per DT), statistics over 1-2.5 s. The bed's weight is
# carried by the gas: dp/W within 3% of 1 (the hard-sphere bed: 0.977, the side walls carry
# 2.3% through wall friction, docs/validation.md; measured 0.985 at 87be029); the momentum
# exchange exact every step (measured 1.7e-14); the largest overlap below 0.08 d (measured
# 0.047 d: bed impacts reach 2 m/s, where this kn gives 4%; overlapLimit 0.1 would stop
# the run). About 40 minutes on one core (947 wall s per simulated second on a loaded machine).
# The bed as measured then: virtualDepth and air (the tutorial has since taken eq. 2.48 and
# nitrogen, whose hard bed carries 0.950 of its weight: docs/validation.md, run f).
long_test(hardSphereFoam.bubblingBedSoftSphereDeveloped 7200 ${CASE} bubblingBed ok --args 2.5
    --set ${P} coupling/voidFraction2D virtualDepth
    --set ${GASP} molarMass 28.8e-3
    --set ${P} particleModel softSphere
    --set ${P} softSphereCoeffs {}
    --set ${P} softSphereCoeffs/maxOverlap 0.02
    --set ${P} coupling/statisticsStartTime 1
    --check "between(0.97, s['pressureDropToWeightRatio'], 1.03)"
    --check "less(s['maxMomentumExchangeRelativeError'], 1e-12)"
    --check "less(s['model_maxOverlapFraction'], 0.08)")
# A single bubble injected into the bed at u_mf rises at 0.5 sqrt(g D_b) (2-D, Pyle and Harrison;
# tests/cases/bubbleRise/riseVelocity.py states the tolerance): 0.8 s of the bed from the fill.
long_test(hardSphereFoam.bubbleRise 3600 ${CMAKE_CURRENT_SOURCE_DIR}/cases/bubbleRise/Allrun
    ${CMAKE_CURRENT_BINARY_DIR}/bubbleRise)
# The 1-hour soak of the bubbling bed (issue 11; tests/cases/soak.sh states its bounds).
long_test(hardSphereFoam.soak 4200 ${CMAKE_CURRENT_SOURCE_DIR}/cases/soak.sh 3600)
case_test(hardSphereFoam.idealGasNeedsFaceMomentum bubblingBed fail
    --set system/fvSolution PIMPLE/faceMomentum no
    --set ${GASP} densityModel idealGas
    --log "densityModel idealGas .*needs the face-momentum form")
# A probe outside the mesh and a tracer id no particle has are refused before the run.
case_test(hardSphereFoam.probeOutsideMesh bubblingBed fail
    --set ${P} diagnostics/probes "((0.05 0.5 0) (0.05 0.1 0))"
    --log "probe 0 at .* is outside the mesh")
case_test(hardSphereFoam.unknownTracer bubblingBed fail
    --set ${P} diagnostics/tracers "(0 16000)"
    --log "tracer id 16000 is not a particle")
# An unknown diagnostic is refused before the run starts.
case_test(hardSphereFoam.unknownDiagnostic bubblingBed fail
    --remove ${P} diagnostics/energyBudget --set ${P} diagnostics/energyBalance yes
    --log "Unknown keyword energyBalance" --log "flowStructure")
# A nozzle patch (topoSet + createPatch) next to the distributor gets its own superficial
# velocity: each patch's inflow is its velocity times its faces' area (nFaces x the cell
# face), exact but for rounding (measured 2e-16).
set(FACE "(s['domainMaxX'] - s['domainMinX'])*(s['domainMaxY'] - s['domainMinY'])/(s['gridCellsX']*s['gridCellsY'])")
case_test(hardSphereFoam.jetPatch tests/cases/jetColumn ok
    --check "near(s['superficialInflow_jet'], foam('${P}', 'coupling/jets/nozzle/superficialVelocity')*patch_faces('jet')*${FACE}, 1e-9)"
    --check "near(s['superficialInflow_inlet'], foam('${P}', 'coupling/inlet/superficialVelocity')*patch_faces('inlet')*${FACE}, 1e-9)")
case_test(hardSphereFoam.unknownVoidFraction2D bubblingBed fail
    --set ${P} coupling/voidFraction2D areaOnly
    --log "voidFraction2D areaOnly" --log "virtualDepth")
# The face-momentum form needs walls (no cyclic patches) in every direction: refused.
case_test(hardSphereFoam.faceMomentumRefusesCyclic tests/cases/fixedBed fail
    --set system/fvSolution PIMPLE/momentumPredictor no --set system/fvSolution PIMPLE/faceMomentum yes
    --log "faceMomentum needs")
# The classic fluidization curve (u ramped 0.3 -> 1.8 u_mf through a settled 640-particle
# bed, face momentum, about 2 minutes): its Allrun runs fluidizationCurve.py, which fails
# unless the fixed-bed branch follows Ergun for the bed's measured cells within 10%, the
# plateau is the buoyant weight per area within 5%, and the u_mf read off the curve is
# within 5% of the code's layered-Ergun value (measured: 0.988, 1.017, +3.6%).
case_test(hardSphereFoam.minimumFluidizationCurve tests/cases/minimumFluidization ok
    # (the summary's uMfLayeredErgun is checked by fluidizationCurve.py, against the u_mf read
    # off the curve: a zero or NaN fails it)
    # mu = 0 at the walls: a frictionless wall pushes normal to itself only, so the side walls
    # carry nothing of the bed's weight, exactly
    --check "s['meanForce_sideWalls'] == 0"
    # the particles' momentum budget closes: rounding, relative to their weight (measured 2.5e-13)
    --check "less(abs(s['forceBalanceResidual']), 1e-11*abs(s['meanForce_gravity']))"
    # eq. 2.62 closes over the 1.15 s to rounding: one rounding per collision, walking
    # sqrt(2.1e8) x 1.1e-16 = 1.6e-12 (measured 6.7e-13; 1e-9 leaves a factor 600); every
    # force is drag, -Vp grad p or gravity, so no work lands in "other" (a force under
    # another name would move its work there)
    --check "less(s['energy_maxClosureError'], 1e-9) and s['energy_Eother'] == 0")
set_tests_properties(hardSphereFoam.minimumFluidizationCurve PROPERTIES LABELS "case;validation")
# Issue 11: bad input refused before anything is written, write and restart faults
# (tests/faultTests.cmake; docs/user/faults.md lists them).
include(${CMAKE_CURRENT_SOURCE_DIR}/faultTests.cmake)
# bin/plotBed on a small synthetic case: the PNGs show the bed, fields ASCII and binary read
# alike in grid order, the animation's frames; missing data named.
add_test(NAME plotBedScript COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot/testPlotBed.py)
set_tests_properties(plotBedScript PROPERTIES LABELS unit)
# plotBed's analyses against known answers: spectrum, bubbles, bed height.
add_test(NAME plotBedAnalysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot/testBedAnalysis.py)
set_tests_properties(plotBedAnalysis PROPERTIES LABELS unit)
# ParaView's pvpython reads the tutorial's fields and particles (OpenFOAM reader, the three
# XDMF readers) at every write time and renders a picture that is not blank (label
# paraview; skipped without pvpython: ./Alltest -L paraview installs it).
add_test(NAME paraview.bubblingBed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraviewCheck.sh)
set_tests_properties(paraview.bubblingBed PROPERTIES LABELS paraview SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT OMP_NUM_THREADS=1)
# A step-to-step noisy bed pressure drop (a dense incompressible gas) warned of and measured
# (pressureDropStepNoise), and not with densityModel idealGas (tests/cases/pressureNoise.sh).
add_test(NAME hardSphereFoam.pressureNoise COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/pressureNoise.sh)
set_tests_properties(hardSphereFoam.pressureNoise PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# The inlet as OpenFOAM's interstitialInletVelocity in 0/U, and as the project's
# superficialInletVelocity with a u_mf ramp (Function1 of time), gives the run of the inlet in
# dpmProperties byte for byte; both at once are refused (tests/cases/interstitialInlet.sh).
add_test(NAME hardSphereFoam.interstitialInlet COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/interstitialInlet.sh)
set_tests_properties(hardSphereFoam.interstitialInlet PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# foamRun (solver <name> in controlDict, OpenFOAM.org's convention) runs the modules as the
# applications do: the bubbling-bed tutorial's Allrun (foamRun) against hardSphereFoam and the
# granular gas's against dpmRun, byte for byte but wall-clock entries; unknown and missing
# module names refused with the valid ones (tests/cases/foamRunIdentity.sh).
add_test(NAME foamRun.identity COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/foamRunIdentity.sh)
set_tests_properties(foamRun.identity PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# runTimeModifiable yes: stopAt writeNow written while running ends the run with a restart
# point; a new deltaT stops it with the reason (tests/cases/runTimeModifiable.sh).
add_test(NAME hardSphereFoam.runTimeModifiable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/runTimeModifiable.sh)
set_tests_properties(hardSphereFoam.runTimeModifiable PROPERTIES LABELS case TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
# OpenFOAM's fieldAverage of alpha, p, U, solidsFraction, Theta, Us gives the project's own
# timeAverages to rounding (1e-12; measured 4e-15) over the same steps, and both on for one
# field is refused (tests/cases/fieldAverage.sh).
add_test(NAME hardSphereFoam.fieldAverage COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/fieldAverage.sh)
set_tests_properties(hardSphereFoam.fieldAverage PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# Exact restart: 0 -> 0.004 s straight, and 0 -> 0.002 s then restarted to 0.004 s, end
# with byte-identical particle state (every dataset, by name), gas fields and series rows.
add_test(NAME hardSphereFoam.restartIdentity COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartIdentity.sh)
set_tests_properties(hardSphereFoam.restartIdentity PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# The same with the statistics starting after the restart (0.003 s): a state saved before
# statisticsStartTime has no force-balance snapshot yet, and the restart stopped on its
# missing forces (found in issue 9's runs); Table A1's window starts after the restart.
# writeFormat binary instead of 17 ASCII digits: the same exact restart, from a binary
# restart point and from an ASCII one continued in binary (compared after foamFormatConvert).
add_test(NAME hardSphereFoam.restartIdentityBinary
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartIdentity.sh 0 binary)
set_tests_properties(hardSphereFoam.restartIdentityBinary PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME hardSphereFoam.restartIdentityMixed
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartIdentity.sh 0 mixed)
set_tests_properties(hardSphereFoam.restartIdentityMixed PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME hardSphereFoam.restartBeforeStatistics
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartIdentity.sh 0.003)
set_tests_properties(hardSphereFoam.restartBeforeStatistics PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# A state of format version 0 (positional arrays, the build of commit 99c97f2) loads: the
# restart from its shipped 0.01 s directory reaches that build's own 0.02 s bit for bit.
add_test(NAME hardSphereFoam.restartStateVersion0 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/stateVersion0.sh)
set_tests_properties(hardSphereFoam.restartStateVersion0 PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
# studies/flowStructureMap (issue 15): compare.py on synthetic runs of known Table A1 columns
# (ours, the thesis's CSV, ratio, the windows' standard error), Allrun -list, a bad cell name.
add_test(NAME studies.flowStructureMap COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/flowStructureMapTest.sh)
set_tests_properties(studies.flowStructureMap PROPERTIES LABELS unit)
# studies/dragLaws (issue 15): compare.py on synthetic runs of known measures and the thesis's statements
add_test(NAME studies.dragLaws COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/dragLawsTest.sh)
set_tests_properties(studies.dragLaws PROPERTIES LABELS unit)
# The studies' shared pieces (bubble wakes, statements' verdicts, field reading, lateral shapes)
add_test(NAME studies.common COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/studyCommonTest.py)
set_tests_properties(studies.common PROPERTIES LABELS unit)
# Each study's pipeline on a few hundred steps (one cell each, the run to the table)
add_test(NAME studies.smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/studiesSmoke.sh)
set_tests_properties(studies.smoke PROPERTIES LABELS study TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
# studies/speedAccuracy --quick (issue 13): the harness end to end on the particle-only scenes,
# with the soft spheres' convergence to the hard spheres as they stiffen (about a minute).
add_test(NAME studies.speedAccuracyQuick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/speedAccuracyQuick.sh)
set_tests_properties(studies.speedAccuracyQuick PROPERTIES LABELS study TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)
# the bubbling-bed scene and the stability map, --quick (about 2 minutes on 2 cores)
add_test(NAME studies.speedAccuracyBedQuick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studies/speedAccuracyBedQuick.sh)
set_tests_properties(studies.speedAccuracyBedQuick PROPERTIES LABELS study TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)
# Documentation: every dictionary keyword the readers accept (solvers/, and the drag laws'
# coefficient lists in dpmLib/src/) is documented in docs/user/*.md; the self test proves
# that the check fails when a reader gains an undocumented keyword.
set(DOCS_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/docs)
add_test(NAME docs.keywords COMMAND /usr/bin/python3 ${DOCS_CHECK}/checkKeywordDocs.py
    ${CMAKE_CURRENT_SOURCE_DIR}/../solvers ${CMAKE_CURRENT_SOURCE_DIR}/../dpmLib/src
    ${CMAKE_CURRENT_SOURCE_DIR}/../docs/user)
add_test(NAME docs.keywordsSelfTest COMMAND /usr/bin/python3 ${DOCS_CHECK}/testCheckKeywordDocs.py)
set_tests_properties(docs.keywords docs.keywordsSelfTest PROPERTIES LABELS unit)
