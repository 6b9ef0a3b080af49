#!/usr/bin/env bash
# Sets up, builds, and runs one headless 3v2 keepaway match on minisim, printing each episode's duration.
# Usage: scripts/run_match.sh [--episodes N] [--policy hand|random|hold|nn:FILE|sarsa:FILE] [--seed S] [--gif FILE]
#          [--no-setup]
#   --gif FILE  also keep the match's game log and write an animated GIF of its longest episode (build/bin/render)
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=20 policy=hand seed=1 setup=1 gif=""
while (($#)); do
  case "$1" in
    --episodes|--policy|--seed|--gif) (($# >= 2)) || { echo "run_match: $1 needs a value" >&2; exit 2; } ;;&
    --episodes) episodes=$2; shift 2 ;;
    --policy) policy=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --gif) gif=$2; shift 2 ;;
    --no-setup) setup=0; shift ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "run_match: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
((setup)) && scripts/setup.sh
source scripts/lib_match.sh
bin=build/bin
exes=(minisim keepaway_player)
[ -n "$gif" ] && exes+=(render)
for exe in "${exes[@]}"; do
  [ -x "$bin/$exe" ] || { echo "run_match: $bin/$exe is missing: run scripts/setup.sh" >&2; exit 1; }
done

work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT

port=$(ka_free_port)
game_log=()
[ -n "$gif" ] && game_log=(server::game_logging=true "server::game_log_dir=$work" server::game_log_fixed=true
  server::game_log_fixed_name=game)
# shellcheck disable=SC2046
"$bin/minisim" $(ka_classic_server_args "$port" "$work") server::keepaway_start=1 "${game_log[@]}" --max-episodes "$episodes" \
  --seed "$seed" >"$work/minisim.log" 2>&1 &
server=$!
pids+=("$server")
sleep 0.3
for i in 1 2 3; do
  "$bin/keepaway_player" --role keeper --keepers 3 --takers 2 --host 127.0.0.1 --port "$port" --team Keepers \
    --policy "$policy" --seed $((seed * 10 + i)) >"$work/keeper$i.log" 2>&1 &
  pids+=("$!")
done
sleep 0.2
for i in 1 2; do
  "$bin/keepaway_player" --role taker --keepers 3 --takers 2 --host 127.0.0.1 --port "$port" --team Takers \
    --policy hand --seed $((seed * 10 + 5 + i)) >"$work/taker$i.log" 2>&1 &
  pids+=("$!")
done

echo "run_match: 3 keepers ($policy) vs 2 takers on minisim port $port, $episodes episodes, seed $seed"
if ! wait "$server"; then
  echo "run_match: minisim failed; its log:" >&2; tail -20 "$work/minisim.log" >&2; exit 1
fi
log="$work/kwy.kwy"
[ -f "$log" ] || { echo "run_match: no episode log written" >&2; exit 1; }
awk -F'\t' '!/^#/ && NF >= 5 { n++; s += $4; printf "episode %3d  %6.1f s  (%s)\n", $1, $4 / 10, $5 }
  END { if (n) printf "mean %.2f s over %d episodes\n", s / n / 10, n }' "$log"
if [ -n "$gif" ]; then
  "$bin/render" --game-log "$work/game.rcg" --kwy "$log" --longest --gif "$gif" --scale 10 \
    || { echo "run_match: render failed" >&2; exit 1; }
fi
