#!/usr/bin/env bash
# The bubbling bed's cost with softSphere at three stiffnesses against hardSphere, over the
# same window of a developed bed: each model restarts from one hardSphere state (a
# hardSphere state continues as softSphere, contacts afresh) and runs `window` seconds on one
# core; the models are interleaved, `repeats` times. Stiffnesses: the Hertz-equivalent
# linear kn of the resin (E = 3 GPa, nu = 0.35: a polystyrene-type polymer; the thesis gives
# no modulus), the secant stiffness F_n/delta_max of a head-on Hertz impact of two 0.949 mm,
# 1170 kg/m3 particles at 0.3 m/s (ContactLaw::elasticMaxOverlap), and 10x, 100x, 1000x softer.
# Prints `model_quantity: value` lines (wall s per simulated s, max overlap / d, sub-steps).
# Usage: bench/softSphereBedBenchmark.sh <case with one developed time directory> [window 0.02] [repeats 2]
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
src="$(cd "$1" && pwd)"; window="${2:-0.02}"; repeats="${3:-2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
set --
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv"
export OMP_NUM_THREADS=1
t0="$(cd "$src" && ls -d [0-9]* | sort -g | tail -1)"
# Hertz (contactLaw.hpp): kh = 4/3 E* sqrt(R*), delta_max = (5/4 m* v^2/kh)^(2/5), kn = kh sqrt(delta_max)
kn="$(/usr/bin/python3 -c "
E, nu, d, rho, v = 3e9, 0.35, 0.949e-3, 1170, 0.3
from math import pi, sqrt
es = E/(2*(1 - nu*nu)); R = d/4; m = rho*pi/6*d**3/2
kh = 4/3*es*sqrt(R); dm = (1.25*m*v*v/kh)**0.4
print('%.4g' % (kh*sqrt(dm)))")"
echo "hertzEquivalentKn: $kn"
run() # name, then foamDictionary -entry/-set pairs for constant/dpmProperties
{
    local name="$1"; shift
    local c="$work/$name"
    rm -rf "$c"; mkdir -p "$c"
    cp -r "$src/constant" "$src/system" "$src/$t0" "$c/"
    rm -rf "$c/constant/polyMesh"
    (
        cd "$c"
        foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
        foamDictionary -entry endTime -set "$(/usr/bin/python3 -c "print($t0 + $window)")" system/controlDict > /dev/null
        foamDictionary -entry writeInterval -set 100 system/controlDict > /dev/null
        while [ $# -gt 0 ]; do foamDictionary -entry "$1" -set "$2" constant/dpmProperties > /dev/null; shift 2; done
        blockMesh > log.blockMesh 2>&1
        hardSphereFoam > log 2>&1 || { grep -A2 "FATAL" log | grep -v "^--" | head -3 | sed "s/^/    /"; exit 1; }
    ) || { echo "${name}_failed: 1"; return 0; }
    /usr/bin/python3 - "$name" "$c/postProcessing/summary.json" <<'PY'
import json, sys
n, s = sys.argv[1], json.load(open(sys.argv[2]))
print("%s_wallSecondsPerSimulatedSecond: %.5g" % (n, s["wallSecondsPerSimulatedSecond"]))
for k in ("model_maxOverlapFraction", "model_subSteps", "model_normalStiffness"):
    if k in s: print("%s_%s: %.5g" % (n, k, s[k]))
PY
}
soft() { run "$1" particleModel softSphere softSphereCoeffs "{ kn $2; }"; }
for r in $(seq "$repeats"); do
    echo "repeat: $r"
    run hardSphere particleModel hardSphere
    soft softHertzEquivalent "$kn"
    soft soft10xSofter "$(/usr/bin/python3 -c "print($kn/10)")"
    soft soft100xSofter "$(/usr/bin/python3 -c "print($kn/100)")"
    soft soft1000xSofter "$(/usr/bin/python3 -c "print($kn/1000)")"
done
