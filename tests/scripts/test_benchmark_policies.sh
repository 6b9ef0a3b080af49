#!/usr/bin/env bash
# scripts/benchmark_policies.sh on minisim with two policy files of the same name in different folders: each keeps
# its own episodes (2 and 3), none overwritten by the other. Usage: test_benchmark_policies.sh BIN_DIR
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin=${1:?usage: test_benchmark_policies.sh BIN_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/a" "$tmp/b"
cp "$root/policies/evolved_3v2.json" "$tmp/a/p.json"
cp "$root/policies/reference_linear_hold_3v2.json" "$tmp/b/p.json"
"$root/scripts/benchmark_policies.sh" --bin "$bin" --policies "nn:$tmp/a/p.json,nn:$tmp/b/p.json" \
  --episodes "nn:$tmp/a/p.json=2,nn:$tmp/b/p.json=3" --matches 1 --seed 4 --out "$tmp/out" >"$tmp/log" 2>&1 ||
  { cat "$tmp/log"; exit 1; }
fail() { echo "test_benchmark_policies: $*" >&2; cat "$tmp/out/policies.tsv" >&2; exit 1; }
mapfile -t files < <(tail -n +2 "$tmp/out/policies.tsv" | cut -f2)
((${#files[@]} == 2)) || fail "expected 2 policies in policies.tsv"
[ "${files[0]}" != "${files[1]}" ] || fail "both policies write ${files[0]}"
[ "$(wc -l <"$tmp/out/${files[0]}")" -eq 2 ] || fail "${files[0]} does not hold the first policy's 2 episodes"
[ "$(wc -l <"$tmp/out/${files[1]}")" -eq 3 ] || fail "${files[1]} does not hold the second policy's 3 episodes"
grep -q "^nn:$tmp/a/p.json,2," "$tmp/out/benchmark.csv" || fail "benchmark.csv lacks the first policy's row"
grep -q "^nn:$tmp/b/p.json,3," "$tmp/out/benchmark.csv" || fail "benchmark.csv lacks the second policy's row"
echo "test_benchmark_policies: ok (${files[*]})"
