#!/usr/bin/env bash
# Records our agents (3 hand keepers, 2 takers) on rcssserver 15.0.1 or minisim: the game log, every player's debug
# log, and keeper 1's and taker 1's datagrams (all five players' with --trace-all) as "< CYCLE TEXT" / "> CYCLE TEXT",
# all cut at game time --cycles.
# The players join in a chain with --gaps (thinks between joins; default: the seed's keepaway::join_gaps), so a recording on
# either server with the same gaps has the same see arrangement.
# Usage: scripts/dev/record_our_agents.sh --out DIR [--server rcssserver|minisim] [--offset MS] [--cycles N]
#        [--seed S] [--gaps "G1 G2 G3 G4"] [--bin DIR] [--trace-all]   (rcssserver: RCSSSERVER=/path/to/rcssserver)
set -euo pipefail
cd "$(dirname "$0")/../.."
out="" server=rcssserver offset=80 cycles=150 seed=1 bin=build/bin trace_all=0 gaps=""
while (($#)); do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --server) server=$2; shift 2 ;;
    --offset) offset=$2; shift 2 ;;
    --cycles) cycles=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --gaps) gaps=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --trace-all) trace_all=1; shift ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "record_our_agents: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "record_our_agents: --out DIR is required (see --help)" >&2; exit 2; }
case "$server" in rcssserver|minisim) ;; *) echo "record_our_agents: --server must be rcssserver or minisim" >&2; exit 2 ;; esac
[ -x "$bin/keepaway_player" ] || { echo "record_our_agents: $bin/keepaway_player is missing" >&2; exit 1; }
mkdir -p "$out/raw"
rm -f "$out"/raw/join.*  # a chain left by an earlier recording would start every player at once
out=$(cd "$out" && pwd)
raw=$out/raw
source scripts/lib_match.sh
[ -n "$gaps" ] || gaps=$(ka_join_gaps "$bin" "$seed" 4)
read -r -a gap <<<"$gaps"
((${#gap[@]} == 4)) || { echo "record_our_agents: --gaps wants 4 numbers of thinks, got '$gaps'" >&2; exit 2; }

pids=()
cleanup() { for p in "${pids[@]}"; do kill -CONT "$p" 2>/dev/null || true; kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

port=$(ka_free_port)
args="$(ka_classic_server_args "$port" "$raw") server::keepaway_start=2 server::synch_offset=$offset \
server::game_logging=true server::game_log_dir=$raw server::game_log_fixed=true server::game_log_fixed_name=rcssserver"
if [ "$server" = rcssserver ]; then
  # shellcheck disable=SC2086
  [ -x "${RCSSSERVER:-}" ] || { echo "record_our_agents: set RCSSSERVER=/path/to/rcssserver" >&2; exit 2; }
  # shellcheck disable=SC2086,SC2046
  env $(ka_rcssserver_env "$raw/home") "$RCSSSERVER" $args >"$raw/server.log" 2>&1 &
else
  # shellcheck disable=SC2086
  "$bin/minisim" $args --seed "$seed" >"$raw/server.log" 2>&1 &
fi
srv=$!
pids+=("$srv")
ka_wait_udp_port "$port" 20 || { echo "record_our_agents: the server did not bind UDP port $port within 20 s (see $raw/server.log)" >&2; exit 1; }
joined=0
player() {  # role team name level seed: the next link of the join chain
  local chain=()
  ((joined > 0)) && chain+=(--join-after "$raw/join.$joined")
  ((joined < 4)) && chain+=(--signal-join "$raw/join.$((joined + 1)):${gap[joined]}")
  "$bin/keepaway_player" --role "$1" --keepers 3 --takers 2 --port "$port" --team "$2" --policy hand --seed "$5" \
    --log-level "$4" --server-timeout-ms 4000 "${chain[@]}" >"$raw/$3.log" 2>&1 &
  pids+=("$!")
  joined=$((joined + 1))
}
others=debug traced="keeper1 taker1"
if ((trace_all)); then others=trace traced="keeper1 keeper2 keeper3 taker1 taker2"; fi
player keeper keepers keeper1 trace $((seed * 10 + 1))
player keeper keepers keeper2 "$others" $((seed * 10 + 2))
player keeper keepers keeper3 "$others" $((seed * 10 + 3))
player taker takers taker1 trace $((seed * 10 + 6))
player taker takers taker2 "$others" $((seed * 10 + 7))
players=("${pids[@]:1}")
# Past game time $cycles + 20 the players are paused, so that the server waits for their (done) instead of writing the
# game log, and only then is the server stopped: stopped while it writes a show, rcssserver leaves that line cut short.
deadline=$((SECONDS + 120 + cycles / 10))  # slow when the cores are shared: 10 cycles/s
until grep -q "\] belief $((cycles + 20)) " "$raw/keeper1.log" 2>/dev/null; do
  kill -0 "$srv" 2>/dev/null || { echo "record_our_agents: the server died; see $raw/server.log" >&2; exit 1; }
  ((SECONDS < deadline)) || { echo "record_our_agents: keeper 1 did not reach game time $((cycles + 20)) in $((120 + cycles / 10)) s" >&2; exit 1; }
  sleep 0.02
done
for p in "${players[@]}"; do kill -STOP "$p" 2>/dev/null || true; done
sleep 0.3
kill -INT "$srv" 2>/dev/null || true
wait "$srv" 2>/dev/null || true
for p in "${players[@]}"; do kill -TERM "$p" 2>/dev/null || true; kill -CONT "$p" 2>/dev/null || true; done
for p in "${players[@]}"; do wait "$p" 2>/dev/null || true; done

# Everything is cut at game time $cycles: the game log's shows (whole lines; other lines kept), the belief lines, and
# the transcripts up to the (done) of that cycle.
[ -f "$raw/kwy.kwy" ] && awk -v n="$cycles" '/^#/ || $3 + 0 <= n' "$raw/kwy.kwy" >"$out/episodes.kwy"
[ -f "$raw/rcssserver.rcg" ] && awk -v n="$cycles" '!/^\(show / || $2 + 0 <= n' "$raw/rcssserver.rcg" >"$out/game.rcg"
for who in keeper1 keeper2 keeper3 taker1 taker2; do
  sed -n 's/^.*\] \[debug\] \(belief .*\)$/\1/p' "$raw/$who.log" | awk -v n="$cycles" '$2 + 0 <= n' >"$out/${who}_beliefs.txt"
done
# "[12:00:00.000] [keepaway] [trace] recv TEXT" -> "< CYCLE TEXT", CYCLE the time of the last sense_body. The agent
# does not trace its (init ...) and (done): they are put back (the init first, a done after each think's commands).
for who in $traced; do
  team=keepers; [[ "$who" = taker* ]] && team=takers
  awk -v team="$team" 'BEGIN { print "> 0 (init " team " (version 15))" }
    { i = index($0, "] [trace] "); if (!i) next; s = substr($0, i + 10)
      if (done && s !~ /^send /) { print "> " c + 0 " (done)"; done = 0 }
      if (s ~ /^recv /) { t = substr(s, 6); if (t ~ /^\(sense_body /) { split(t, a, " "); c = a[2] }
                          print "< " c + 0 " " t; if (t == "(think)") done = 1 }
      else if (s ~ /^send /) { print "> " c + 0 " " substr(s, 6); if (done) { print "> " c + 0 " (done)"; done = 0 } } }
    END { if (done) print "> " c + 0 " (done)" }' "$raw/$who.log" |
    awk -v n="$cycles" '{ line[NR] = $0; if ($2 + 0 <= n && $3 == "(done)") last = NR }
      END { for (i = 1; i <= last; ++i) print line[i] }' >"$out/${who}.txt"
done
echo "record_our_agents: $server, synch_offset $offset, join gaps $gaps, cut at game time $cycles: $out (raw logs in $raw)"
