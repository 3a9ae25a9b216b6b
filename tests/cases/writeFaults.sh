#!/usr/bin/env bash
# Write failures of dpmRun on a full disk (issue 11): a small tmpfs mounted on the case's
# postProcessing/ (or, where mounting is not allowed, .tmp names linked to /dev/full, whose
# writes fail with ENOSPC as a full disk's). Each scenario asserts the exit status, a message
# naming the file and the OS reason, that no .tmp file remains, that every .dat series ends
# in a complete row (no half-written line), and that the earlier summary.json is untouched.
#   seriesFull    the series fill the disk during the run: stopped at the failed row
#   summaryFull   the disk is full when the summary is written: the earlier summary stays
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
mounts=()
cleanup() {
    for m in "${mounts[@]+"${mounts[@]}"}"; do umount "$m" 2>/dev/null; done
    rm -rf "$work"
}
trap cleanup EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
failed=0
earlier='{"previous": true}'

# case: a settlingBed copy whose postProcessing/ is a 64 kB disk holding an earlier summary
# (the run writes about 200 kB of series); sets mode to tmpfs, or devfull where mounting fails
prepare() {
    local c="$1"
    cp -r "$repo/tutorials/settlingBed" "$c"
    (cd "$c" && ./Allclean) > /dev/null 2>&1
    mkdir -p "$c/postProcessing"
    if mount -t tmpfs -o size=64k tmpfs "$c/postProcessing" 2> /dev/null; then
        mounts+=("$c/postProcessing"); mode=tmpfs
    else
        mode=devfull
    fi
    echo "$earlier" > "$c/postProcessing/summary.json"
}
# name case 'log regex': runs dpmRun in case, checks exit 1, the message and what is left
check() {
    local name="$1" c="$2" re="$3" ok=1
    (cd "$c" && dpmRun > log.dpmRun 2>&1); local rc=$?
    [ "$rc" = 1 ] || { echo "FAIL $name: exit $rc, expected 1"; ok=0; }
    grep -Eq "$re" "$c/log.dpmRun" || { echo "FAIL $name: the log lacks /$re/"; ok=0; }
    [ "$(cat "$c/postProcessing/summary.json")" = "$earlier" ] || { echo "FAIL $name: the earlier summary.json changed"; ok=0; }
    local tmp; tmp="$(find "$c/postProcessing" -name '*.tmp')"
    [ -z "$tmp" ] || { echo "FAIL $name: left $tmp"; ok=0; }
    # every series: a header, then rows with as many numbers as the header names columns
    for f in "$c"/postProcessing/*.dat; do
        [ -e "$f" ] || continue
        [ -z "$(tail -c1 "$f")" ] || { echo "FAIL $name: ${f##*/} ends in half a row"; ok=0; }
        awk 'NR == 1 { n = NF - 1; next } NF != n { bad = 1 } END { exit bad }' "$f" \
            || { echo "FAIL $name: ${f##*/} has an incomplete row"; ok=0; }
    done
    if [ $ok = 1 ]; then echo "ok   $name (exit $rc): $(grep -Eo "$re" "$c/log.dpmRun" | head -1)"
    else failed=$((failed + 1)); tail -15 "$c/log.dpmRun"; fi
}

# seriesFull: energyBudget.dat and flowStructure.dat (a row each per ms, 0.3 s) outgrow the disk
c="$work/seriesFull"
prepare "$c"
if [ "$mode" = devfull ]; then ln -s /dev/full "$c/postProcessing/energyBudget.dat.tmp"; fi
check seriesFull "$c" "cannot write .*postProcessing/(energyBudget|flowStructure)\.dat(\.tmp)?: No space left on device"

# summaryFull: no series; the disk is filled up before the run, so the summary's .tmp fails
c="$work/summaryFull"
prepare "$c"
foamDictionary -entry diagnostics -remove "$c/constant/dpmProperties" > /dev/null || exit 1
foamDictionary -entry endTime -set 0.01 "$c/system/controlDict" > /dev/null || exit 1
if [ "$mode" = tmpfs ]; then
    dd if=/dev/zero of="$c/postProcessing/filler" bs=4k count=100 2> /dev/null
else
    ln -s /dev/full "$c/postProcessing/summary.json.tmp"
fi
check summaryFull "$c" "cannot write .*postProcessing/summary\.json\.tmp: No space left on device"
exit $failed
