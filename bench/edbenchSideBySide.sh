#!/usr/bin/env bash
# Our event engine beside the plain reference engine edbench (../shared/peers/edbench), interleaved in one run.
#
#   bench/edbenchSideBySide.sh [repeats] [collisions per particle]      (defaults 3 and 50)
#
# Builds edbench's one-event-per-particle variant (SCHED=1, DIM=2 and 3) with g++ -O3 into
# build/bench/edbench/, then for each repeat runs every case with ours (build/bench/collisionBenchmark
# case ...) and edbench one after the other, one core each (OMP_NUM_THREADS=1). Prints name: value
# lines: collisions per wall second of each engine (min and median of the repeats) and the ratio
# ours/edbench of the medians. Both are periodic elastic monodisperse systems of N = 16,000 (edbench:
# 128 x 125 disks, 25^3 spheres) at the same solids fraction; ours steps DT (about one collision per
# particle per step) and re-predicts every event each step, as the coupled solver does.
# BASELINE_BENCH=<another build's collisionBenchmark, one with the `case` form> adds that build
# of ours (another commit), printed as baseline_*, with the ratio ours/baseline.
# Run it on a quiet machine (load below 1): the figures are wall times.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
perParticle=${2:-50}
edSource=${EDBENCH:-../shared/peers/edbench}
ours=build/bench/collisionBenchmark
[ -x "$ours" ] || { echo "no $ours: run ./Allwmake first" >&2; exit 1; }
[ -f "$edSource/ed.cpp" ] || { echo "no edbench at $edSource (set EDBENCH)" >&2; exit 1; }
mkdir -p build/bench/edbench
for dim in 2 3; do
    exe=build/bench/edbench/ed_s1_d$dim
    [ "$exe" -nt "$edSource/ed.cpp" ] || g++ -O3 -DSCHED=1 -DDIM=$dim "$edSource/ed.cpp" -o "$exe"
done
export OMP_NUM_THREADS=1
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

# name dimension phi skin/d (ours: the best of bench/skinScan.sh per density, 2026-12-22,
# docs/benchmarks.md; before, 0.7, 0.4, 0.5 and 0.3)
cases="disks_phi0.5 2 0.5 1.1
disks_phi0.7 2 0.7 0.8
spheres3D_phi0.3 3 0.3 0.7
spheres3D_phi0.5 3 0.5 0.6"

declare -A oursRates edRates baseRates
for ((r = 1; r <= repeats; ++r)); do
    while read -r name dim phi skin; do
        o=$("$ours" case "$dim" "$phi" 16000 "$skin" "$perParticle" | sed -n 's/^collisionsPerSecond: //p')
        e=$(build/bench/edbench/ed_s1_d$dim "$phi" 16000 20 "$perParticle" "$r" | sed -n 's/.*-> \([^ ]*\) coll\/s.*/\1/p')
        if [ -n "${BASELINE_BENCH:-}" ]; then
            b=$("$BASELINE_BENCH" case "$dim" "$phi" 16000 "$skin" "$perParticle" \
                | sed -n 's/^collisionsPerSecond: //p')
            baseRates[$name]="${baseRates[$name]:-} $b"
            echo "repeat $r $name: baseline $b" >&2
        fi
        oursRates[$name]="${oursRates[$name]:-} $o"
        edRates[$name]="${edRates[$name]:-} $e"
        echo "repeat $r $name: ours $o edbench $e" >&2
    done <<< "$cases"
done
while read -r name dim phi skin; do
    /usr/bin/python3 - "$name" "${oursRates[$name]}" "${edRates[$name]}" "${baseRates[$name]:-}" <<'PY'
import statistics, sys
name, ours, ed = sys.argv[1], [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
base = [float(x) for x in sys.argv[4].split()]
if base:
    print(f"baseline_{name}_min: {min(base):.4g}\nbaseline_{name}_median: {statistics.median(base):.4g}")
    print(f"ratio_{name}_oursOverBaseline_medians: {statistics.median(ours)/statistics.median(base):.3f}")
print(f"ours_{name}_min: {min(ours):.4g}\nours_{name}_median: {statistics.median(ours):.4g}")
print(f"edbench_{name}_min: {min(ed):.4g}\nedbench_{name}_median: {statistics.median(ed):.4g}")
print(f"ratio_{name}_medians: {statistics.median(ours)/statistics.median(ed):.3f}")
PY
done <<< "$cases"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
