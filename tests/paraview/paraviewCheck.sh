#!/usr/bin/env bash
# ParaView (pvpython) reads the bubbling bed's fields and particles at every write time and renders them (label paraview).
#
# The tutorial to 0.01 s (writes at 0.005 and 0.01, particles as an OpenFOAM cloud and as
# the HDF5/XDMF series), then tests/paraview/readCase.py under pvpython (on a virtual X
# server: no display needed), then the picture's contrast (RGB standard deviation > 0.05: a blank or
# one-colour picture has about 0). Without pvpython it exits 77 (skipped): ./Alltest -L
# paraview installs ParaView and xvfb first (bin/installDependencies paraview).
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
if ! command -v pvpython > /dev/null || ! command -v Xvfb > /dev/null; then
    echo "ParaView check skipped: no pvpython/Xvfb (./Alltest -L paraview installs them)"
    exit 77
fi
# shellcheck disable=SC1091
source "$repo/tests/cases/tutorialCopy.sh"
cp -r "$repo/tutorials/bubblingBed" "$work/case"
cd "$work/case" || exit 1
./Allclean > /dev/null 2>&1
foamDictionary -entry writeInterval -set 0.005 system/controlDict > /dev/null
./Allrun 0.01 > log.Allrun 2>&1 || { echo "FAIL: the tutorial did not run"; tail -20 log.Allrun; exit 1; }
# a virtual X server of our own on a free display, ready before pvpython starts (xvfb-run
# -a raced here: "bad X server connection" in 1 of 2 runs); a lost X connection (named in
# the log) is tried once more on a fresh server
xvfb=
trap 'kill $xvfb 2> /dev/null; [ -z "${HSF_KEEP_PICTURE:-}" ] || cp "$work/paraview.png" "$HSF_KEEP_PICTURE"; rm -rf "$work"' EXIT
for attempt in 1 2; do
    n=90; while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do n=$((n + 1)); done
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
    xvfb="$xvfb $!"
    for _ in $(seq 100); do [ -S "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
    [ -S "/tmp/.X11-unix/X$n" ] || { echo "FAIL: Xvfb :$n did not start"; cat "$work/xvfb.log"; exit 1; }
    DISPLAY=":$n" pvpython "$repo/tests/paraview/readCase.py" "$work/case" "$work/paraview.png" > log.paraview 2>&1
    rc=$?
    grep -q "bad X server connection" log.paraview || break
    echo "attempt $attempt: pvpython lost the X server :$n (rc $rc)"
done
grep -v '^\s*$' log.paraview
[ $rc -eq 0 ] || { echo "FAIL: pvpython exited with $rc"; exit 1; }
/usr/bin/python3 - "$work/paraview.png" <<'PY'
import sys
import matplotlib.image
c = float(matplotlib.image.imread(sys.argv[1])[..., :3].std())
print(f"picture contrast {c:.3f} (blank: about 0; threshold 0.05)")
sys.exit(0 if c > 0.05 else 1)
PY
