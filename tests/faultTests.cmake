# Issue 11 case tests: bad input refused before anything is written, write faults, restart faults (included by tests/CMakeLists.txt).
# Issue 11: silent accepts refused before anything is written (the earlier summary.json
# stays), zero-step runs, and the restart faults and signals (tests/cases/restart/).
case_test(dpmRun.missingGravity settlingBed fail --keep-summary --rm constant/g
    --log "cannot find .*constant/g.?: give gravity there")
case_test(dpmRun.endTimeBeforeStart granularGas fail --keep-summary
    --set system/controlDict endTime -0.1 --log "endTime -0.1 in system/controlDict is before the start time 0")
case_test(dpmRun.nothingToDo granularGas ok --keep-summary
    --set system/controlDict endTime 0 --log "Nothing to do: the run starts at its endTime 0")
case_test(dpmRun.zeroDeltaT granularGas fail --keep-summary
    --set system/controlDict deltaT 0 --log "deltaT 0 in system/controlDict must be > 0")
case_test(dpmRun.negativeThreads granularGas fail --keep-summary
    --set ${P} nThreads -1 --log "nThreads -1 in .*dpmProperties.? must be >= 0")
case_test(dpmRun.absurdSkin granularGas fail --keep-summary
    --set ${P} neighbourList/skin 1000 --log "skin = 1000 .* is outside its range \\(0, 10\\]")
case_test(hardSphereFoam.negativeUmfMultiple bubblingBed fail --keep-summary
    --set ${P} coupling/inlet/uMfMultiple -3 --log "uMfMultiple in .* is -3 at t = 0 s: it must lie in \\[0")
case_test(hardSphereFoam.negativeDragCoefficient bubblingBed fail --keep-summary
    --set ${P} coupling/ErgunWenYuCoeffs "{ n -3@SEMI@ }" --log "coefficient n = -3 in .* is outside its range")
case_test(hardSphereFoam.wallPatchAsInlet bubblingBed fail --keep-summary
    --set ${P} coupling/inlet/patch walls --log "patch walls in .* is of type wall: an inflow needs a patch of type patch")
case_test(hardSphereFoam.minVoidFractionRange bubblingBed fail --keep-summary
    --set ${P} coupling/minVoidFraction 2 --log "Keyword minVoidFraction = 2 in .* is outside its range \\[0, 1\\]")
case_test(hardSphereFoam.wrongFieldDimensions bubblingBed fail --keep-summary
    --edit "s/^dimensions .*/dimensions [0 1 0 0 0 0 0]@SEMI@/" 0/U --log "0/U.?: dimensions .* but U is the interstitial gas velocity")
case_test(hardSphereFoam.endTimeBeforeStart bubblingBed fail --keep-summary
    --args -0.01 --log "endTime -0.01 in system/controlDict is before the start time 0")
# Issue 11, second part. hardSphereFoam's particle domain is the mesh: a domain entry was
# read and dropped; now refused, naming the mesh and the entry to remove.
case_test(hardSphereFoam.domainEntryRefused bubblingBed fail --keep-summary
    --set ${P} domain "{ min (0 0 0)@SEMI@ max (0.1 0.4 0)@SEMI@ }"
    --log "domain in .* is not used by hardSphereFoam: the particles' domain is the mesh \\(constant/polyMesh"
    --log "Remove the domain entry from constant/dpmProperties")
# deltaT against the free-fall time over a diameter, sqrt(d/|g|) = 0.0101 s for the settling
# bed's 1 mm beads, 0.00984 s for the bubbling bed's: the gravity kicks' splittingError grows
# in proportion (measured 0.04 at 0.1 sqrt(d/|g|), 0.5 at 1, docs/user/faults.md). Above 1 the
# run is refused (0.5 s is 49.5 and 50.8 times it), above 0.1 it warns (3e-3 s: 0.297) and runs.
case_test(dpmRun.deltaTTooLarge settlingBed fail --keep-summary
    --set system/controlDict deltaT 0.5 --set system/controlDict endTime 1
    --log "deltaT 0.5 s in system/controlDict is 49.52.* times the free-fall time over a particle diameter, sqrt\\(d/\\|g\\|\\) = 0.0100964 s"
    --log "the results would be wrong. Set deltaT in system/controlDict to at most 0.00100964 s")
case_test(dpmRun.deltaTWarning settlingBed ok
    --set system/controlDict deltaT 3e-3
    --log "Warning" --log "deltaT 0.003 s in system/controlDict is 0.2971.* times the free-fall time"
    # the warning's estimate, up to 0.5 x 0.297 of the input, bounds the splitting error
    # measured (0.129)
    --check "between(0.05, s['energy_splittingError'], 0.5*0.297)")
case_test(hardSphereFoam.deltaTTooLarge bubblingBed fail --keep-summary
    --set system/controlDict deltaT 0.5
    --log "deltaT 0.5 s in system/controlDict is 50.83.* times the free-fall time" --log "Set deltaT in system/controlDict to at most 0.000983")
# A fill region reaching out of the domain is named (was: "particle 16 lies outside the
# domain"); a mesh with 4 cells across z in a 2-D case is named 3-D (was: a cell-count mismatch).
case_test(dpmRun.fillRegionOutsideDomain settlingBed fail --keep-summary
    --set ${P} initialParticles/region "{ min (0 0 0)@SEMI@ max (0.05 0.02 0)@SEMI@ }"
    --log "the fill region \\(keyword region, min \\(0 0\\) max \\(0.05 0.02\\) m\\) reaches outside the domain \\(0 0\\) to \\(0.0205 0.04\\) m in x"
    --log "Set initialParticles/region inside the domain")
case_test(hardSphereFoam.mesh3DIn2DCase bubblingBed fail --keep-summary
    --edit "s/(20 40 1)/(20 40 4)/" system/blockMeshDict
    --log "the mesh is 3-D \\(4 cells across z, from system/blockMeshDict's blocks\\) but the case is 2-D \\(dimension 2 in constant/dpmProperties\\)")
# Numbers near the double range, refused by name with their range (were: SIGFPE, a stack trace).
# 1e400 overflows a double: foamDictionary cannot even write it (sed).
case_test(dpmRun.diameterBeyondDouble settlingBed fail --keep-summary
    --edit "s/diameter 1e-3/diameter 1e400/" ${P}
    --log "diameter 1e400 in .*constant/dpmProperties.? \\(line 27\\) is beyond the range of a double")
# ... also in system/controlDict (read by OpenFOAM's Time before any of ours) and in the
# start time's gas fields: checked before OpenFOAM parses them. (The controlDict case runs
# dpmRun itself: the Allrun's getApplication, OpenFOAM's foamDictionary, stops first.)
case_test(dpmRun.controlDictBeyondDouble settlingBed fail --keep-summary
    --edit "s/^endTime .*/endTime 1e400@SEMI@/" system/controlDict
    --direct dpmRun --log "endTime 1e400 in .*system/controlDict.? \\(line 19\\) is beyond the range of a double")
case_test(hardSphereFoam.fieldBeyondDouble bubblingBed fail --keep-summary
    --edit "s/^internalField .*/internalField uniform (0 1e400 0)@SEMI@/" 0/U
    --log "1e400 in .*0/U.? \\(line [0-9]+\\) is beyond the range of a double")
case_test(dpmRun.hugeGravity settlingBed fail --keep-summary
    --set constant/g value "(0 -1e300 0)"
    --log "gravity g = \\(0 -1e\\+300 0\\) m/s\\^2 in .*constant/g.?: each component must lie in \\[-1e15, 1e15\\]")
case_test(hardSphereFoam.hugeGravity bubblingBed fail --keep-summary
    --set constant/g value "(0 -1e300 0)" --log "gravity g = .* each component must lie in \\[-1e15, 1e15\\]")
case_test(hardSphereFoam.hugeGasVelocity bubblingBed fail --keep-summary
    --edit "s/^internalField .*/internalField uniform (0 1e30 0)@SEMI@/" 0/U
    --log "0/U.?: U = \\(0 1e\\+30 0\\) m/s in internalField, cell 0: each component must lie in \\[-1e15, 1e15\\] m/s")
case_test(dpmRun.hugeListedVelocity settlingBed fail --keep-summary
    --set ${P} initialParticles/type list --set ${P} initialParticles/positions "((0.01 0.01 0))"
    --set ${P} initialParticles/velocities "((0 1e300 0))"
    --log "velocity \\(0 1e\\+300 0\\) in velocities of .* each component must lie in \\[-1e15, 1e15\\] m/s")
# dpmRun on a full disk (tests/cases/writeFaults.sh): stopped, naming the file and the OS
# reason; no .tmp left, no half row, the earlier summary intact.
add_test(NAME dpmRun.writeFaults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/writeFaults.sh)
set_tests_properties(dpmRun.writeFaults PROPERTIES LABELS case ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME hardSphereFoam.restartFaults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart/restartFaults.sh)
set_tests_properties(hardSphereFoam.restartFaults PROPERTIES LABELS case TIMEOUT 1200 ENVIRONMENT OMP_NUM_THREADS=1)
# Particles blown against the outlet (until particle outflow exists it is a wall for them):
# a 1,000-particle bed at 40 u_mf (12 m/s, three times the terminal velocity 4.1 m/s) reaches
# the lid 0.39 m up after about 0.1 s (measured 0.1029 s with the tutorial's eq. 2.48 void
# fraction, 0.0619 s with virtualDepth's denser dilute cells); the run warns with the count,
# the inflow and the terminal velocity and names the drain that would take them out, and the
# summary's maxParticlesAtOutlet counts them.
case_test(hardSphereFoam.particlesAtOutletWarn bubblingBed ok --args 0.12
    --set ${P} initialParticles/nParticles 1000
    --set ${P} initialParticles/region "{ min (0 0 0)@SEMI@ max (0.1 0.02 0.00949)@SEMI@ }"
    --set ${P} diagnostics/tracers "(0 500)"
    --set ${P} coupling/inlet/uMfMultiple 40
    --log "particles reach the outlet patch outlet at t = .* it is a wall for particles .* Is the inflow \\([0-9.]+ m/s\\) above the terminal velocity \\([0-9.]+ m/s\\)"
    --log "A drain \\(particleFlux \\{ lid \\{ type drain. patch outlet. \\} \\}\\) takes them out"
    --check "s['maxParticlesAtOutlet'] >= 1")
