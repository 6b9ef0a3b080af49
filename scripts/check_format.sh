#!/usr/bin/env bash
# Checks that every C++ source is formatted as .clang-format says (Debian's clang-format); lists the files that are
# not and exits 1. With --fix it formats them in place. Run by ctest as clang_format_test.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format not found (apt-get install clang-format)" >&2; exit 77; }
mapfile -t files < <(find rcss_client keepaway_agent minisim trainer render python tests examples \
  \( -name '*.cpp' -o -name '*.hpp' \) -not -path '*/build*' | sort)
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not formatted (scripts/check_format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says"
