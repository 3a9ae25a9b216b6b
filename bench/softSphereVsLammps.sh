#!/usr/bin/env bash
# softSphere against LAMMPS (Debian's lammps, gran/hooke/history) on the same dense periodic
# gases, one core each, interleaved: particle sub-steps per wall second, min and median of
# `repeats` runs, and ours/LAMMPS. Usage: bench/softSphereVsLammps.sh [repeats] (after ./Allwmake).
set -euo pipefail
cd "$(dirname "$0")"
repeats="${1:-3}"
command -v lmp > /dev/null || { echo "softSphereVsLammps: install Debian's lammps (apt-get install lammps)" >&2; exit 1; }
ours=../build/bench/softSphereBenchmark
# the contact of softSphereBenchmark: kn for a 1% overlap at 0.2 m/s, e = 0.9 (gamma_n/m_eff),
# kt from beta0 = 0, sub-step DT/13 (printed by python from the same formulas as contactLaw.cpp)
read -r kn kt gamman dt < <(/usr/bin/python3 - <<'PY'
import math
m = 1000*4/3*math.pi*(5e-4)**3; meff = m/2; kn = 0.5*m*(0.2/1e-5)**2
l = math.log(0.9); z = -l/math.sqrt(math.pi**2 + l*l)
rep = math.pi - math.atan2(2*z*math.sqrt(1 - z*z), 1 - 2*z*z)
kt = 2/7*(1 - z*z)*(math.acos(0.0)/rep)**2*kn
tc = math.pi/(math.sqrt(kn/meff)*math.sqrt(1 - z*z)); n = math.ceil(1e-4/(tc/20))
print(kn, kt, 2*z*math.sqrt(kn/meff), 1e-4/n)
PY
)
steps=260
lammpsRate()
{
    local out
    out="$(OMP_NUM_THREADS=1 lmp -in "lammps/granular$1.in" -log none -var kn "$kn" -var kt "$kt" \
           -var gamman "$gamman" -var dt "$dt" -var steps "$steps")"
    echo "$out" | awk '/^Loop time of/ {print $(NF-1)*$(NF-4)/$4}'
}
declare -A rates
for ((k = 0; k < repeats; k++)); do
    while read -r name value; do rates[ours${name}]+="$value "; done < <(
        OMP_NUM_THREADS=1 "$ours" 1 | awk -F': ' '/_min/ {split($1, a, "_"); print a[2], $2}')
    for D in 2D 3D; do rates[lammps$D]+="$(lammpsRate $D) "; done
done
stats() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{v[NR]=$1} END {printf "%.4g %.4g\n", v[1], v[int((NR+1)/2)]}'; }
for D in 2D 3D; do
    read -r omin omed < <(echo "${rates[ours$D]}" | stats)
    read -r lmin lmed < <(echo "${rates[lammps$D]}" | stats)
    echo "softSphere_${D}_particleSubStepsPerSecond_min: $omin"
    echo "softSphere_${D}_particleSubStepsPerSecond_median: $omed"
    echo "lammps_${D}_particleStepsPerSecond_min: $lmin"
    echo "lammps_${D}_particleStepsPerSecond_median: $lmed"
    echo "softSphere_over_lammps_${D}_median: $(awk -v a="$omed" -v b="$lmed" 'BEGIN {printf "%.3f", a/b}')"
done
