#!/usr/bin/env bash
# Each study's pipeline end to end on a few hundred steps: one cell of flowStructureMap (10 bar, the 80 cm
# bed), of dragLaws (KochHill, 6 u_mf), of jets (the permanent jet, a regime cell), glassBeads and the riser from the fill to 0.02-0.03 s, then
# each compare step's table naming the cell, with its measures finite (jets: its statements judged). The
# cells run in a temporary folder (RUNS, OUT), not the study's runs/.
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
failed=0
run() {  # study cell
    if ! RUNS="$work/$1" OUT="$work/$1-table" END=0.02 FROM=0 WINDOW=0.01 "$repo/studies/$1/Allrun" "$2" \
            > "$work/$1.log" 2>&1; then
        echo "FAIL: studies/$1/Allrun $2"; tail -20 "$work/$1.log"; failed=1; return
    fi
    /usr/bin/python3 - "$work/$1-table.csv" "$2" <<'PY' || failed=1
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["cell"] == sys.argv[2]]
# the tracers' correlations need more than 0.02 s of samples; every other measure is finite
bad = [r for r in rows if not math.isfinite(float(r["ours"])) and not r.get("measure", "").startswith("pearson")]
print(f"{sys.argv[2]}: {len(rows)} rows in {sys.argv[1].split('/')[-1]}, {len(bad)} not finite",
      "" if rows and not bad else "FAIL")
sys.exit(0 if rows and not bad else 1)
PY
}
run flowStructureMap 10bar-chi
run dragLaws KochHill-6umf-chi
# jets: written every 0.01 s so that the time averages have windows; with a regime cell (Table 5.2), whose
# row of the regime table must hold a finite dp/W
if RUNS="$work/jets" OUT="$work/jets-table" END=0.03 FROM=0 WINDOW=0.01 WRITE_INTERVAL=0.01 \
        "$repo/studies/jets/Allrun" permanentJet regime21bar-u0.25 > "$work/jets.log" 2>&1; then
    /usr/bin/python3 - "$work/jets-table-statements.csv" "$work/jets-table.md" <<'PY' || failed=1
import csv, math, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
judged = [r for r in rows if r["cell"] == "permanentJet" and r["verdict"] in ("holds", "differs")]
print(f"permanentJet: {len(judged)} of {len(rows)} statements judged", "" if len(judged) == 2 else "FAIL")
m = re.search(r"^\| 21 \| 0.25 \| - \| [^|]* \| ([^ ]+) ", open(sys.argv[2]).read(), re.M)
regime = m is not None and math.isfinite(float(m.group(1)))
print(f"regime21bar-u0.25: dp/W {m.group(1) if m else 'missing'}", "" if regime else "FAIL")
sys.exit(0 if len(judged) == 2 and regime else 1)
PY
else
    echo "FAIL: studies/jets/Allrun permanentJet"; tail -20 "$work/jets.log"; failed=1
fi
# glassBeads: u_mf against its table's 1.77 m/s (Ergun at eps_mf 0.4: 1.738, within 2%)
if RUNS="$work/gb" OUT="$work/gb-table" END=0.03 FROM=0 WINDOW=0.01 WRITE_INTERVAL=0.01 \
        "$repo/studies/glassBeads/Allrun" > "$work/gb.log" 2>&1; then
    /usr/bin/python3 - "$work/gb-table-statements.csv" <<'PY' || failed=1
import csv, sys
r = [x for x in csv.DictReader(open(sys.argv[1])) if x["measure"] == "uMf"][0]
ok = abs(float(r["ours"])/1.77 - 1) < 0.02
print(f"glassBeads: u_mf {float(r['ours']):.4g} m/s against the table's 1.77", "" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
else
    echo "FAIL: studies/glassBeads/Allrun"; tail -20 "$work/gb.log"; failed=1
fi
# riser: the feed's measured solids flux against the set 25 kg/m2s (5,150 particles a second through the
# 8 cm x 0.877 d face: within 2%, the count over 0.03 s is 150 particles; measured 24.9)
if RUNS="$work/riser" OUT="$work/riser-table" END=0.03 FROM=0 WRITE_INTERVAL=0.01 \
        "$repo/studies/riser/Allrun" 1 > "$work/riser.log" 2>&1; then
    row=$(grep "^| run1 " "$work/riser-table.md")
    measured=$(echo "$row" | sed -E 's/^\| run1 \| [^|]* \| 25 \(([0-9.]+)\).*/\1/')
    if awk -v m="$measured" 'BEGIN {exit !(m > 24.5 && m < 25.5)}'; then echo "riser: feed $measured kg/m2s (set 25)"
    else echo "FAIL: riser feed $measured kg/m2s (set 25): $row"; failed=1; fi
else
    echo "FAIL: studies/riser/Allrun 1"; tail -20 "$work/riser.log"; failed=1
fi
exit $failed
