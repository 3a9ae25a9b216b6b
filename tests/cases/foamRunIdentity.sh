#!/usr/bin/env bash
# foamRun and the applications run one module the same way: the bubbling-bed tutorial through
# its own Allrun (foamRun, `solver hardSphere;`) against hardSphereFoam on a copy, and the
# granular-gas tutorial's Allrun (foamRun, `solver particles;`) against dpmRun. Expected:
# every text file of the runs (fields, series, cloud) byte for byte; every dataset of the
# particle state and snapshots bit for bit except wall-clock timings; summary.json equal in
# every entry but the wall-clock ones. An unknown module and a missing `solver` entry are
# refused naming the valid modules.
# shellcheck disable=SC1091
source "$(dirname "$0")/tutorialCopy.sh"
failed=0
tutorial_copy "$work/foamRun" 0.01 0.005
tutorial_copy "$work/app" 0.01 0.005
(cd "$work/foamRun" && ./Allrun 0.01 > log.Allrun 2>&1) || { echo "FAIL: Allrun"; tail -20 "$work/foamRun/log.Allrun"; exit 1; }
grep -q "Selecting solver module hardSphere" "$work/foamRun/log.foamRun" || { echo "FAIL: the Allrun did not run foamRun's hardSphere"; exit 1; }
(cd "$work/app" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL: hardSphereFoam"; tail "$work/app/log.hardSphereFoam"; exit 1; }
for t in granularGas; do
    for how in foamRun app; do cp -r "$repo/tutorials/$t" "$work/$t-$how"; (cd "$work/$t-$how" && ./Allclean > /dev/null 2>&1); done
    (cd "$work/$t-foamRun" && ./Allrun > log.Allrun 2>&1) || { echo "FAIL: $t Allrun"; tail "$work/$t-foamRun/log.Allrun"; exit 1; }
    (cd "$work/$t-app" && dpmRun > log.dpmRun 2>&1) || { echo "FAIL: $t dpmRun"; tail "$work/$t-app/log.dpmRun"; exit 1; }
done
/usr/bin/python3 - "$work" <<'PY' || failed=1
import filecmp, json, os, re, sys
import h5py, numpy as np
work = sys.argv[1]
wall = re.compile(r"(?i)(seconds|wallTime|cpuTime|perWallSecond|wallSecondsPerSimulatedSecond)$")
bad = 0
def files(root):
    out = set()
    for d, _, fs in os.walk(root):
        for f in fs:
            p = os.path.relpath(os.path.join(d, f), root)
            if not (f.startswith("log.") or p.startswith("system/controlDict")):
                out.add(p)
    return out
def flat(d, pre=""):
    o = {}
    for k, v in d.items():
        o.update(flat(v, pre + k + ".") if isinstance(v, dict) else {pre + k: v})
    return o
for a, b in (("foamRun", "app"), ("granularGas-foamRun", "granularGas-app")):
    a, b = os.path.join(work, a), os.path.join(work, b)
    fa, fb = files(a), files(b)
    for p in sorted(fa ^ fb):
        print("only in one run:", p); bad += 1
    nText = nData = nSkip = 0
    for p in sorted(fa & fb):
        x, y = os.path.join(a, p), os.path.join(b, p)
        if p.endswith(".h5"):
            with h5py.File(x, "r") as hx, h5py.File(y, "r") as hy:
                names = []
                hx.visit(lambda k: names.append(k) if isinstance(hx[k], h5py.Dataset) else None)
                for k in names:
                    if wall.search(k): nSkip += 1; continue
                    if k not in hy or np.asarray(hx[k][()]).tobytes() != np.asarray(hy[k][()]).tobytes():
                        print("differs:", p, k); bad += 1
                    nData += 1
        elif p.endswith("summary.json"):
            sx, sy = flat(json.load(open(x))), flat(json.load(open(y)))
            for k in sorted(set(sx) | set(sy)):
                if wall.search(k) or k.endswith("collisionsPerWallSecond"): nSkip += 1; continue
                if sx.get(k) != sy.get(k): print("summary differs:", p, k, sx.get(k), sy.get(k)); bad += 1
        else:
            nText += 1
            if not filecmp.cmp(x, y, shallow=False): print("differs:", p); bad += 1
    print(f"{os.path.basename(a)} vs {os.path.basename(b)}: {nText} text files byte for byte, "
          f"{nData} HDF5 datasets bit for bit, {nSkip} wall-clock entries left out")
    if nText == 0 and not os.path.basename(a).startswith("granular"):
        print("FAIL: nothing compared"); bad += 1
sys.exit(1 if bad else 0)
PY
# bad module names are refused, listing the valid ones
c="$work/foamRun"
foamDictionary -entry solver -set hardSpheres "$c/system/controlDict" > /dev/null
foamDictionary -entry endTime -set 0.02 "$c/system/controlDict" > /dev/null
(cd "$c" && foamRun > log.unknown 2>&1) && { echo "FAIL: an unknown module ran"; failed=1; }
grep -q "unknown solver module hardSpheres.*Valid modules: 2(hardSphere particles)" "$c/log.unknown" \
    && echo "unknown module: $(grep -o 'unknown solver module.*' "$c/log.unknown" | head -1)" \
    || { echo "FAIL: unknown module message"; tail -5 "$c/log.unknown"; failed=1; }
foamDictionary -entry solver -remove "$c/system/controlDict" > /dev/null
(cd "$c" && foamRun > log.missing 2>&1) && { echo "FAIL: ran without a solver entry"; failed=1; }
grep -q "names no solver module.*Modules: 2(hardSphere particles)" "$c/log.missing" \
    && echo "no solver entry: refused" || { echo "FAIL: missing solver message"; tail -5 "$c/log.missing"; failed=1; }
exit $failed
