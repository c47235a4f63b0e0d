#!/usr/bin/env bash
# Builds ontoplan and runs every test (unit, golden, end-to-end, format) through ctest.
# Usage: scripts/test.sh [preset]   (default | asan | release)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
preset=${1:-default}
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
