#!/usr/bin/env bash
# The neighbour-list skin against speed: collisions per wall second of our engine for each skin, interleaved.
#
#   bench/skinScan.sh [repeats] [collisions per particle] [cases]      (defaults 3, 50, the four below)
#
# cases: lines "name dimension phi skin skin ..." (skins in diameters), N = 16,000 periodic elastic,
# one core (OMP_NUM_THREADS=1). Each repeat runs every (case, skin) once, so drift of a shared
# machine touches all alike. Prints name: value lines, the median and min per skin and the best
# skin per case (by median). Run it on a quiet machine (load below 1).
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
perParticle=${2:-50}
cases=${3:-"disks_phi0.5 2 0.5 0.5 0.7 0.9 1.1 1.3
disks_phi0.7 2 0.7 0.4 0.6 0.8 1.0 1.2
spheres3D_phi0.3 3 0.3 0.5 0.7 0.9 1.1
spheres3D_phi0.5 3 0.5 0.3 0.45 0.6 0.75 0.9"}
ours=build/bench/collisionBenchmark
[ -x "$ours" ] || { echo "no $ours: run ./Allwmake first" >&2; exit 1; }
export OMP_NUM_THREADS=1
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A rates
for ((r = 1; r <= repeats; ++r)); do
    while read -r name dim phi skins; do
        for s in $skins; do
            o=$("$ours" case "$dim" "$phi" 16000 "$s" "$perParticle" | sed -n 's/^collisionsPerSecond: //p')
            rates[$name/$s]="${rates[$name/$s]:-} $o"
        done
    done <<< "$cases"
done
while read -r name dim phi skins; do
    args=()
    for s in $skins; do args+=("$s=${rates[$name/$s]}"); done
    /usr/bin/python3 - "$name" "${args[@]}" <<'PY'
import statistics, sys
name, best = sys.argv[1], None
for a in sys.argv[2:]:
    skin, values = a.split("=")
    v = [float(x) for x in values.split()]
    med = statistics.median(v)
    print(f"{name}_skin{skin}_median: {med:.4g}\n{name}_skin{skin}_min: {min(v):.4g}")
    if best is None or med > best[1]: best = (skin, med)
print(f"{name}_bestSkin: {best[0]}")
PY
done <<< "$cases"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
