#!/usr/bin/env bash
# studies/speedAccuracy --quick end to end: every scene x choice ran or stopped with a message, costs and
# errors written, the figure drawn; and two things the physics says: the soft-sphere gas approaches the
# hard-sphere one as it stiffens (its collision frequency error at 0.25% overlap is closer to the exact
# model's than at 4%), and a stiffer spring costs more (more sub-steps per contact).
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" > /dev/null 2>&1
"$repo/studies/speedAccuracy/Allrun" --quick --out "$work" > "$work/log" 2>&1 || { echo "FAIL: run.py"; tail -20 "$work/log"; exit 1; }
cat "$work/log"
/usr/bin/python3 - "$work" <<'PY'
import json, math, os, sys
work = sys.argv[1]
d = json.load(open(os.path.join(work, "speedAccuracy.json")))
pts = {(p["scene"], p["choice"]): p for p in d["points"]}
bad = []
if len(pts) != 27: bad.append(f"{len(pts)} points, expected 3 particle scenes x 7 choices, terminalVelocity x 4, fixedBed x 2")
for k, p in pts.items():
    if p["status"] == "ran":
        if not (p["cost"] > 0 and math.isfinite(p["error"])): bad.append(f"{k}: cost {p['cost']}, error {p['error']}")
    elif not p.get("message"): bad.append(f"{k}: stopped without a message")
ref = pts[("settlingBed", "hardSphere")]
if ref["status"] != "ran" or ref["error"] != 0: bad.append("the settling reference is not its own zero")
e = {c: pts[("enskogGas", c)]["error"] for c in ("hardSphere", "softSphere 4%", "softSphere 0.25%")}
if not abs(e["softSphere 0.25%"] - e["hardSphere"]) < abs(e["softSphere 4%"] - e["hardSphere"]):
    bad.append(f"softSphere does not approach hardSphere as it stiffens: {e}")
c = {x: pts[("enskogGas", x)]["cost"] for x in ("softSphere 4%", "softSphere 0.25%")}
if not c["softSphere 0.25%"] > c["softSphere 4%"]: bad.append(f"a stiffer spring is not dearer: {c}")
# DT 5e-3 is above the free-fall time over the 100 um sphere's diameter: refused, with the setting
tv = pts[("terminalVelocity", "hardSphere DT 5e-3")]
if tv["status"] != "stopped" or "free-fall time" not in tv.get("message", ""): bad.append(f"DT 5e-3 not refused: {tv}")
if os.path.getsize(os.path.join(work, "speedAccuracy.png")) < 10000: bad.append("figure too small")
print("FAIL:", bad) if bad else print("speedAccuracy quick: 27 points, soft spheres converge to hard spheres, costs ordered")
sys.exit(1 if bad else 0)
PY
