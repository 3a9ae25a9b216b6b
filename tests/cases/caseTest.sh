#!/usr/bin/env bash
# Case-level test driver: copies a case (tutorials/<name> or a path in the repository) to a
# scratch folder, cleans it with its own Allclean, edits the copy's dictionaries, runs the
# case's own Allrun and checks the exit status, the logs (log.*) and
# postProcessing/summary.json (tests/cases/caseCheck.py).
# Usage: caseTest.sh <case> <expect: ok|fail> [option]...
#   --args 'a b'            arguments of the Allrun (e.g. an end time)
#   --set file entry value  foamDictionary -entry <entry> -set <value> on the copy's file
#                           (entry scoped a/b/c; sets or adds; @SEMI@ stands for ';')
#   --remove file entry     foamDictionary -entry <entry> -remove
#   --rm file               delete a file of the copy (a missing input)
#   --edit 'sed' file       a sed edit, only for what foamDictionary cannot reach (list
#                           elements such as blockMesh blocks); @SEMI@ stands for ';'
#   --run 'command'         run in the case after a successful Allrun (e.g. a plotting script)
#   --direct application    run the application itself (log.<application>) instead of the
#                           Allrun: for input that OpenFOAM's own tools in the Allrun trip on
#   --log 'regex'           the logs must match (grep -E over log.*)
#   --check 'expression'    a python expression on the summary, see caseCheck.py
#   --keep-summary          a failing run must leave an earlier summary.json in place
# The edits are applied in the order given. With HSF_KEEP_CASE=<folder> the finished case is
# copied there (to read its output, or to re-run caseCheck.py on it).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
case="$1"; expect="$2"; shift 2
if [ -d "$repo/tutorials/$case" ]; then src="$repo/tutorials/$case"; else src="$repo/$case"; fi
[ -x "$src/Allrun" ] || { echo "caseTest: $src has no Allrun"; exit 2; }
# OpenFOAM's bashrc reads the caller's arguments: source it without ours
opts=("$@"); set --
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
set -- "${opts[@]+"${opts[@]}"}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$src/." "$work/"
# the copy as the tutorial's own Allclean leaves it (the source folder may hold a run)
[ -x "$work/Allclean" ] && { (cd "$work" && ./Allclean) > /dev/null 2>&1 || { echo "caseTest: Allclean failed"; exit 2; }; }

args=""; runs=(); logs=(); checks=(); keep=0; direct=""
while [ $# -gt 0 ]; do
    case "$1" in
        --args) args="$2"; shift 2 ;;
        --set) foamDictionary -entry "$3" -set "${4//@SEMI@/;}" "$work/$2" > /dev/null || exit 2; shift 4 ;;
        --remove) foamDictionary -entry "$3" -remove "$work/$2" > /dev/null || exit 2; shift 3 ;;
        --rm) rm "$work/$2" || exit 2; shift 2 ;;
        --edit)
            cp "$work/$3" "$work/$3.before"
            sed -i -e "${2//@SEMI@/;}" "$work/$3"
            # an edit that matches nothing would leave the case as it was: the test would
            # pass or fail for the wrong reason
            cmp -s "$work/$3" "$work/$3.before" && { echo "caseTest: --edit '$2' changes nothing in $3"; exit 2; }
            rm "$work/$3.before"
            shift 3 ;;
        --run) runs+=("$2"); shift 2 ;;
        --direct) direct="$2"; shift 2 ;;
        --log) logs+=("$2"); shift 2 ;;
        --check) checks+=("$2"); shift 2 ;;
        --keep-summary) keep=1; shift ;;
        *) echo "caseTest: unknown option $1"; exit 2 ;;
    esac
done
if [ $keep = 1 ]; then mkdir -p "$work/postProcessing"; echo '{"previous": true}' > "$work/postProcessing/summary.json"; fi

# the case's own Allrun (runApplication: one log.<application> per application)
# shellcheck disable=SC2086
if [ -n "$direct" ]; then
    (cd "$work" && "$direct" > "log.$direct" 2>&1)
else
    (cd "$work" && ./Allrun $args) > "$work/log.Allrun" 2>&1
fi
rc=$?
if [ $rc -eq 0 ]; then
    for r in "${runs[@]+"${runs[@]}"}"; do
        (cd "$work" && bash -c "$r") >> "$work/log.Allrun" 2>&1 || { rc=$?; echo "FAIL: $r exited with $rc"; break; }
    done
fi
status=0
if [ "$expect" = ok ] && [ $rc -ne 0 ]; then echo "FAIL: the case exited with $rc"; status=1; fi
if [ "$expect" = fail ] && [ $rc -eq 0 ]; then echo "FAIL: the case ran through on bad input"; status=1; fi
for re in "${logs[@]+"${logs[@]}"}"; do
    grep -Eq "$re" "$work"/log.* || { echo "FAIL: the logs lack /$re/"; status=1; }
done
if [ $keep = 1 ] && ! grep -q '"previous": true' "$work/postProcessing/summary.json"; then
    echo "FAIL: the earlier summary.json was overwritten or removed"; status=1
fi
if [ ${#checks[@]} -gt 0 ]; then
    CASE_ARGS="$args" /usr/bin/python3 "$here/caseCheck.py" "$work" "${checks[@]}" || status=1
fi
if [ -n "${HSF_KEEP_CASE:-}" ]; then rm -rf "$HSF_KEEP_CASE"; cp -r "$work" "$HSF_KEEP_CASE"; fi
if [ $status -ne 0 ]; then
    for f in "$work"/log.*; do echo "---- ${f##*/}:"; tail -20 "$f"; done
fi
exit $status
