#!/usr/bin/env bash
# Soak of tutorials/bubblingBed (issue 11): the shipped case (writes every 0.5 s, purgeWrite
# 2) runs for `seconds` of wall time (default 3600) with its resident memory sampled every
# 30 s, then gets SIGTERM. It must stop cleanly (exit 143, a complete restart point,
# "stopped": "signal"), its memory must not grow after the start-up plug (last sample within
# 5% of the one at a sixth of the run: measured 75.5 MiB flat from minute 6.5 to 60), and
# the budgets must stay closed: energy closure below 1e-9 of the budget (measured 7.7e-11),
# momentum exchange below 1e-12 (measured 1.6e-14). With HSF_KEEP_CASE=<folder> the case
# and rss.dat are kept (docs/soak/ holds the 2026-12-17 run).
set -uo pipefail
seconds="${1:-3600}"
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap '[ -n "${HSF_KEEP_CASE:-}" ] && { rm -rf "$HSF_KEEP_CASE"; cp -r "$work" "$HSF_KEEP_CASE"; }; rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
cp -r "$repo/tutorials/bubblingBed" "$work/case"
cd "$work/case" || exit 1
./Allclean > /dev/null 2>&1
foamDictionary -entry writeInterval -set 0.5 system/controlDict > /dev/null
foamDictionary -entry purgeWrite -set 2 system/controlDict > /dev/null
foamDictionary -entry endTime -set 1000 system/controlDict > /dev/null
blockMesh > log.blockMesh 2>&1 || exit 1
hardSphereFoam > log.hardSphereFoam 2>&1 &
pid=$!
echo "elapsed_s rss_kB" > ../rss.dat
start=$(date +%s)
while kill -0 "$pid" 2> /dev/null; do
    elapsed=$(( $(date +%s) - start ))
    rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null)
    [ -n "$rss" ] && echo "$elapsed $rss" >> ../rss.dat
    [ "$elapsed" -ge "$seconds" ] && kill -TERM "$pid"
    sleep 30
done
wait "$pid"; rc=$?
/usr/bin/python3 - "$rc" ../rss.dat postProcessing/summary.json "$seconds" <<'PY'
import json, sys
rc, rssFile, summary, seconds = int(sys.argv[1]), sys.argv[2], sys.argv[3], float(sys.argv[4])
rows = [l.split() for l in open(rssFile) if not l.startswith("e")]
s = json.load(open(summary))
bad = []
if rc != 143: bad.append(f"exit {rc}, expected 143 (SIGTERM)")
if s.get("stopped") != "signal": bad.append("summary.json not marked stopped by a signal")
early = [int(r[1]) for r in rows if float(r[0]) >= seconds/6]
if early and int(rows[-1][1]) > 1.05*early[0]: bad.append(f"RSS grew from {early[0]} to {rows[-1][1]} kB")
if abs(s["energy_maxClosureError"]) > 1e-9: bad.append(f"energy closure {s['energy_maxClosureError']}")
if s["maxMomentumExchangeRelativeError"] > 1e-12: bad.append(f"momentum exchange {s['maxMomentumExchangeRelativeError']}")
print(f"soak: {s['simulatedTime']} s simulated, {s['collisions']} collisions, RSS {rows[-1][1]} kB at the end, "
      f"closure {s['energy_maxClosureError']:.3g}, exchange {s['maxMomentumExchangeRelativeError']:.3g}")
print("\n".join("FAIL " + b for b in bad) if bad else "ok")
sys.exit(1 if bad else 0)
PY
