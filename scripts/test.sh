#!/usr/bin/env bash
# Builds ontoplan and runs every test (unit, golden, end-to-end, format) through ctest: first
# the optimised build, then again under AddressSanitizer and UndefinedBehaviorSanitizer.
# Usage: scripts/test.sh [preset...]   (default: default asan; also: release)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(default asan)
for preset in "${presets[@]}"; do
  echo "== $preset"
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
