#!/usr/bin/env bash
# Builds every libFuzzer target (fuzz_*) with clang into build-fuzz and runs each for RUNS executions (default 10^6),
# then prints the executions and crashes per target. Usage: scripts/fuzz.sh [RUNS]   (env: JOBS, KA_FUZZ_BUILD_DIR)
set -uo pipefail

RUNS=${1:-1000000}
if [[ "$RUNS" == "-h" || "$RUNS" == "--help" ]]; then
  sed -n '2,3p' "$0" | sed 's/^# //'
  exit 0
fi
if ! [[ "$RUNS" =~ ^[0-9]+$ ]]; then
  echo "fuzz.sh: RUNS must be a whole number, got '$RUNS'" >&2
  exit 2
fi
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${KA_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}
JOBS=${JOBS:-2}
LAUNCHER=()
command -v ccache > /dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if ! command -v clang++ > /dev/null; then
  echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2
  exit 1
fi

echo "== configuring $BUILD (clang++, KA_BUILD_FUZZERS=ON)"
mkdir -p "$BUILD"
CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DKA_BUILD_FUZZERS=ON -DKA_BUILD_TESTS=ON -DKA_BUILD_BENCHMARKS=OFF "${LAUNCHER[@]}" > "$BUILD/configure.log" 2>&1 || {
  echo "fuzz.sh: configure failed, see $BUILD/configure.log" >&2
  tail -20 "$BUILD/configure.log" >&2
  exit 1
}

mapfile -t TARGETS < <(ninja -C "$BUILD" -t targets all 2> /dev/null | sed -n 's/^\(fuzz_[A-Za-z0-9_]*\): phony$/\1/p' | sort -u)
if [[ ${#TARGETS[@]} -eq 0 ]]; then
  echo "fuzz.sh: no fuzz_* targets found" >&2
  exit 1
fi
echo "== fuzz targets: ${TARGETS[*]}"

# Seeds: protocol decoders start from the real server transcripts (message part of each line).
make_transcript_seeds() {
  local dir=$1
  mkdir -p "$dir"
  find "$ROOT/tests/data/transcripts" -name '*.txt' ! -name '*_sent.txt' -print0 | sort -z | xargs -0 awk -v dir="$dir" '
    FNR == 1 { file++ }
    { line = $0; sub(/^[<>] [0-9]+ /, "", line) }
    (FNR <= 30 || FNR % 97 == 0) && !(line in seen) { seen[line] = 1; out = dir "/seed_" file "_" FNR; printf "%s", line > out; close(out) }'
}

declare -A EXECS CRASHES STATUS
for t in "${TARGETS[@]}"; do
  echo "== building $t"
  if ! cmake --build "$BUILD" -j"$JOBS" --target "$t" > "$BUILD/$t.build.log" 2>&1; then
    STATUS[$t]="build failed ($BUILD/$t.build.log)"
    EXECS[$t]=0
    CRASHES[$t]="-"
    continue
  fi
  corpus="$BUILD/corpus/$t"
  artifacts="$BUILD/artifacts/$t"
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  if [[ -z "$(ls -A "$corpus")" ]]; then
    if [[ -d "$ROOT/tests/fuzz/seeds/$t" ]]; then cp "$ROOT/tests/fuzz/seeds/$t/"* "$corpus/" 2> /dev/null; fi
    if [[ "$t" == fuzz_decoder ]]; then make_transcript_seeds "$corpus"; fi
  fi
  echo "== running $t for $RUNS executions (corpus $corpus)"
  log="$BUILD/$t.run.log"
  "$BUILD/bin/$t" -runs="$RUNS" -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  [[ -z "$execs" ]] && execs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$log" | tail -1)
  EXECS[$t]=${execs:-0}
  CRASHES[$t]=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  if [[ $rc -eq 0 ]]; then STATUS[$t]=ok; else STATUS[$t]="exit $rc (see $log)"; fi
done

echo
printf '%-28s %14s %8s  %s\n' target executions crashes status
fail=0
for t in "${TARGETS[@]}"; do
  printf '%-28s %14s %8s  %s\n' "$t" "${EXECS[$t]}" "${CRASHES[$t]}" "${STATUS[$t]}"
  [[ "${STATUS[$t]}" == ok && "${CRASHES[$t]}" == 0 ]] || fail=1
done
exit $fail
