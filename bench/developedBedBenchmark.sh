#!/usr/bin/env bash
# The bubbling-bed tutorial's wall time over a developed window, on 1 and 2 threads (and, with
# BASELINE_ROOT, another build beside it), interleaved in one run.
#
#   bench/developedBedBenchmark.sh [window s] [repeats]        (defaults 0.5 and 1)
#
# Each run is a copy of tutorials/bubblingBed continuing its shipped developed bed (developed/2,
# t = 2 s) to 2 + window with hardSphereFoam, OMP_NUM_THREADS = 1 or 2, nothing written before
# the end. Prints name: value lines from each run's postProcessing/summary.json: wall seconds per
# simulated second and the split (collisions, event re-prediction, coupling kernels and each of them,
# gas solve and the rest, as wall s per simulated s; at DT = 1e-4 s, 10 of them are 1 ms a step),
# collisions per simulated second; min and median over the repeats; the 2-thread speed-up; whether the 1- and 2-thread runs ended bit for bit the same
# (the particle state file). BASELINE_ROOT=<another checkout with its platforms/ built> runs its
# hardSphereFoam the same way (baseline_*). Run on a quiet machine: these are wall times.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
window=${1:-0.5}
repeats=${2:-1}
# shellcheck disable=SC1091
source bin/openfoamEnv
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

runOnce() {  # label root threads repeat
    local label=$1 root=$2 threads=$3 r=$4 c="$work/$1-t$3-r$4"
    cp -r "$repo/tutorials/bubblingBed" "$c"
    (
        cd "$c"
        ./Allclean > /dev/null 2>&1
        cp -r developed/2 .
        end=$(/usr/bin/python3 -c "print(2 + $window)")
        foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
        foamDictionary -entry endTime -set "$end" system/controlDict > /dev/null
        foamDictionary -entry writeInterval -set "$window" system/controlDict > /dev/null
        blockMesh > log.blockMesh
        LD_LIBRARY_PATH="$root/platforms/lib:$LD_LIBRARY_PATH" OMP_NUM_THREADS=$threads \
            "$root/platforms/bin/hardSphereFoam" > log.hardSphereFoam 2>&1 \
            || { echo "run $label threads $threads failed:" >&2; tail -5 log.hardSphereFoam >&2; exit 1; }
    )
    echo "$label t$threads r$r done ($(cut -d' ' -f1 /proc/loadavg))" >&2
}

labels="ours"
[ -n "${BASELINE_ROOT:-}" ] && labels="baseline ours"
for ((r = 1; r <= repeats; ++r)); do
    for label in $labels; do
        root=$repo
        [ "$label" = baseline ] && root=$BASELINE_ROOT
        for threads in 1 2; do runOnce "$label" "$root" "$threads" "$r"; done
    done
done
/usr/bin/python3 - "$work" "$window" $labels <<'PY'
import glob, json, os, statistics, sys
import h5py, numpy as np
work, window, labels = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
keys = {"wallSecondsPerSimulatedSecond": "wallSecondsPerSimulatedSecond",
        "collisions": "collisionWallTime", "eventReprediction": "eventRepredictionWallTime",
        "coupling": "couplingWallTime", "gasSolveAndOther": "gasSolveAndOtherWallTime"}
# the coupling's kernels (summary.json's split of couplingWallTime)
keys.update({k: k + "WallTime" for k in
             ("pressureGradient", "voidFraction", "gridWeights", "dragCoefficients", "particleForces")})
def state(run):
    f = glob.glob(os.path.join(run, "*", "uniform", "dpmState.h5"))
    f = max(f, key=lambda p: float(p.split(os.sep)[-3]))
    out = {}
    with h5py.File(f, "r") as h:
        h.visit(lambda k: out.__setitem__(k, np.asarray(h[k][()]).tobytes())
                if isinstance(h[k], h5py.Dataset) and "Seconds" not in k and "seconds" not in k else None)
    return out
for label in labels:
    med = {}
    for threads in (1, 2):
        runs = sorted(glob.glob(os.path.join(work, f"{label}-t{threads}-r*")))
        sums = [json.load(open(os.path.join(r, "postProcessing", "summary.json"))) for r in runs]
        for name, key in keys.items():
            v = [s[key] / (window if key != "wallSecondsPerSimulatedSecond" else 1.0) for s in sums]
            tag = f"{label}_threads{threads}_{name}" + ("" if name == "wallSecondsPerSimulatedSecond" else "_wallSecondsPerSimulatedSecond")
            print(f"{tag}_min: {min(v):.4g}\n{tag}_median: {statistics.median(v):.4g}")
            if name == "wallSecondsPerSimulatedSecond": med[threads] = statistics.median(v)
        print(f"{label}_threads{threads}_collisionsPerSimulatedSecond: {sums[0]['collisions']/window:.4g}")
    print(f"{label}_speedupTwoThreads: {med[1]/med[2]:.3f}")
    a, b = state(os.path.join(work, f"{label}-t1-r1")), state(os.path.join(work, f"{label}-t2-r1"))
    print(f"{label}_oneAndTwoThreadsBitIdentical: {int(a == b)}")
PY
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
