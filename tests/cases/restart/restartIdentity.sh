#!/usr/bin/env bash
# Exact restart of hardSphereFoam: the bubbling bed run 0 -> 0.004 s without a stop, and
# run 0 -> 0.002 s then restarted from its write time to 0.004 s, must end with
# - the same particle and coupling state: every dataset of <time>/uniform/dpmState.h5,
#   compared by name, byte for byte, except the engine's bookkeeping (list builds, stale
#   events, pair predictions: they depend on when lists were made) and wall-clock timings,
#   and with times from OpenFOAM's clock to 1e-12 s (it restarts from the written time);
# - the same files in the time folder (U, p, phi, alpha, the particle fields, ...), byte for
#   byte (OpenFOAM's uniform/time: its time value to 1e-12 s);
# - the same rows in every postProcessing/*.dat series (the time column to 1e-12 s).
# Both runs use the tutorial's own Allrun (./Allrun <endTime>) on copies of the case; the
# restart is hardSphereFoam with startFrom latestTime set by foamDictionary on the copy.
# Usage: restartIdentity.sh [statisticsStartTime]: both copies start their statistics
# (pressure drop, force balance, Table A1's window, the fieldAverage means) there (0 when
# not given), e.g. 0.003: after the restart, whose state then holds statistics not yet
# started. A second argument, binary or mixed, runs both copies with writeFormat binary, or
# the straight one binary and the restarted one ASCII up to its restart point and binary
# after it (an exact restart from either format), compared after foamFormatConvert.
set -uo pipefail
repo="$(cd "$(dirname "$0")/../../.." && pwd)"
work="$(mktemp -d)"
trap '[ -n "${HSF_KEEP_CASE:-}" ] && { rm -rf "$HSF_KEEP_CASE"; cp -r "$work" "$HSF_KEEP_CASE"; }; rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
# shellcheck disable=SC1091
. "${WM_PROJECT_DIR:?}"/bin/tools/RunFunctions    # runApplication (not written for set -u)
set_format() {  # case ascii|binary: writeFormat of the case's controlDict (and its .orig)
    for f in "$1/system/controlDict" "$1/system/controlDict.orig"; do
        [ ! -f "$f" ] || foamDictionary -entry writeFormat -set "$2" "$f" > /dev/null || exit 1
    done
}
allrun() {  # case endTime
    (cd "$1" && ./Allrun "$2") > "$1/log.Allrun" 2>&1 || { tail -30 "$1/log.Allrun"; exit 1; }
}
for run in straight restarted; do
    cp -r "$repo/tutorials/bubblingBed" "$work/$run"
    (cd "$work/$run" && ./Allclean) > /dev/null 2>&1 || exit 1
    foamDictionary -entry writeInterval -set 0.002 "$work/$run/system/controlDict" > /dev/null || exit 1
    # the statistics (the tutorial's start at 2 s) from the start, or from the time given,
    # OpenFOAM's fieldAverage of the tutorial's controlDict with them
    foamDictionary -entry coupling/statisticsStartTime -set "${1:-0}" "$work/$run/constant/dpmProperties" \
        > /dev/null || exit 1
    foamDictionary -entry functions/average/timeStart -set "${1:-0}" "$work/$run/system/controlDict" \
        > /dev/null || exit 1
done
# the write format: binary for both runs, or mixed: the straight run binary, the restarted
# one writing its restart point in ASCII and going on in binary
format="${2:-ascii}"
[ "$format" = ascii ] || set_format "$work/straight" binary
[ "$format" != binary ] || set_format "$work/restarted" binary
allrun "$work/straight" 0.004
allrun "$work/restarted" 0.002
cp "$work/restarted/postProcessing/summary.json" "$work/summaryBeforeRestart.json"
[ "$format" != mixed ] || set_format "$work/restarted" binary
for entry in "endTime 0.004" "startFrom latestTime"; do
    # shellcheck disable=SC2086
    foamDictionary -entry ${entry% *} -set ${entry#* } "$work/restarted/system/controlDict" > /dev/null || exit 1
done
(set +u; cd "$work/restarted" && runApplication -s restart hardSphereFoam) > /dev/null \
    || { tail -20 "$work/restarted/log.hardSphereFoam.restart"; exit 1; }
grep -q "Restarted the particles from" "$work/restarted/log.hardSphereFoam.restart" \
    || { echo "FAIL: no restart in the log"; tail -20 "$work/restarted/log.hardSphereFoam.restart"; exit 1; }

# binary results compared as ASCII: foamFormatConvert writes each double with 17 digits
if [ "$format" != ascii ]; then
    # the straight run wrote binary, the mixed restart point is ASCII (the test is not vacuous)
    grep -aq "format *binary;" "$work/straight/0.002/p" || { echo "FAIL: the straight run did not write binary"; exit 1; }
    want=binary; [ "$format" = mixed ] && want=ascii
    grep -aq "format *$want;" "$work/restarted/0.002/p" || { echo "FAIL: the restart point is not $want"; exit 1; }
    for run in straight restarted; do
        set_format "$work/$run" ascii
        (cd "$work/$run" && foamFormatConvert -time 0.004 > log.foamFormatConvert 2>&1) \
            || { echo "FAIL: foamFormatConvert in $run"; tail "$work/$run/log.foamFormatConvert"; exit 1; }
    done
    echo "write format $format: both runs' 0.004 converted to ASCII for the comparison"
fi
/usr/bin/python3 - "$work/straight" "$work/restarted" 0.004 <<'PY'
import filecmp, os, re, sys
import h5py, numpy as np

a, b, t = sys.argv[1:4]
bad = []

# -- the state file, every dataset by name
# The engine's bookkeeping and wall-clock timings may differ; times from OpenFOAM's clock
# may differ by rounding (1e-12 s).
skipped = re.compile(r"(?i)(staleEvents|listBuilds|pairPredictions|seconds|wallTime|cpuTime)$")
clock = re.compile(r"(?i)(nextRow|time)$")
# Unnamed vectors of state files that predate one named entry per value, named here in
# the order the code wrote them (dpmLib Simulation::save, the solver's saveState), so that
# the rules above apply to them too; remove once no such vector is written.
legacy = {
    "sim.engine": ["particleCollisions", "wallCollisions", "staleEvents", "listBuilds",
                   "forcedListBuilds", "steps", "maxCollisionsInStep", "pairPredictions",
                   "predictSeconds", "listSeconds", "eventSeconds", "dissipationParticleNormal",
                   "dissipationParticleTangential", "dissipationWallNormal",
                   "dissipationWallTangential"] + [f"wallImpulse{w}{k}" for w in range(6) for k in "xyz"],
    "coupling.statistics": ["dpSum", "dpSum2", "nDp", "maxExchangeError", "statisticsStarted",
                            "dp", "bedHeight", "bedVoidFraction", "uMfBed", "uMfLayered", "nextRow"],
}


def datasets(path):
    """Every dataset of the file by its full name; legacy vectors split into named values."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                value = obj[()]
                names = legacy.get(name)
                if names and np.ndim(value) == 1 and len(value) == len(names):
                    out.update({f"{name}.{n}": value[k:k + 1] for k, n in enumerate(names)})
                else:
                    out[name] = np.asarray(value)
        f.visititems(visit)
    return out


sa, sb = (datasets(f"{c}/{t}/uniform/dpmState.h5") for c in (a, b))
if sa.keys() != sb.keys():
    bad.append(f"dpmState.h5 entries only in one run: {sorted(sa.keys() ^ sb.keys())}")
compared, ignored = 0, []
for name in sorted(sa.keys() & sb.keys()):
    x, y = sa[name], sb[name]
    if skipped.search(name):
        ignored.append(name)
        continue
    compared += 1
    if x.shape != y.shape or x.dtype != y.dtype:
        bad.append(f"{name}: shape/type {x.shape} {x.dtype} vs {y.shape} {y.dtype}")
    elif clock.search(name) and x.dtype.kind == "f":
        if not np.allclose(x, y, rtol=0, atol=1e-12):
            bad.append(f"{name}: {x} vs {y}")
    elif x.tobytes() != y.tobytes():
        bad.append(f"{name}: differs")
particles = max((len(v) for k, v in sa.items() if k.endswith(".id")), default=0)

# -- the time folder's files (fields), byte for byte
def field_numbers(path):
    """Every number of an ASCII volField's internalField, in order."""
    body = open(path).read().split("internalField", 1)[1].split("boundaryField")[0]
    body = body[body.index("(") + 1:] if "(" in body else body.split("uniform", 1)[1]
    return np.array([float(v) for v in body.replace("(", " ").replace(")", " ").replace(";", " ").split()])

files = averaged = 0
for root, _, names in os.walk(f"{a}/{t}"):
    for n in names:
        rel = os.path.relpath(os.path.join(root, n), f"{a}/{t}")
        if rel == "uniform/dpmState.h5":
            continue
        files += 1
        other = f"{b}/{t}/{rel}"
        if not os.path.isfile(other):
            bad.append(f"{t}/{rel} (missing)")
        elif rel == "uniform/time":
            # OpenFOAM's clock: its value was summed from another start (1e-12 s)
            la, lb = (open(f).read().splitlines() for f in (f"{a}/{t}/{rel}", other))
            same = len(la) == len(lb) and all(
                x == y or (x.split()[:1] == y.split()[:1] == ["value"]
                           and abs(float(x.split()[1].rstrip(";")) - float(y.split()[1].rstrip(";"))) < 1e-12)
                for x, y in zip(la, lb))
            if not same:
                bad.append(f"{t}/{rel}")
        elif re.search(r"(Mean|Prime2Mean)$", rel) and rel.count("/") == 0:
            # OpenFOAM's fieldAverage continues from its written means and averaging time,
            # not bit for bit: to rounding of the field's largest value (measured 3e-16)
            # (a variance, <x^2> - <x>^2, to rounding of the square of its mean)
            fa, fb = field_numbers(f"{a}/{t}/{rel}"), field_numbers(other)
            mean = field_numbers(f"{a}/{t}/{rel.replace('Prime2Mean', 'Mean')}")
            scale = max(np.abs(mean).max(initial=0)**(2 if "Prime2" in rel else 1), 1e-300)
            if fa.shape != fb.shape or np.abs(fa - fb).max(initial=0) > 1e-13*scale:
                bad.append(f"{t}/{rel} (fieldAverage beyond rounding)")
            averaged += 1
        elif not filecmp.cmp(f"{a}/{t}/{rel}", other, shallow=False):
            bad.append(f"{t}/{rel}")

# -- every series, row by row
series = sorted(n for n in os.listdir(f"{a}/postProcessing") if n.endswith(".dat"))
rows = 0
for name in series:
    ra = np.loadtxt(f"{a}/postProcessing/{name}", ndmin=2)
    rb = np.loadtxt(f"{b}/postProcessing/{name}", ndmin=2)
    rows += len(ra)
    if ra.shape != rb.shape or len(ra) < 2 or not np.allclose(ra[:, 0], rb[:, 0], rtol=0, atol=1e-12) \
            or ra[:, 1:].tobytes() != rb[:, 1:].tobytes():
        bad.append(f"postProcessing/{name}")

print(f"particles: {particles}; state entries compared: {compared} (bookkeeping and timings "
      f"not compared: {', '.join(ignored)}); time-folder files: {files} ({averaged} fieldAverage means to rounding); series: {len(series)} "
      f"({rows} rows)")
print(f"differing: {bad}")
# a comparison of nothing proves nothing: the state holds the particles, the time folder the
# gas fields, and the bed writes its seven series
ok = not bad and particles > 0 and files >= 5 and len(series) >= 7

# the restart's summary counts its own run: its collisions are the whole history's (those of
# the straight run, exactly) less the restored ones, and the split of its wall time adds up
import json
first = json.load(open(os.path.join(os.path.dirname(a), "summaryBeforeRestart.json")))
sr, ss = (json.load(open(f"{c}/postProcessing/summary.json")) for c in (b, a))
own = (sr["collisionsSinceFill"] == ss["collisions"] and sr["collisions"] == ss["collisions"] - first["collisions"]
       and 0 < sr["collisions"] and sr["gasSolveAndOtherWallTime"] >= 0
       and sr["eventRepredictionWallTime"] + sr["collisionWallTime"] <= sr["wallTime"])
# the coupling's split by kernel (summary keys pressureGradient.., particleForcesWallTime) adds up to
# couplingWallTime: the same five sums, printed with 17 digits (1e-12 for the last digits' round-off)
kernels = ["pressureGradient", "voidFraction", "gridWeights", "dragCoefficients", "particleForces"]
split = sum(sr[k + "WallTime"] for k in kernels)
own = own and abs(split - sr["couplingWallTime"]) <= 1e-12*sr["couplingWallTime"] and sr["couplingWallTime"] > 0 \
    and all(sr[k + "WallTime"] > 0 for k in kernels if k != "pressureGradient")
print(f"restart's summary: collisions {sr['collisions']} = {ss['collisions']} (straight run) - {first['collisions']}"
      f" (restored), since the fill {sr['collisionsSinceFill']}; gasSolveAndOtherWallTime {sr['gasSolveAndOtherWallTime']:.3g} s;"
      f" coupling {sr['couplingWallTime']:.3g} s = kernels {split:.3g} s"
      + ("" if own else ": FAIL"))
sys.exit(0 if ok and own else 1)
PY
