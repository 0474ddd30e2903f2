#!/usr/bin/env bash
# Regenerates the stored listings reference_cases/expected/*.lst from the
# NAMELIST decks, deliberately. Run it only after the new numbers were checked
# against an independent source (the physics tests, report_values); say in the
# commit which. The regression tests never call it.
#   reference_cases/update.sh [BUILD_DIR]     (default build; relative to the
#   checkout's top, or absolute)
set -euo pipefail
cd "$(dirname "$0")"
build="${1:-build}"
case "$build" in
  /*) bin="$build/mistflut" ;;
  *) bin="../$build/mistflut" ;;
esac
mkdir -p expected
for deck in *.nml; do
  "$bin" "$deck" -o "expected/${deck%.nml}.lst"
  echo "expected/${deck%.nml}.lst"
done
