#!/usr/bin/env bash
# OpenFOAM's fieldAverage against the project's timeAverages on the bubbling bed (issue 14): the same means, and a clash refused.
#   same    the tutorial to 0.01 s, statistics from 0.005 s, once with diagnostics.timeAverages
#           sampled every step and once with a fieldAverage function object of the same six
#           fields: every <name>Mean at 0.01 s agrees to 1e-12 relative (the project sums and
#           divides once, fieldAverage updates a running mean: rounding only; the samples
#           are the same steps of the same run, so any other difference is a defect)
#   clash   both on for alpha: refused before the first step, naming the function object,
#           alphaMean and the keyword
set -uo pipefail
# shellcheck disable=SC1091
source "$(dirname "$0")/tutorialCopy.sh"
fields="alpha p U solidsFraction Theta Us"

# case dir: the tutorial to 0.01 s with statistics from 0.005 s
prepare() {
    tutorial_copy "$1" 0.01 0.01
    (cd "$1" && foamDictionary -entry coupling.statisticsStartTime -set 0.005 $P
     foamDictionary -entry diagnostics.sampleInterval -set 0 $P
     foamDictionary -entry diagnostics.particleOutput -set no $P
     foamDictionary -entry diagnostics.cloud -set no $P) > /dev/null
}
# case timeAverages(yes|no): adds the fieldAverage function object of $fields
withFieldAverage() {
    local items=""
    for f in $fields; do items="$items $f { mean on; prime2Mean off; base time; }"; done
    foamDictionary -entry diagnostics.timeAverages -set "$2" "$1/$P" > /dev/null
    foamDictionary -entry functions -set "{ average { type fieldAverage; libs (\"libfieldFunctionObjects.so\"); timeStart 0.005; writeControl writeTime; fields ($items); } }" "$1/system/controlDict" > /dev/null
}

failed=0
prepare "$work/own"
foamDictionary -entry diagnostics.timeAverages -set yes "$work/own/$P" > /dev/null
foamDictionary -entry functions -remove "$work/own/system/controlDict" > /dev/null
(cd "$work/own" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL: own averages run"; tail "$work/own/log.hardSphereFoam"; exit 1; }
prepare "$work/fo"
withFieldAverage "$work/fo" no
(cd "$work/fo" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL: fieldAverage run"; tail "$work/fo/log.hardSphereFoam"; exit 1; }
/usr/bin/python3 - "$work/own/0.01" "$work/fo/0.01" $fields <<'PY' || failed=1
import re, sys
def values(path):
    """(cells, every number of internalField in order) of an ASCII volField."""
    body = open(path).read().split("internalField", 1)[1].split("boundaryField")[0].strip().rstrip(";")
    m = re.match(r"\s*nonuniform\s+List<\w+>\s*(\d+)\s*\(", body)
    return int(m.group(1)), [float(v) for v in body[m.end():].rsplit(")", 1)[0].replace("(", " ").replace(")", " ").split()]
own, fo, names = sys.argv[1], sys.argv[2], sys.argv[3:]
bad = 0
for f in names:
    (n1, a), (n2, b) = values(f"{own}/{f}Mean"), values(f"{fo}/{f}Mean")
    scale = max(abs(x) for x in a) or 1.0
    d = max(abs(x - y) for x, y in zip(a, b)) / scale
    ok = n1 == n2 and len(a) == len(b) and d <= 1e-12 and scale > 0
    print(f"{f}Mean: {n1} cells, largest difference {d:.2e} of the largest |mean| {scale:.4g}: {'ok' if ok else 'FAIL'}")
    bad += not ok
sys.exit(bad)
PY

prepare "$work/clash"
withFieldAverage "$work/clash" yes
(cd "$work/clash" && hardSphereFoam > log.hardSphereFoam 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "fieldAverage function object average in system/controlDict averages alpha into alphaMean, which diagnostics.timeAverages" "$work/clash/log.hardSphereFoam"
then
    echo "clash: refused (rc $rc): $(grep -m1 'averages alpha' "$work/clash/log.hardSphereFoam")"
else
    echo "FAIL: clash: rc $rc"; tail -15 "$work/clash/log.hardSphereFoam"; failed=1
fi
exit $failed
