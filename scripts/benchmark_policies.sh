#!/usr/bin/env bash
# Benchmarks keeper policies: N episodes each of 3v2 keepaway (classic set-up, synchronous mode) on minisim or any
# rcssserver; prints a table (mean, std, 95 % CI, taken vs out) and writes it as CSV and a bar chart PNG.
# Usage: scripts/benchmark_policies.sh [--episodes N|POLICY=N,...] [--policies hold,random,hand,nn:FILE,sarsa:FILE]
#          [--server-cmd CMD] [--server-arg TOKEN]... [--player-arg ARG]... [--keeper-arg ARG]... [--matches M]
#          [--out DIR] [--bin DIR] [--seed S]
#   --episodes   one count for every policy, or per policy (hold=1000,random=1000,hand=500; a plain N in the list
#                is the count of the policies not named)
#   --server-arg a server token (e.g. server::synch_offset=60), given after the classic set-up so that it wins
#   --player-arg an extra flag for every keepaway_player (e.g. --no-say); flags the script sets cannot be repeated
#   --keeper-arg an extra flag for the keepers only (e.g. --learn, so that sarsa:FILE keepers learn as they play:
#                each match continues from FILE and saves into it)
#   --matches    split each policy's episodes over M matches (default 10): the players' see timers fall against
#                each other as they join, which sets much of a match's mean, so one match is not a sample. The
#                players join one after another with gaps of 1-3 thinks drawn from the match's seed (joins.tsv), so
#                match m sees the same arrangement on every server and a run repeats
#   A real rcssserver (command named rcssserver*) gets a scratch HOME and RCSS_CONF_DIR, removed afterwards.
#   Output in DIR: benchmark.csv, benchmark.png (means with CIs, and box plots of the durations), per policy and
#   match <tag>.<m>.kwy, per policy <tag>.episodes (the .kwy episode lines:
#   episode, start, end, duration in cycles, o|t), and policies.tsv (policy, its .episodes file, seconds a cycle).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
episodes=500 policies=hold,random,hand server_cmd="" out="" bin="$root/build/bin" seed=1 matches=10
server_args=() player_args=() keeper_args=()
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; }
while (($#)); do
  case "$1" in
    --episodes|--policies|--server-cmd|--server-arg|--player-arg|--keeper-arg|--matches|--out|--bin|--seed)
      (($# >= 2)) || { echo "benchmark_policies: $1 needs a value" >&2; usage >&2; exit 2; } ;;&
    --episodes) episodes=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    --server-cmd) server_cmd=$2; shift 2 ;;
    --server-arg) server_args+=("$2"); shift 2 ;;
    --player-arg) player_args+=("$2"); shift 2 ;;
    --keeper-arg) keeper_args+=("$2"); shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --matches) matches=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "benchmark_policies: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[[ "$matches" =~ ^[1-9][0-9]*$ ]] || { echo "benchmark_policies: --matches must be a positive integer, got '$matches'" >&2; exit 2; }
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "benchmark_policies: --seed must be a non-negative integer, got '$seed'" >&2; exit 2; }
# The cycle length the durations are counted in: the last server::simulator_step among the --server-args (ms).
step_ms=100
for token in "${server_args[@]}"; do
  [[ "$token" == server::simulator_step=* ]] || continue
  step_ms=${token#*=}
  [[ "$step_ms" =~ ^[1-9][0-9]{0,4}$ ]] || { echo "benchmark_policies: bad $token: a whole number of ms in 1..99999 is needed" >&2; exit 2; }
done
cycle_s=$(awk -v ms="$step_ms" 'BEGIN { printf "%.6g", ms / 1000 }')
IFS=, read -r -a list <<<"$policies"
((${#list[@]})) || { echo "benchmark_policies: --policies is empty" >&2; exit 2; }

# Episode counts per policy from --episodes: N, or POLICY=N items with an optional plain N for the others.
declare -A count=()
default_count=""
IFS=, read -r -a items <<<"$episodes"
for item in "${items[@]}"; do
  n=${item##*=}
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "benchmark_policies: --episodes wants N or POLICY=N items with N a positive integer, got '$episodes'" >&2; exit 2; }
  if [[ "$item" == *=* ]]; then
    key=${item%=*} known=0
    for policy in "${list[@]}"; do [ "$policy" = "$key" ] && known=1; done
    ((known)) || { echo "benchmark_policies: --episodes names '$key', which is not in --policies $policies" >&2; exit 2; }
    count[$key]=$n
  else
    default_count=$n
  fi
done
for policy in "${list[@]}"; do
  [ -n "${count[$policy]:-}" ] || count[$policy]=$default_count
  [ -n "${count[$policy]}" ] || { echo "benchmark_policies: --episodes gives no count for '$policy' (add $policy=N or a plain N)" >&2; exit 2; }
done

[ -x "$bin/keepaway_player" ] || { echo "benchmark_policies: $bin/keepaway_player not found (build first or pass --bin)" >&2; exit 2; }
if [ -z "$server_cmd" ]; then
  [ -x "$bin/minisim" ] || { echo "benchmark_policies: $bin/minisim not found (build first or pass --server-cmd)" >&2; exit 2; }
  server_cmd="$bin/minisim"
  server_name=minisim
else
  server_name=$(basename "${server_cmd%% *}")
fi
real_rcss=0
case "$server_name" in rcssserver*) real_rcss=1 ;; esac
out=${out:-"$root/benchmark_results/$(date -u +%Y%m%dT%H%M%SZ)"}
mkdir -p "$out"
source "$root/scripts/lib_match.sh"

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

# Runs one match of policy $1 for $3 episodes with seed $4; appends its episode lines to $out/<tag>.episodes and keeps
# its .kwy log as $out/<tag>.<match>.kwy ($5).
run_match() {
  local policy=$1 tag=$2 n=$3 seed=$4 match=$5
  local work; work=$(mktemp -d)
  local port; port=$(ka_free_port)
  local extra=() env_vars=()
  # minisim stops by itself after N episodes; a real rcssserver is stopped once its log has N lines.
  if [ "$server_name" = minisim ]; then extra=(--max-episodes "$n" --seed "$seed"); fi
  # shellcheck disable=SC2207
  if ((real_rcss)); then env_vars=($(ka_rcssserver_env "$work/home")); fi
  # shellcheck disable=SC2046,SC2086
  env "${env_vars[@]}" $server_cmd $(ka_classic_server_args "$port" "$work") server::keepaway_start=2 "${server_args[@]}" \
    "${extra[@]}" >"$work/server.log" 2>&1 &
  local server=$!
  pids=("$server")
  local names=(keeper1 keeper2 keeper3 taker1 taker2)
  # The join chain: player j joins once player j-1 has had gaps[j-1] thinks (keepers first, in number order).
  local gaps; read -r -a gaps <<<"$(ka_join_gaps "$bin" "$seed" 4)"
  printf '%s\t%s\t%s\n' "$tag" "$match" "${gaps[*]}" >>"$out/joins.tsv"
  # Players whose init finds no server give up after 3 s: start them once the server listens.
  if ! ka_wait_udp_port "$port" 20; then
    echo "benchmark_policies: the server ($server_name) did not bind UDP port $port within 20 s; its log, $work/server.log:" >&2
    tail -20 "$work/server.log" >&2
    exit 1
  fi
  local j chain
  for j in 0 1 2 3 4; do
    chain=()
    ((j > 0)) && chain+=(--join-after "$work/join.$j")
    ((j < 4)) && chain+=(--signal-join "$work/join.$((j + 1)):${gaps[j]}")
    if ((j < 3)); then
      "$bin/keepaway_player" --role keeper --keepers 3 --takers 2 --port "$port" --team keepers --policy "$policy" \
        --seed $((seed * 100 + j + 1)) --server-timeout-ms 4000 --log-level warn "${chain[@]}" "${player_args[@]}" "${keeper_args[@]}" \
        >"$work/${names[j]}.log" 2>&1 &
    else
      "$bin/keepaway_player" --role taker --keepers 3 --takers 2 --port "$port" --team takers \
        --seed $((seed * 100 + 10 + j - 2)) --server-timeout-ms 4000 --log-level warn "${chain[@]}" "${player_args[@]}" \
        >"$work/${names[j]}.log" 2>&1 &
    fi
    pids+=("$!")
  done
  local kwy="$work/kwy.kwy" j rc
  while kill -0 "$server" 2>/dev/null; do
    if [ "$server_name" != minisim ] && [ -f "$kwy" ] && [ "$(grep -cv '^#' "$kwy")" -ge "$n" ]; then
      kill "$server" 2>/dev/null || true
      break
    fi
    for j in "${!names[@]}"; do
      if ! kill -0 "${pids[j + 1]}" 2>/dev/null; then
        rc=0; wait "${pids[j + 1]}" 2>/dev/null || rc=$?
        echo "benchmark_policies: player ${names[j]} ($policy on $server_name) exited early (exit $rc); its log, $work/${names[j]}.log:" >&2
        tail -20 "$work/${names[j]}.log" >&2
        exit 1
      fi
    done
    sleep 0.5
  done
  rc=0; wait "$server" 2>/dev/null || rc=$?
  for p in "${pids[@]:1}"; do wait "$p" 2>/dev/null || true; done
  pids=()
  local got=0
  [ -f "$kwy" ] && got=$(grep -cv '^#' "$kwy" || true)
  if [ "$got" -lt "$n" ] || { [ "$server_name" = minisim ] && [ "$rc" -ne 0 ]; }; then
    echo "benchmark_policies: server $server_name ($policy) exited (exit $rc) after $got of $n episodes; its log, $work/server.log:" >&2
    # rcssserver prints its whole help after a bad option: show the error lines if there are any.
    if grep -qi error "$work/server.log"; then grep -i error "$work/server.log" | head -10 >&2; else tail -20 "$work/server.log" >&2; fi
    exit 1
  fi
  grep -v '^#' "$kwy" | head -n "$n" >>"$out/$tag.episodes"
  cp "$kwy" "$out/$tag.$match.kwy"
  rm -rf "$work"
}

# Runs policy $1 for $3 episodes in $matches matches (seeds seed*1000 + match).
run_policy() {
  local policy=$1 tag=$2 n=$3 m k
  local per=$(( (n + matches - 1) / matches )) left=$n
  : >"$out/$tag.episodes"
  for ((m = 1; m <= matches && left > 0; m++)); do
    k=$(( left < per ? left : per ))
    run_match "$policy" "$tag" "$k" $(( seed * 1000 + m )) "$m"
    left=$(( left - k ))
  done
}

printf 'policy\tmatch\tjoin_gaps_thinks\n' >"$out/joins.tsv"
csv="$out/benchmark.csv"
echo "policy,episodes,mean_s,std_s,ci95_s,taken,out" >"$csv"
printf 'policy\tepisodes_file\tcycle_s\n' >"$out/policies.tsv"
declare -A used_tags=()
for policy in "${list[@]}"; do
  # The file names of a policy's outputs: nn:dir/x.json -> nn_x.json; a name taken already (x.json of another
  # folder) gets _2, _3, ... so that no policy's episodes overwrite another's.
  tag=$(echo "$policy" | sed -E 's/^(nn|sarsa):.*\//\1_/; s/[^A-Za-z0-9_.-]/_/g')
  base=$tag k=2
  while [ -n "${used_tags[$tag]:-}" ]; do tag="${base}_$k" k=$((k + 1)); done
  used_tags[$tag]=1
  echo "benchmark_policies: $policy, ${count[$policy]} episodes on $server_name ..." >&2
  t0=$(date +%s)
  run_policy "$policy" "$tag" "${count[$policy]}"
  echo "benchmark_policies: $policy done in $(( $(date +%s) - t0 )) s" >&2
  awk -F'\t' -v p="$policy" -v cs="$cycle_s" 'NF >= 5 { n++; d = $4 * cs; s += d; ss += d * d; c[$5]++ }
    END { m = s / n; v = n > 1 ? (ss - n * m * m) / (n - 1) : 0; if (v < 0) v = 0; sd = sqrt(v);
          printf "%s,%d,%.3f,%.3f,%.3f,%d,%d\n", p, n, m, sd, 1.96 * sd / sqrt(n), c["t"], c["o"] }' \
    "$out/$tag.episodes" >>"$csv"
  printf '%s\t%s\t%s\n' "$policy" "$tag.episodes" "$cycle_s" >>"$out/policies.tsv"
done

echo
extra_note=""
((${#server_args[@]} + ${#player_args[@]} + ${#keeper_args[@]})) &&
  extra_note=" [${server_args[*]}${server_args[*]:+ }${player_args[*]}${player_args[*]:+ }${keeper_args[*]}]"
echo "keeper policy benchmark: 3v2, 20 x 20, synchronous, $server_name ($(uname -m), $(nproc) cores)$extra_note"
awk -F, 'NR == 1 { printf "%-24s %8s %8s %8s %9s %7s %7s\n", "policy", "episodes", "mean s", "std s", "95% CI", "taken", "out"; next }
  { printf "%-24s %8d %8.2f %8.2f %9s %7d %7d\n", $1, $2, $3, $4, "+/-" sprintf("%.2f", $5), $6, $7 }' "$csv"
echo "CSV: $csv"

if command -v gnuplot >/dev/null 2>&1; then
  files="" names=""
  while IFS=$'\t' read -r policy file cs; do
    [ "$policy" = policy ] && continue
    files+="${files:+ }$out/$file" names+="${names:+ }${file%.episodes}"
  done <"$out/policies.tsv"
  gnuplot -e "csv='$csv'; png='$out/benchmark.png'; server='$server_name'; files='$files'; names='$names'; cycle_s=$cycle_s" \
    "$root/scripts/plot_benchmark.gp" && echo "chart: $out/benchmark.png"
else
  echo "benchmark_policies: gnuplot not found (apt-get install gnuplot-nox): no chart" >&2
fi
