#!/usr/bin/env bash
# Runs a long check (label long: developed beds, soaks) only when asked: HSF_LONG=1
# (README: HSF_LONG=1 ./Alltest -L long). Otherwise exits 77, which ctest reports as
# skipped, so that ./Alltest as CI runs it stays within its time.
# Usage: longTest.sh <command> [argument]...
if [ "${HSF_LONG:-0}" != 1 ]; then
    echo "long check skipped: set HSF_LONG=1 to run it (HSF_LONG=1 ./Alltest -L long)"
    exit 77
fi
exec "$@"
