# Sourced by the bubbling-bed test scripts: repo, a work folder removed at exit, OpenFOAM's environment, tutorial copies.
# shellcheck shell=bash
# After `source tests/cases/tutorialCopy.sh`: $repo, $work (removed on exit; a script with
# more to clean sets its own EXIT trap), $P (constant/dpmProperties), and
#   tutorial_copy <dir> <endTime> <writeInterval>   the bubbling-bed tutorial cleaned,
#                                                   with those times and its mesh
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
P=constant/dpmProperties

tutorial_copy() {
    cp -r "$repo/tutorials/bubblingBed" "$1" || exit 1
    (cd "$1" && ./Allclean > /dev/null 2>&1
     foamDictionary -entry endTime -set "$2" system/controlDict
     foamDictionary -entry writeInterval -set "$3" system/controlDict
     blockMesh) > /dev/null || { echo "FAIL: cannot prepare $1"; exit 1; }
}
