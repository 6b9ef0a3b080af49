#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with ctest. With CI=true it also builds with -Werror.
set -euo pipefail
cd "$(dirname "$0")/.."
extra=()
if [ "${CI:-}" = "true" ]; then extra+=(-DKA_WERROR=ON); fi
scripts/setup.sh "${extra[@]}"
jobs=$(nproc 2>/dev/null || echo 2)
cd build
ctest --output-on-failure -j "$jobs" --timeout 600
