#!/usr/bin/env bash
# Faults of a restart, each on a copy of one short bubbling-bed run (0 -> 0.004 s, writes at
# 0.002 and 0.004): every case asserts the exit status, the message, and that the earlier
# output (postProcessing/: every .dat series, summary.json, the particle series) is
# byte-identical afterwards where the run must not touch it.
#   incompleteLatest    0.004 holds only dpmState.h5.tmp (a kill while saving): latestTime
#                       skips it with a warning naming it and restarts from 0.002; the
#                       series it writes again are those of the first run, row for row
#   incompleteExplicit  the same with startTime 0.004: refused, naming what it lacks
#   killedBeforeTime    0.006 holds only alpha, no uniform/time (a kill before the time's
#                       write began, as CI once met): latestTime skips it, naming U and p,
#                       and starts from 0.004 (nothing to do there: output intact)
#   missingAlpha        0.004 without alpha (startTime 0.004): refused, never defaulted
#   missingAlphaPhi     0.004 without alphaPhi (startTime 0.004): refused
#   copiedState         0.002's state copied into 0.004: refused, naming both times
#   endBeforeStart      endTime 0.003 from 0.004: refused
#   nothingToDo         endTime 0.004 from 0.004: exit 0, "Nothing to do", nothing touched
#   probeOnRestart      a probe outside the mesh on the restart: refused, series intact
#   sigterm             SIGTERM during a restart: the step ends, a complete restart point
#                       and the summary ("stopped": "signal") are written, exit 128+15; a
#                       restart from it runs on
#   doubleSignal        SIGTERM then SIGINT: the process ends at once on the second (exit
#                       130 or 143, no "Stopped by")
#   kill9               kill -9 at three moments of a run that writes every step (so the
#                       kill lands in or between writes): each time a restart with
#                       latestTime runs on from the latest complete time directory and
#                       names any incomplete one it skips
set -uo pipefail
repo="$(cd "$(dirname "$0")/../../.." && pwd)"
work="$(mktemp -d)"
trap '[ -n "${HSF_KEEP_CASE:-}" ] && { rm -rf "$HSF_KEEP_CASE"; cp -r "$work" "$HSF_KEEP_CASE"; }; rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
only="${1:-}"
base="$work/base"
cp -r "$repo/tutorials/bubblingBed" "$base"
(cd "$base" && ./Allclean) > /dev/null 2>&1 || exit 1
foamDictionary -entry writeInterval -set 0.002 "$base/system/controlDict" > /dev/null || exit 1
(cd "$base" && ./Allrun 0.004) > "$base/log.Allrun" 2>&1 || { tail -30 "$base/log.Allrun"; exit 1; }
rm -f "$base/log.hardSphereFoam"
failed=0

fingerprint() {  # case: checksums of everything under postProcessing/
    (cd "$1/postProcessing" && find . -type f -print0 | sort -z | xargs -0 sha256sum)
}
set_entry() {  # case file entry value
    foamDictionary -entry "$3" -set "$4" "$1/$2" > /dev/null || exit 1
}
# scenario name expectRc 'log regex' intact(yes|no) -- run in $c after the setup ($setup)
scenario() {
    local name="$1" want="$2" re="$3" intact="$4" setup="$5"
    [ -n "$only" ] && [ "$only" != "$name" ] && return
    local c="$work/$name"
    cp -r "$base" "$c"
    set_entry "$c" system/controlDict startFrom latestTime
    (cd "$c" && eval "$setup") || { echo "FAIL $name: setup"; failed=$((failed + 1)); return; }
    local before; before="$(fingerprint "$c")"
    (cd "$c" && hardSphereFoam > log.hardSphereFoam 2>&1); local rc=$?
    local ok=1
    [ "$rc" = "$want" ] || { echo "FAIL $name: exit $rc, expected $want"; ok=0; }
    grep -Eq "$re" "$c/log.hardSphereFoam" || { echo "FAIL $name: the log lacks /$re/"; ok=0; }
    if [ "$intact" = yes ] && [ "$(fingerprint "$c")" != "$before" ]; then
        echo "FAIL $name: postProcessing/ changed"; ok=0
    fi
    if [ $ok = 1 ]; then echo "ok   $name (exit $rc)"; else failed=$((failed + 1)); tail -15 "$c/log.hardSphereFoam"; fi
}

scenario incompleteLatest 0 "skipping time directory 0.004, not a complete restart point \(it lacks .*dpmState.h5 \(only its .tmp\)" no \
    'mv 0.004/uniform/dpmState.h5 0.004/uniform/dpmState.h5.tmp'
if [ -z "$only" ] || [ "$only" = incompleteLatest ]; then
    # restarted from 0.002, it wrote 0.004 again: the series are the first run's, row for row
    grep -q "Restarted the particles from .*0.002/uniform/dpmState.h5" "$work/incompleteLatest/log.hardSphereFoam" \
        || { echo "FAIL incompleteLatest: not restarted from 0.002"; failed=$((failed + 1)); }
    /usr/bin/python3 - "$base" "$work/incompleteLatest" <<'PY' || failed=$((failed + 1))
import os, sys
import numpy as np
a, b = sys.argv[1:3]
bad = []
for n in sorted(os.listdir(f"{a}/postProcessing")):
    if n.endswith(".dat"):
        ra, rb = (np.loadtxt(f"{c}/postProcessing/{n}", ndmin=2) for c in (a, b))
        if ra.shape != rb.shape or not np.allclose(ra[:, 0], rb[:, 0], rtol=0, atol=1e-12) \
                or ra[:, 1:].tobytes() != rb[:, 1:].tobytes():
            bad.append(n)
print("ok   incompleteLatest: series as the first run's" if not bad else f"FAIL incompleteLatest: series differ: {bad}")
sys.exit(1 if bad else 0)
PY
fi
scenario incompleteExplicit 1 "time directory 0.004 of .* \(startFrom startTime in system/controlDict\) is not a complete restart point: it lacks .*dpmState.h5 \(only its .tmp\)" yes \
    'mv 0.004/uniform/dpmState.h5 0.004/uniform/dpmState.h5.tmp && set_entry . system/controlDict startFrom startTime && set_entry . system/controlDict startTime 0.004'
scenario killedBeforeTime 0 "skipping time directory 0.006, not a complete restart point \(it lacks 2\(U p\)\)" yes \
    'mkdir 0.006 && cp 0.004/alpha 0.006/'
scenario missingAlpha 1 "is not a complete restart point: it lacks 1\(alpha\)" yes \
    'rm 0.004/alpha && set_entry . system/controlDict startFrom startTime && set_entry . system/controlDict startTime 0.004'
scenario missingAlphaPhi 1 "is not a complete restart point: it lacks 1\(alphaPhi\)" yes \
    'rm 0.004/alphaPhi && set_entry . system/controlDict startFrom startTime && set_entry . system/controlDict startTime 0.004'
scenario copiedState 1 "was saved at t = 0.002 s, not at its directory's time 0.004 s" yes \
    'cp 0.002/uniform/dpmState.h5 0.004/uniform/dpmState.h5 && set_entry . system/controlDict endTime 0.006'
scenario endBeforeStart 1 "endTime 0.003 in system/controlDict is before the start time 0.004" yes \
    'set_entry . system/controlDict endTime 0.003'
scenario nothingToDo 0 "Nothing to do: the run starts at its endTime 0.004" yes ':'
scenario probeOnRestart 1 "probe 0 at .* is outside the mesh" yes \
    'set_entry . system/controlDict endTime 0.006 && set_entry . constant/dpmProperties diagnostics/probes "((0.05 0.5 0))"'

# SIGTERM in the middle of a restarted run: wait for a few steps, then one signal (or two)
signalled() {  # name signals
    local name="$1" n="$2"
    [ -n "$only" ] && [ "$only" != "$name" ] && return 0
    local c="$work/$name"
    cp -r "$base" "$c"
    set_entry "$c" system/controlDict startFrom latestTime
    set_entry "$c" system/controlDict endTime 1
    (cd "$c" && exec hardSphereFoam > log.hardSphereFoam 2>&1) &
    local pid=$!
    for _ in $(seq 600); do grep -q "^Time = 0.0045" "$c/log.hardSphereFoam" 2>/dev/null && break; sleep 0.1; done
    kill -TERM "$pid"
    # a second signal right after: SIGINT, since a second SIGTERM still pending when the first
    # is handled merges with it (standard signals are not queued) and a pause could let the
    # first finish its restart point; the process ends on whichever comes second
    [ "$n" = 2 ] && kill -INT "$pid"
    wait "$pid"; local rc=$?
    echo "$rc"
}
if [ -z "$only" ] || [ "$only" = sigterm ]; then
    rc="$(signalled sigterm 1)"
    c="$work/sigterm"
    t="$(sed -n 's/^Stopped by SIGTERM at t = \([0-9.e-]*\) s.*/\1/p' "$c/log.hardSphereFoam")"
    ok=1
    [ "$rc" = 143 ] || { echo "FAIL sigterm: exit $rc, expected 143"; ok=0; }
    [ -n "$t" ] && [ -f "$c/$t/uniform/dpmState.h5" ] && [ -f "$c/$t/alphaPhi" ] && [ -f "$c/$t/U" ] \
        || { echo "FAIL sigterm: no complete restart point at '$t'"; ok=0; }
    grep -q '"stopped": "signal"' "$c/postProcessing/summary.json" || { echo "FAIL sigterm: summary not marked"; ok=0; }
    # it is a restart point: a restart from it runs one more step
    set_entry "$c" system/controlDict endTime "$(python3 -c "print($t + 1e-4)")"
    (cd "$c" && hardSphereFoam > log.hardSphereFoam.2 2>&1) || { echo "FAIL sigterm: the restart from $t failed"; ok=0; }
    grep -q "Restarted the particles from .*/$t/uniform/dpmState.h5" "$c/log.hardSphereFoam.2" \
        || { echo "FAIL sigterm: not restarted from $t"; ok=0; }
    if [ $ok = 1 ]; then echo "ok   sigterm (exit $rc, restart point $t)"; else failed=$((failed + 1)); tail -15 "$c/log.hardSphereFoam"; fi
fi
if [ -z "$only" ] || [ "$only" = doubleSignal ]; then
    rc="$(signalled doubleSignal 2)"
    if { [ "$rc" = 143 ] || [ "$rc" = 130 ]; } && ! grep -q "Stopped by" "$work/doubleSignal/log.hardSphereFoam"; then
        echo "ok   doubleSignal (exit $rc, ended at once)"
    else
        echo "FAIL doubleSignal: exit $rc"; failed=$((failed + 1)); tail -5 "$work/doubleSignal/log.hardSphereFoam"
    fi
fi
if [ -z "$only" ] || [ "$only" = kill9 ]; then
    for delay in 0 0.07 0.19; do
        c="$work/kill9-$delay"
        cp -r "$base" "$c"
        set_entry "$c" system/controlDict startFrom latestTime
        set_entry "$c" system/controlDict endTime 1
        set_entry "$c" system/controlDict writeInterval 1e-4
        (cd "$c" && exec hardSphereFoam > log.hardSphereFoam 2>&1) &
        pid=$!
        for _ in $(seq 600); do grep -q "^Time = 0.0046" "$c/log.hardSphereFoam" 2>/dev/null && break; sleep 0.1; done
        sleep "$delay"
        kill -KILL "$pid"; wait "$pid" 2> /dev/null
        # the latest directory that holds the state and every gas field
        good="$(cd "$c" && for t in $(ls -d 0.0* | sort -g); do
            [ -f "$t/uniform/dpmState.h5" ] && [ -f "$t/U" ] && [ -f "$t/p" ] && [ -f "$t/phi" ] \
                && [ -f "$t/alpha" ] && [ -f "$t/alphaPhi" ] && echo "$t"; done | tail -1)"
        latest="$(cd "$c" && ls -d 0.0* | sort -g | tail -1)"
        set_entry "$c" system/controlDict endTime "$(python3 -c "print($latest + 2e-4)")"
        (cd "$c" && hardSphereFoam > log.hardSphereFoam.2 2>&1); rc=$?
        ok=1
        [ "$rc" = 0 ] || { echo "FAIL kill9 ($delay s): the restart exited $rc"; ok=0; }
        grep -q "Restarted the particles from .*/$good/uniform/dpmState.h5" "$c/log.hardSphereFoam.2" \
            || { echo "FAIL kill9 ($delay s): not restarted from $good, the latest complete time"; ok=0; }
        if [ "$good" != "$latest" ]; then
            grep -q "skipping time directory $latest" "$c/log.hardSphereFoam.2" \
                || { echo "FAIL kill9 ($delay s): the incomplete $latest is not named"; ok=0; }
        fi
        if [ $ok = 1 ]; then echo "ok   kill9 ($delay s after 0.0046: latest $latest, restarted from $good)"
        else failed=$((failed + 1)); tail -15 "$c/log.hardSphereFoam.2"; fi
    done
fi
echo "restartFaults: $failed failed"
exit $((failed > 0))
