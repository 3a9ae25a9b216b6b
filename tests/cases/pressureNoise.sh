#!/usr/bin/env bash
# A bed pressure drop that is noise from step to step is named, not reported as the bed's fluctuation.
#   constant  the tutorial's developed bed (developed/2) continued at 21 bar (24 kg/m^3 of gas,
#             3 u_mf), statistics over 2.03-2.07 s: the incompressible gas answers each step's
#             void-fraction change at once, so dp is nearly uncorrelated from step to step.
#             Expected: summary pressureDropStepNoise above the warning's 0.6 (measured 0.725;
#             1 = uncorrelated) and the warning naming densityModel idealGas, once
#   idealGas  the same with densityModel idealGas: the gas's compressibility carries the change
#             (sound crosses the 0.4 m column in about 14 DT), dp is correlated
#             (measured 0.131; a bubbling bed at 1 bar 0.19): below 0.3 and no warning
set -uo pipefail
# shellcheck disable=SC1091
source "$(dirname "$0")/tutorialCopy.sh"
failed=0
for model in constant idealGas; do
    c="$work/$model"
    tutorial_copy "$c" 2.07 1
    cp -r "$c/developed/2" "$c/"
    foamDictionary -entry startFrom -set latestTime "$c/system/controlDict" > /dev/null
    foamDictionary -entry functions.average.timeStart -set 2.03 "$c/system/controlDict" > /dev/null
    foamDictionary -entry operatingPressure -set 21e5 "$c/constant/gasProperties" > /dev/null
    foamDictionary -entry densityModel -set "$model" "$c/constant/gasProperties" > /dev/null
    foamDictionary -entry coupling.statisticsStartTime -set 2.03 "$c/$P" > /dev/null
    (cd "$c" && hardSphereFoam > log.hardSphereFoam 2>&1) || { echo "FAIL $model: the run failed"; failed=1; continue; }
    noise=$(sed -n 's/.*"pressureDropStepNoise": \([0-9.e+-]*\).*/\1/p' "$c/postProcessing/summary.json")
    warned=$(grep -c "is noise from step to step" "$c/log.hardSphereFoam")
    if [ "$model" = constant ]; then
        awk -v n="$noise" 'BEGIN {exit !(n > 0.6)}' && [ "$warned" = 1 ] \
            && grep -q "densityModel idealGas (face form) carries it" "$c/log.hardSphereFoam" \
            && echo "ok   constant: pressureDropStepNoise $noise, warned once" \
            || { echo "FAIL constant: pressureDropStepNoise $noise, warnings $warned"; failed=1; }
    else
        awk -v n="$noise" 'BEGIN {exit !(n < 0.3)}' && [ "$warned" = 0 ] \
            && echo "ok   idealGas: pressureDropStepNoise $noise, no warning" \
            || { echo "FAIL idealGas: pressureDropStepNoise $noise, warnings $warned"; failed=1; }
    fi
done
exit $failed
