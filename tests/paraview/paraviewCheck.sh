#!/usr/bin/env bash
# ParaView (pvpython) reads the bubbling bed's fields and particles at every write time and renders them (label paraview).
#
# The tutorial to 0.01 s (writes at 0.005 and 0.01, particles as an OpenFOAM cloud and as
# the HDF5/XDMF series), then tests/paraview/readCase.py under pvpython (xvfb-run: no
# display needed), then the picture's contrast (RGB standard deviation > 0.05: a blank or
# one-colour picture has about 0). Without pvpython it exits 77 (skipped): ./Alltest -L
# paraview installs ParaView and xvfb first (bin/installDependencies paraview).
set -uo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
if ! command -v pvpython > /dev/null || ! command -v xvfb-run > /dev/null; then
    echo "ParaView check skipped: no pvpython/xvfb-run (./Alltest -L paraview installs them)"
    exit 77
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" || exit 1
cp -r "$repo/tutorials/bubblingBed" "$work/case"
cd "$work/case" || exit 1
./Allclean > /dev/null 2>&1
foamDictionary -entry writeInterval -set 0.005 system/controlDict > /dev/null
./Allrun 0.01 > log.Allrun 2>&1 || { echo "FAIL: the tutorial did not run"; tail -20 log.Allrun; exit 1; }
xvfb-run -a pvpython "$repo/tests/paraview/readCase.py" "$work/case" "$work/paraview.png" > log.paraview 2>&1
rc=$?
grep -v '^\s*$' log.paraview
[ $rc -eq 0 ] || { echo "FAIL: pvpython exited with $rc"; exit 1; }
/usr/bin/python3 - "$work/paraview.png" <<'PY'
import sys
import matplotlib.image
c = float(matplotlib.image.imread(sys.argv[1])[..., :3].std())
print(f"picture contrast {c:.3f} (blank: about 0; threshold 0.05)")
sys.exit(0 if c > 0.05 else 1)
PY
