#!/usr/bin/env bash
# Wall seconds per simulated second of the Table 3.1 bubbling bed: hardSphereFoam (hardSphere,
# and softSphere with the peer's Hertz contacts) and OpenFOAM's DPMFoam (soft spheres,
# ../shared/peers/dpmfoam-bed2D) over the same window,
# one core each, run one after the other. Prints `name: value` lines.
# Usage: bench/bubblingBedBenchmark.sh [window seconds, default 0.002] [peer case folder]
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
window="${1:-0.002}"
peer="${2:-$repo/../shared/peers/dpmfoam-bed2D}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv"
export OMP_NUM_THREADS=1

cp -r "$repo/tutorials/bubblingBed" "$work/hsf"
(
    cd "$work/hsf"
    foamDictionary -entry endTime -set "$window" system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1
    hardSphereFoam > log 2>&1
)
/usr/bin/python3 - "$work/hsf/postProcessing/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ["simulatedTime", "wallSecondsPerSimulatedSecond", "collisions", "collisionsPerWallSecond",
          "gasSolveAndOtherWallTime", "couplingWallTime", "eventRepredictionWallTime",
          "neighbourListWallTime", "collisionWallTime"]:
    print("hardSphereFoam_%s: %.6g" % (k, s[k]))
PY
hsf=$(/usr/bin/python3 -c "import json; print(json.load(open('$work/hsf/postProcessing/summary.json'))['wallSecondsPerSimulatedSecond'])")

# the same window with softSphere set as the peer's contacts: Hertz, E = 1e7 Pa, nu 0.35,
# 12 sub-steps per contact time (the peer's collisionResolutionSteps), e 0.9, mu 0.2
cp -r "$repo/tutorials/bubblingBed" "$work/soft"
(
    cd "$work/soft"
    foamDictionary -entry endTime -set "$window" system/controlDict > /dev/null
    foamDictionary -entry particleModel -set softSphere constant/dpmProperties > /dev/null
    foamDictionary -entry softSphereCoeffs -set \
        "{ normalLaw hertz; youngsModulus 1e7; poissonRatio 0.35; stepsPerContact 12; impactVelocity 1; }" \
        constant/dpmProperties > /dev/null
    blockMesh > log.blockMesh 2>&1
    hardSphereFoam > log 2>&1
)
/usr/bin/python3 - "$work/soft/postProcessing/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ["wallSecondsPerSimulatedSecond", "model_maxOverlapFraction", "model_subSteps"]:
    print("softSphereHertz_%s: %.6g" % (k, s[k]))
PY
soft=$(/usr/bin/python3 -c "import json; print(json.load(open('$work/soft/postProcessing/summary.json'))['wallSecondsPerSimulatedSecond'])")

if [ -d "$peer" ] && command -v DPMFoam > /dev/null; then
    cp -r "$peer" "$work/dpm"
    (
        cd "$work/dpm"
        foamDictionary -entry endTime -set "$window" system/controlDict > /dev/null
        /usr/bin/python3 tools/makePackedBed.py 16000 0.949e-3 0.10 0.949e-3 0.02 1 \
            constant/kinematicCloudPositions > log.makePackedBed 2>&1
        blockMesh > log.blockMesh 2>&1
        start=$(date +%s.%N)
        DPMFoam > log 2>&1
        end=$(date +%s.%N)
        echo "$start $end" > wall
    )
    read -r start end < "$work/dpm/wall"
    dpm=$(/usr/bin/python3 -c "print(($end - $start)/$window)")
    echo "DPMFoam_wallSecondsPerSimulatedSecond: $dpm"
    /usr/bin/python3 -c "print('speedRatio_DPMFoam_over_hardSphereFoam: %.4g' % ($dpm/$hsf))"
    /usr/bin/python3 -c "print('speedRatio_DPMFoam_over_softSphereHertz: %.4g' % ($dpm/$soft))"
else
    echo "DPMFoam_wallSecondsPerSimulatedSecond: not run (no peer case at $peer or no DPMFoam)"
fi
