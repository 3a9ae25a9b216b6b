#!/usr/bin/env bash
# Exact restart of hardSphereFoam: the bubbling bed run 0 -> 0.004 s without a stop, and
# run 0 -> 0.002 s then restarted from its write time to 0.004 s, must end with the same
# particle state (every array of <time>/uniform/dpmState.h5: positions, velocities,
# spins, clock, collision counts, dissipation, wall impulses, force work, budgets) byte for
# byte (the engine's list-build and prediction counters are bookkeeping and may differ), the
# same gas fields U, p, phi, alphaPhi, alpha, and the same rows in every time series.
set -uo pipefail
repo="$(cd "$(dirname "$0")/../../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
setTimes() { foamDictionary -entry "$2" -set "$3" "$1/system/controlDict" > /dev/null; }
for run in straight restarted; do
    cp -r "$repo/tutorials/bubblingBed" "$work/$run"
    (cd "$work/$run" && ./Allclean > /dev/null 2>&1; blockMesh > log.blockMesh 2>&1) || exit 1
    setTimes "$work/$run" writeInterval 0.002
done
setTimes "$work/straight" endTime 0.004
(cd "$work/straight" && hardSphereFoam > log 2>&1) || { tail -20 "$work/straight/log"; exit 1; }
setTimes "$work/restarted" endTime 0.002
(cd "$work/restarted" && hardSphereFoam > log.1 2>&1) || { tail -20 "$work/restarted/log.1"; exit 1; }
setTimes "$work/restarted" endTime 0.004
setTimes "$work/restarted" startFrom latestTime
(cd "$work/restarted" && hardSphereFoam > log.2 2>&1) || { tail -20 "$work/restarted/log.2"; exit 1; }
grep -q "Restarted the particles from" "$work/restarted/log.2" || { echo "FAIL: no restart in the log"; exit 1; }
/usr/bin/python3 - "$work/straight" "$work/restarted" <<'PY'
import sys, h5py, numpy as np
a, b = sys.argv[1], sys.argv[2]
fa, fb = h5py.File(f"{a}/0.004/uniform/dpmState.h5", "r"), h5py.File(f"{b}/0.004/uniform/dpmState.h5", "r")
bad = [k for k in fa if k not in fb or fa[k][()].tobytes() != fb[k][()].tobytes()]
wall = ("sim.engine",)    # holds wall-clock timings besides the counters
bad = [k for k in bad if k not in wall]
# coupling.statistics ends with the time of the next series row, from OpenFOAM's clock
if "coupling.statistics" in bad:
    ca, cb = fa["coupling.statistics"][()], fb["coupling.statistics"][()]
    if ca[:-1].tobytes() == cb[:-1].tobytes() and abs(ca[-1] - cb[-1]) < 1e-12:
        bad.remove("coupling.statistics")
    else:
        print("coupling.statistics", ca, cb)
ea, eb = fa["sim.engine"][()], fb["sim.engine"][()]
# physics: collisions with particles and walls, steps, most in one step, dissipation and
# wall impulses; list builds, stale events and predictions depend on when lists were made
physics = [0, 1, 5, 6] + list(range(11, len(ea)))
diff = [k for k in physics if ea[k].tobytes() != eb[k].tobytes()]
if diff: bad.append(f"sim.engine entries {diff}")
for field in ("U", "p", "phi", "alphaPhi", "alpha"):
    if open(f"{a}/0.004/{field}").read() != open(f"{b}/0.004/{field}").read(): bad.append(field)
# every row of every series: the same values (the time column to 1e-12: OpenFOAM's clock
# restarts from the written time)
for series in ("energyBudget", "flowStructure", "bedPressureDrop", "particleForceBalance",
               "momentumExchange", "tracers", "voidFractionProbes"):
    ra = np.loadtxt(f"{a}/postProcessing/{series}.dat", ndmin=2)
    rb = np.loadtxt(f"{b}/postProcessing/{series}.dat", ndmin=2)
    if ra.shape != rb.shape or len(ra) < 2 or not np.allclose(ra[:, 0], rb[:, 0], rtol=0, atol=1e-12) \
            or ra[:, 1:].tobytes() != rb[:, 1:].tobytes():
        bad.append(f"{series}.dat")
n = len(fa["sim.r0"])
print(f"particles compared: {n}, arrays compared: {len(list(fa))}, differing: {bad}")
sys.exit(1 if bad or n == 0 else 0)
PY
