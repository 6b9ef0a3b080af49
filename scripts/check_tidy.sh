#!/usr/bin/env bash
# Runs clang-tidy (Debian's clang-tidy, the checks in .clang-tidy) over every production C++ source (not tests)
# with the build's compile_commands.json; lists the findings and exits 1 when there are any. Usage:
# scripts/check_tidy.sh [BUILD_DIR] (default build). Run by ctest as clang_tidy_test.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
command -v run-clang-tidy >/dev/null || { echo "check_tidy: run-clang-tidy not found (apt-get install clang-tidy)" >&2; exit 77; }
[ -f "$build/compile_commands.json" ] || { echo "check_tidy: no $build/compile_commands.json (configure first)" >&2; exit 2; }
mapfile -t files < <(git ls-files 'rcss_client/*.cpp' 'keepaway_agent/*.cpp' 'minisim/*.cpp' 'trainer/*.cpp' \
  'render/*.cpp' 'python/*.cpp' | sort)
jobs="$(nproc)"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
# run-clang-tidy takes regular expressions of files; each path is anchored so only these files are checked.
patterns=()
for f in "${files[@]}"; do patterns+=("$PWD/$f\$"); done
# GCC's flags that clang does not take (the Python module's -fno-fat-lto-objects) are not findings.
if ! run-clang-tidy -quiet -p "$build" -j "$jobs" -extra-arg=-Wno-ignored-optimization-argument \
  -extra-arg=-Wno-unknown-warning-option "${patterns[@]}" >"$out" 2>&1 ||
  grep -qE "(warning|error): " "$out"; then
  grep -E "(warning|error): " "$out" | sort -u >&2 || cat "$out" >&2
  echo "check_tidy: findings in the ${#files[@]} production files (see above)" >&2
  exit 1
fi
echo "check_tidy: ${#files[@]} production files pass .clang-tidy"
