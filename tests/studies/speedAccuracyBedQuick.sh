#!/usr/bin/env bash
# studies/speedAccuracy's bubbling-bed scene and stability map, --quick, end to end: three choices of the bed
# (the reference DT 5e-5, the tutorial's 1e-4, 2e-4: a restart with another DT, which once resumed the
# particle clock at twice the time) run from the developed state and give every measure a finite error,
# the reference its own zero; every point of the stability map ran or stopped with a message, none is a
# silent bad result (each one found so far became a clear stop).
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" > /dev/null 2>&1
"$repo/studies/speedAccuracy/Allrun" --quick --scenes bubblingBed --jobs 2 --out "$work" \
    --choices "hardSphere DT 5e-5,hardSphere,hardSphere DT 2e-4" > "$work/log" 2>&1 || { echo "FAIL: run.py"; tail -20 "$work/log"; exit 1; }
/usr/bin/python3 "$repo/studies/speedAccuracy/stability.py" --quick --jobs 2 --out "$work" > "$work/stability.log" 2>&1 \
    || { echo "FAIL: stability.py"; tail -20 "$work/stability.log"; exit 1; }
cat "$work/log" "$work/stability.log"
/usr/bin/python3 - "$work" <<'PY'
import json, math, os, sys
work = sys.argv[1]
bad = []
pts = {p["choice"]: p for p in json.load(open(os.path.join(work, "speedAccuracy.json")))["points"]}
for c, p in pts.items():
    if p["status"] != "ran":
        bad.append(f"{c}: {p['status']} {p.get('message')}")
        continue
    for m, (e, u) in p["errors"].items():
        if not math.isfinite(e): bad.append(f"{c} {m}: error {e}")
ref = pts.get("hardSphere DT 5e-5", {})
if any(e != 0 for e, u in ref.get("errors", {"x": (1, 0)}).values()): bad.append("the reference is not its own zero")
if not os.path.getsize(os.path.join(work, "speedAccuracyBubblingBed.png")) > 10000: bad.append("bed figure too small")
st = json.load(open(os.path.join(work, "stabilityMap.json")))["points"]
for q in st:
    if q["status"] == "silent": bad.append(f"silent bad result: {q['plane']} {q['x']} {q['y']}: {q['message']}")
    if q["status"] == "stopped" and not q["message"]: bad.append(f"a stop without a message: {q}")
if not any(q["status"] == "stopped" for q in st): bad.append("no point of the map stopped (e = 0.5, MINCO 0 collapses)")
print("FAIL:", bad) if bad else print(f"bed quick: {len(pts)} choices, every measure finite; stability quick: {len(st)} points, no silent result")
sys.exit(1 if bad else 0)
PY
