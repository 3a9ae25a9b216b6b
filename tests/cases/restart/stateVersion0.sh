#!/usr/bin/env bash
# A state file of format version 0 keeps loading: stateVersion0/ is a 2,000-particle
# bubbling bed run by the build of commit 99c97f2 (positional state arrays, no
# format.version) to 0.02 s with a write at 0.01 s. This build restarts from its 0.01
# directory and must reach, at 0.02 s, the old build's own result bit for bit
# (expected-0.02.json: SHA-256 of the particle arrays and of the gas fields' values, and
# the collision counts), and say in the log that it read format version 0.
set -uo pipefail
repo="$(cd "$(dirname "$0")/../../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
cp -r "$repo/tests/cases/restart/stateVersion0" "$work/case"
cd "$work/case" || exit 1
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
hardSphereFoam > log 2>&1 || { tail -20 log; exit 1; }
grep -q "has format version 0" log || { echo "FAIL: the log does not say it read format version 0"; exit 1; }
/usr/bin/python3 - expected-0.02.json <<'PY'
import hashlib, json, sys, h5py
ref = json.load(open(sys.argv[1]))
f = h5py.File("0.02/uniform/dpmState.h5", "r")
bad = []
for k, want in ref.items():
    if k.startswith("sim."):
        got = hashlib.sha256(f[k][()].astype("<f8").tobytes()).hexdigest()
    elif k in ("particleCollisions", "wallCollisions"):
        got = int(f["sim.model.engine." + k][()][0])
    else:
        s = open(f"0.02/{k}").read()
        got = hashlib.sha256(s[s.index("internalField"):].encode()).hexdigest()
    if got != want: bad.append(f"{k}: {got} (the version-0 build: {want})")
print("\n".join(bad) if bad else f"{len(ref)} arrays, fields and counts at 0.02 s equal the version-0 build's")
sys.exit(1 if bad else 0)
PY
