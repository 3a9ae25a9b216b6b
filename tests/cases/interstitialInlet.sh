#!/usr/bin/env bash
# The inlet as OpenFOAM's interstitialInletVelocity in 0/U (issue 14) against the inlet of dpmProperties: the same run, and both at once refused.
#   same     the tutorial to 0.005 s with coupling.inlet { patch inlet; superficialVelocity
#            0.9; } and 0/U's fixedValue, and with coupling.inlet { patch inlet; } and 0/U's
#            interstitialInletVelocity (inletVelocity uniform (0 0.9 0)): the same U inside,
#            p, phi, alpha and particle state, byte for byte (both set U = 0.9/alpha on the
#            patch before the gas solve), and the same superficialVelocity in the summaries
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
failed=0
prepare "$work/dict" "{ patch inlet; superficialVelocity 0.9; }"
prepare "$work/bc" "{ patch inlet; }"
interstitial "$work/bc"
for c in dict bc; do
    (cd "$work/$c" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL: $c run"; tail "$work/$c/log.hardSphereFoam"; exit 1; }
done
for f in p phi alpha alphaPhi; do
    cmp -s "$work/dict/0.005/$f" "$work/bc/0.005/$f" && echo "$f: identical" || { echo "FAIL: $f differs"; failed=1; }
done
inner() { sed -n '/^internalField/,/^boundaryField/p' "$1"; }
[ "$(inner "$work/dict/0.005/U")" = "$(inner "$work/bc/0.005/U")" ] && echo "U (internal): identical" \
    || { echo "FAIL: U differs inside"; failed=1; }
cmp -s "$work/dict/0.005/uniform/dpmState.h5" "$work/bc/0.005/uniform/dpmState.h5" && echo "particle state: identical" \
    || /usr/bin/python3 - "$work/dict/0.005/uniform/dpmState.h5" "$work/bc/0.005/uniform/dpmState.h5" <<'PY' || failed=1
import re, sys, h5py
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
skip = re.compile(r"(?i)(seconds|wallTime)$")     # wall-clock timings
bad = [k for k in a if not skip.search(k) and a[k][()].tobytes() != b[k][()].tobytes()]
print("particle state:", "identical but for timings" if not bad else f"FAIL: {bad}")
sys.exit(1 if bad else 0)
PY
/usr/bin/python3 - "$work/dict" "$work/bc" <<'PY' || failed=1
import json, sys
u = [json.load(open(f"{c}/postProcessing/summary.json"))["superficialVelocity"] for c in sys.argv[1:3]]
print(f"superficialVelocity: {u[0]} and {u[1]}")
sys.exit(0 if u[0] == u[1] == 0.9 else 1)
PY
prepare "$work/both" "{ patch inlet; superficialVelocity 0.9; }"
interstitial "$work/both"
(cd "$work/both" && hardSphereFoam > log.hardSphereFoam 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "or the patch's velocity as 0/U's interstitialInletVelocity (inlet has interstitialInletVelocity): one of them" "$work/both/log.hardSphereFoam"; then
    echo "both: refused (rc $rc)"
else
    echo "FAIL: both: rc $rc"; tail -12 "$work/both/log.hardSphereFoam"; failed=1
fi
exit $failed
