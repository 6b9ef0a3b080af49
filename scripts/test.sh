#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with ctest. With CI=true it builds with -Werror and adds the
# clang-tidy check of the production code; with CI=true or --sanitize it then runs the suite again in an
# AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=0
if [ "${CI:-}" = "true" ]; then sanitize=1; fi
case "${1:-}" in
  --sanitize) sanitize=1 ;;
  --no-sanitize) sanitize=0 ;;
  -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
  "") ;;
  *) echo "test.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac
extra=()
if [ "${CI:-}" = "true" ]; then extra+=(-DKA_WERROR=ON -DKA_CLANG_TIDY_TEST=ON); fi
scripts/setup.sh "${extra[@]}"
jobs=$(nproc 2>/dev/null || echo 2)
(cd build && ctest --output-on-failure -j "$jobs" --timeout 600)
if ((sanitize)); then
  # GCC 12 reports false -Wmaybe-uninitialized warnings under the sanitizers, so this build does not use -Werror.
  echo "test.sh: AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKA_SANITIZE=ON -DKA_BUILD_BENCHMARKS=OFF \
    -DKA_WERROR=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  # fontconfig (under Cairo's text) keeps its caches until exit by design: tests/lsan.supp names it.
  (cd build-asan && LSAN_OPTIONS="suppressions=$PWD/../tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
    ctest --output-on-failure -j "$jobs" --timeout 900)
fi
