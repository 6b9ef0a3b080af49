#!/usr/bin/env bash
# Benchmarks keeper policies: N episodes each of 3v2 keepaway (classic set-up, synchronous mode) on minisim or any
# rcssserver; prints a table (mean, std, 95 % CI, taken vs out) and writes it as CSV and a bar chart PNG.
# Usage: scripts/benchmark_policies.sh [--episodes N] [--policies hold,random,hand,nn:FILE] [--server-cmd CMD]
#          [--out DIR] [--bin DIR] [--seed S]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
episodes=500 policies=hold,random,hand server_cmd="" out="" bin="$root/build/bin" seed=1
usage() { sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; }
while (($#)); do
  case "$1" in
    --episodes) episodes=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    --server-cmd) server_cmd=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "benchmark_policies: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || { echo "benchmark_policies: --episodes must be a positive integer, got '$episodes'" >&2; exit 2; }
[ -x "$bin/keepaway_player" ] || { echo "benchmark_policies: $bin/keepaway_player not found (build first or pass --bin)" >&2; exit 2; }
if [ -z "$server_cmd" ]; then
  [ -x "$bin/minisim" ] || { echo "benchmark_policies: $bin/minisim not found (build first or pass --server-cmd)" >&2; exit 2; }
  server_cmd="$bin/minisim"
  server_name=minisim
else
  server_name=$(basename "${server_cmd%% *}")
fi
out=${out:-"$root/benchmark_results/$(date -u +%Y%m%dT%H%M%SZ)"}
mkdir -p "$out"
source "$root/scripts/lib_match.sh"

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

# Runs one policy for $episodes episodes; the .kwy log ends up in $out/<tag>.kwy.
run_policy() {
  local policy=$1 tag=$2
  local work; work=$(mktemp -d)
  local port; port=$(ka_free_port)
  local extra=()
  # minisim stops by itself after N episodes; a real rcssserver is stopped once its log has N lines.
  if [ "$server_name" = minisim ]; then extra=(--max-episodes "$episodes" --seed "$seed"); fi
  # shellcheck disable=SC2046,SC2086
  $server_cmd $(ka_classic_server_args "$port" "$work") server::keepaway_start=1 "${extra[@]}" >"$work/server.log" 2>&1 &
  local server=$!
  pids=("$server")
  sleep 0.5
  local i
  for i in 1 2 3; do
    "$bin/keepaway_player" --role keeper --keepers 3 --takers 2 --port "$port" --team keepers --policy "$policy" \
      --seed $((seed * 100 + i)) --server-timeout-ms 2000 --log-level warn >"$work/keeper$i.log" 2>&1 &
    pids+=("$!")
  done
  sleep 0.3
  for i in 1 2; do
    "$bin/keepaway_player" --role taker --keepers 3 --takers 2 --port "$port" --team takers \
      --seed $((seed * 100 + 10 + i)) --server-timeout-ms 2000 --log-level warn >"$work/taker$i.log" 2>&1 &
    pids+=("$!")
  done
  local kwy="$work/kwy.kwy"
  while kill -0 "$server" 2>/dev/null; do
    if [ "$server_name" != minisim ] && [ -f "$kwy" ] && [ "$(grep -cv '^#' "$kwy")" -ge "$episodes" ]; then
      kill "$server" 2>/dev/null || true
      break
    fi
    for p in "${pids[@]:1}"; do
      kill -0 "$p" 2>/dev/null || { echo "benchmark_policies: a player exited early; see $work" >&2; cat "$work"/keeper1.log >&2; exit 1; }
    done
    sleep 0.5
  done
  wait "$server" 2>/dev/null || true
  for p in "${pids[@]:1}"; do wait "$p" 2>/dev/null || true; done
  pids=()
  [ -f "$kwy" ] || { echo "benchmark_policies: no episode log for $policy; server log:" >&2; tail -20 "$work/server.log" >&2; exit 1; }
  grep -v '^#' "$kwy" | head -n "$episodes" >"$out/$tag.episodes"
  cp "$kwy" "$out/$tag.kwy"
  rm -rf "$work"
}

csv="$out/benchmark.csv"
echo "policy,episodes,mean_s,std_s,ci95_s,taken,out" >"$csv"
IFS=, read -r -a list <<<"$policies"
for policy in "${list[@]}"; do
  tag=$(echo "$policy" | sed 's/^nn:.*\//nn_/; s/[^A-Za-z0-9_.-]/_/g')
  echo "benchmark_policies: $policy, $episodes episodes on $server_name ..." >&2
  t0=$(date +%s)
  run_policy "$policy" "$tag"
  echo "benchmark_policies: $policy done in $(( $(date +%s) - t0 )) s" >&2
  awk -F'\t' -v p="$policy" 'NF >= 5 { n++; d = $4 / 10; s += d; ss += d * d; c[$5]++ }
    END { m = s / n; v = n > 1 ? (ss - n * m * m) / (n - 1) : 0; if (v < 0) v = 0; sd = sqrt(v);
          printf "%s,%d,%.3f,%.3f,%.3f,%d,%d\n", p, n, m, sd, 1.96 * sd / sqrt(n), c["t"], c["o"] }' \
    "$out/$tag.episodes" >>"$csv"
done

echo
echo "keeper policy benchmark: 3v2, 20 x 20, synchronous, $server_name ($(uname -m), $(nproc) cores)"
awk -F, 'NR == 1 { printf "%-24s %8s %8s %8s %9s %7s %7s\n", "policy", "episodes", "mean s", "std s", "95% CI", "taken", "out"; next }
  { printf "%-24s %8d %8.2f %8.2f %9s %7d %7d\n", $1, $2, $3, $4, "+/-" sprintf("%.2f", $5), $6, $7 }' "$csv"
echo "CSV: $csv"

if command -v gnuplot >/dev/null 2>&1; then
  gnuplot -e "csv='$csv'; png='$out/benchmark.png'; server='$server_name'" "$root/scripts/plot_benchmark.gp" \
    && echo "chart: $out/benchmark.png"
else
  echo "benchmark_policies: gnuplot not found (apt-get install gnuplot-nox): no chart" >&2
fi
