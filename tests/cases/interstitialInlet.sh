#!/usr/bin/env bash
# The inlet as a boundary condition in 0/U (issue 14) against the inlet of dpmProperties: the same run, and both at once refused.
#   same     the tutorial to 0.005 s with coupling.inlet { patch inlet; superficialVelocity
#            0.9; } and 0/U's fixedValue, and with coupling.inlet { patch inlet; } and 0/U's
#            interstitialInletVelocity (inletVelocity uniform (0 0.9 0)): the same U inside,
#            p, phi, alpha and particle state, byte for byte (both set U = 0.9/alpha on the
#            patch before the gas solve), and the same superficialVelocity in the summaries
#   ramp     the same with a ramp in multiples of u_mf, uMfMultiple table ((0 2) (0.005 3)),
#            in dpmProperties and as 0/U's superficialInletVelocity (the project's condition:
#            U = -n u_s(t)/eps, a Function1 of time in m/s or times u_mf); the written U keeps
#            the condition with its entries (foamDictionary reads them)
#   both     the velocity in dpmProperties and the condition in 0/U: refused, naming both
set -uo pipefail
# shellcheck disable=SC1091
source "$(dirname "$0")/tutorialCopy.sh"
prepare() {  # case inlet-dictionary
    tutorial_copy "$1" 0.005 0.005
    foamDictionary -entry coupling.inlet -set "$2" "$1/$P" > /dev/null
}
interstitial() {
    foamDictionary -entry boundaryField.inlet -set \
        "{ type interstitialInletVelocity; inletVelocity uniform (0 0.9 0); alpha alpha; value uniform (0 0 0); }" \
        "$1/0/U" > /dev/null
}
superficialBC() {  # case Function1-entry
    foamDictionary -entry boundaryField.inlet -set \
        "{ type superficialInletVelocity; $2; value uniform (0 0 0); }" "$1/0/U" > /dev/null
}
same() {  # case-a case-b expected-superficialVelocity-at-the-end
    local a="$work/$1" b="$work/$2" c
    for c in "$a" "$b"; do
        (cd "$c" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL: ${c##*/} run"; tail "$c/log.hardSphereFoam"; exit 1; }
    done
    for f in p phi alpha alphaPhi; do
        cmp -s "$a/0.005/$f" "$b/0.005/$f" && echo "$1/$2 $f: identical" || { echo "FAIL: $1/$2 $f differs"; failed=1; }
    done
    inner() { sed -n '/^internalField/,/^boundaryField/p' "$1"; }
    [ "$(inner "$a/0.005/U")" = "$(inner "$b/0.005/U")" ] && echo "$1/$2 U (internal): identical" \
        || { echo "FAIL: $1/$2 U differs inside"; failed=1; }
    cmp -s "$a/0.005/uniform/dpmState.h5" "$b/0.005/uniform/dpmState.h5" && echo "$1/$2 particle state: identical" \
        || /usr/bin/python3 - "$a/0.005/uniform/dpmState.h5" "$b/0.005/uniform/dpmState.h5" <<'PY' || failed=1
import re, sys, h5py
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
skip = re.compile(r"(?i)(seconds|wallTime|cpuTime)$")     # wall-clock and CPU timings
bad = [k for k in a if not skip.search(k) and a[k][()].tobytes() != b[k][()].tobytes()]
print("particle state:", "identical but for timings" if not bad else f"FAIL: {bad}")
sys.exit(1 if bad else 0)
PY
    /usr/bin/python3 - "$a" "$b" "$3" <<'PY' || failed=1
import json, sys
u = [json.load(open(f"{c}/postProcessing/summary.json"))["superficialVelocity"] for c in sys.argv[1:3]]
print(f"superficialVelocity: {u[0]} and {u[1]} (expected {sys.argv[3]}, to 1e-5)")
sys.exit(0 if u[0] == u[1] and abs(u[0] - float(sys.argv[3])) < 1e-5*u[0] else 1)  # u_mf as the log prints it, 6 digits
PY
}
failed=0
prepare "$work/dict" "{ patch inlet; superficialVelocity 0.9; }"
prepare "$work/bc" "{ patch inlet; }"
interstitial "$work/bc"
same dict bc 0.9
ramp="uMfMultiple table ((0 2) (0.005 3))"
prepare "$work/rampDict" "{ patch inlet; $ramp; }"
prepare "$work/rampBC" "{ patch inlet; }"
superficialBC "$work/rampBC" "$ramp"
# 3 u_mf at the end: the code's u_mf (Ergun) as the run prints it
umf=$(grep -o "u_mf (Ergun force balance) = [0-9.e-]*" "$work/dict/log.hardSphereFoam" | head -1 | awk '{print $NF}')
same rampDict rampBC "$(/usr/bin/python3 -c "print(3*$umf)")"
written=$(foamDictionary -entry boundaryField.inlet.type -value "$work/rampBC/0.005/U" 2> /dev/null)
multiple=$(foamDictionary -entry boundaryField.inlet.uMfMultiple "$work/rampBC/0.005/U" 2> /dev/null)
[ "$written" = superficialInletVelocity ] && [ -n "$multiple" ] && echo "written 0.005/U: $written, $multiple" \
    || { echo "FAIL: the written U lost the condition ($written, $multiple)"; failed=1; }
prepare "$work/both" "{ patch inlet; superficialVelocity 0.9; }"
interstitial "$work/both"
(cd "$work/both" && hardSphereFoam > log.hardSphereFoam 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "or the patch's velocity in 0/U as interstitialInletVelocity or superficialInletVelocity (inlet has interstitialInletVelocity): one of them" "$work/both/log.hardSphereFoam"; then
    echo "both: refused (rc $rc)"
else
    echo "FAIL: both: rc $rc"; tail -12 "$work/both/log.hardSphereFoam"; failed=1
fi
exit $failed
