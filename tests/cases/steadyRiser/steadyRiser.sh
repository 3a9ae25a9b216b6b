#!/usr/bin/env bash
# A steady riser's solids hold-up against mass conservation (issue 15): the riser study's set-up
# (studies/riser: 500 um particles of 2600 kg/m3 fed at the bottom at 25 kg/m2s entering at 0.4 m/s,
# gas 5 m/s at 1.2 bar, WenYu n 2.7, drained at the top) in a 2 x 30 cm column of 4 x 60 cells, 1.2 s.
# riserCheck.py reads the particle snapshots (every 5 ms) and checks, over 0.6-1.2 s (steady):
#   - the bookkeeping: present = initial + fed - drained at every snapshot, exactly;
#   - the outflow equals the inflow within its counting noise (3 sqrt(N) particles);
#   - Little's law, the integral form of mass conservation in a steady state: the mean hold-up
#     equals the feed rate times the mean residence time of the particles that passed through
#     (measured from their first and last snapshots), within 5% (the 5-ms sampling of both
#     ends of a residence of about 0.2 s, and the window's ends).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../../.." && pwd)"
# shellcheck disable=SC1091
source "$repo/bin/openfoamEnv" > /dev/null 2>&1
. "$repo/studies/common/cellFunctions"
case=$(mktemp -d)/riser; trap 'rm -rf "$(dirname "$case")"' EXIT
studyNewCell "$repo/tutorials/bubblingBed" "$case"
cd "$case"
sed -i 's/^W   0.1;/W   0.02;/; s/^H   0.4;/H   0.3;/; s/^Dz  0.00949;/Dz  0.005;/; s/(20 40 1)/(4 60 1)/' system/blockMeshDict
d=constant/dpmProperties
depth=$(awk 'BEGIN {printf "%.6g", 2*3^-0.75*5e-4}')
studySet $d species.resin.diameter 5e-4
studySet $d species.resin.density 2600
studySet $d initialParticles.nParticles 1
studySet $d initialParticles.granularTemperature 0
studySet $d initialParticles.region.max "(0.02 0.01 0.005)"
studySet $d diagnostics.tracers "()"
studySet $d diagnostics.probes "()"
studySet $d diagnostics.cloud no
studySet $d coupling.dragModel WenYu
foamDictionary -entry coupling.WenYuCoeffs -add "{ n 2.7; }" $d > /dev/null
foamDictionary -entry coupling.inlet.uMfMultiple -remove $d > /dev/null
foamDictionary -entry coupling.inlet.superficialVelocity -add 5 $d > /dev/null
foamDictionary -entry particleFlux -add "{ interval 1e-3; bottom { type feed; face yMin; zone 3; massFlux 25; velocity (0 0.4 0); depth $depth; seed 1; } top { type drain; face yMax; zone 2; } }" $d > /dev/null
studySet constant/gasProperties operatingPressure 1.2e5
studySetCollision 0.95 0.3
WRITE_INTERVAL=0.005 studySetTimes 1.2 0.6
studyRun || { tail -20 log.foamRun; exit 1; }
/usr/bin/python3 "$here/riserCheck.py" "$case" 0.6 25 0.02 "$depth"
