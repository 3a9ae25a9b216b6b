#!/usr/bin/env bash
# Case-level test driver: copies a tutorial to a scratch folder, applies edits, runs an
# application and checks the exit status, the log and postProcessing/summary.json.
# Usage: caseTest.sh <tutorial or case path> <app[+app...]> <expect: ok|fail> [--edit 'sed-expr' file]...
#        (@SEMI@ in an edit stands for ';')
#        [--log 'regex'] [--check 'python expression on summary dict s, run in the case folder'] [--keep-summary]
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tutorial="$1"; app="$2"; expect="$3"; shift 3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ -d "$repo/tutorials/$tutorial" ]; then src="$repo/tutorials/$tutorial"; else src="$repo/$tutorial"; fi
cp -r "$src/." "$work/"
logs=(); checks=(); keep=0
while [ $# -gt 0 ]; do
    case "$1" in
        --edit) sed -i -e "${2//@SEMI@/;}" "$work/$3"; shift 3 ;;
        --log) logs+=("$2"); shift 2 ;;
        --check) checks+=("$2"); shift 2 ;;
        --keep-summary) keep=1; shift ;;
        *) echo "caseTest: unknown option $1"; exit 2 ;;
    esac
done
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
if [ $keep = 1 ]; then mkdir -p "$work/postProcessing"; echo '{"previous": true}' > "$work/postProcessing/summary.json"; fi
# several applications run in turn: blockMesh+hardSphereFoam; app:arg passes arguments
rc=0
for a in ${app//+/ }; do
    # shellcheck disable=SC2086
    (cd "$work" && ${a//:/ } >> log 2>&1) || { rc=$?; break; }
done
status=0
if [ "$expect" = ok ] && [ $rc -ne 0 ]; then echo "FAIL: $app exited with $rc"; status=1; fi
if [ "$expect" = fail ] && [ $rc -eq 0 ]; then echo "FAIL: $app succeeded on bad input"; status=1; fi
for re in "${logs[@]+"${logs[@]}"}"; do
    grep -Eq "$re" "$work/log" || { echo "FAIL: log lacks /$re/"; status=1; }
done
if [ $keep = 1 ] && ! grep -q '"previous": true' "$work/postProcessing/summary.json"; then
    echo "FAIL: the earlier summary.json was overwritten or removed"; status=1
fi
for c in "${checks[@]+"${checks[@]}"}"; do
    (cd "$work" && /usr/bin/python3 -c "import json,sys; s=json.load(open('postProcessing/summary.json')); sys.exit(0 if ($c) else 1)") \
        || { echo "FAIL: summary check: $c"; status=1; }
done
if [ $status -ne 0 ]; then echo "---- log:"; tail -30 "$work/log"; fi
exit $status
