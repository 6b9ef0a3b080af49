#!/usr/bin/env bash
# Plays the same keepaway players and policies on minisim and on a real rcssserver and compares the episode durations
# side by side: a table on stdout, compare_servers.csv and compare_servers.png (duration CDFs) in the out dir.
# Usage: scripts/compare_servers.sh [--episodes N|POLICY=N,...] [--policies hold,random,hand] [--synch-offset 80]
#          [--seed S] [--matches M] [--out DIR] [--rcssserver PATH] [--player-arg ARG]... [--keeper-arg ARG]... [--server-arg TOKEN]...
#          [--bin DIR]
#   --rcssserver   the real server (default: $RCSSSERVER); a path whose name starts with rcssserver, no spaces
#   --synch-offset server::synch_offset for both servers (default 80, the classic set-up's); a --server-arg
#                  server::synch_offset=N comes later and wins
#   --episodes, --policies, --seed, --matches, --player-arg, --keeper-arg, --server-arg, --bin: as for scripts/benchmark_policies.sh, which
#   plays each server's matches (its outputs in DIR/minisim and DIR/rcssserver); scripts/compare_servers_report.py
#   (Debian's /usr/bin/python3 with python3-numpy, python3-scipy, python3-matplotlib) writes the comparison.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
episodes=500 policies=hold,random,hand synch_offset=80 seed=1 out="" rcss=${RCSSSERVER:-} bin=""
pass=()
usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; }
while (($#)); do
  case "$1" in
    --episodes|--policies|--synch-offset|--seed|--matches|--out|--rcssserver|--player-arg|--keeper-arg|--server-arg|--bin)
      (($# >= 2)) || { echo "compare_servers: $1 needs a value" >&2; usage >&2; exit 2; } ;;&
    --episodes) episodes=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    --synch-offset) synch_offset=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --rcssserver) rcss=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --player-arg|--keeper-arg|--server-arg|--matches) pass+=("$1" "$2"); shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "compare_servers: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
if ! [[ "$synch_offset" =~ ^[0-9]{1,2}$ ]]; then
  echo "compare_servers: --synch-offset must be 0 .. 99 (ms into the cycle), got '$synch_offset'" >&2; exit 2
fi
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "compare_servers: --seed must be a non-negative integer, got '$seed'" >&2; exit 2; }
if [ -z "$rcss" ]; then
  echo "compare_servers: no rcssserver: set RCSSSERVER=/path/to/rcssserver or pass --rcssserver PATH" >&2; exit 2
fi
if [ ! -f "$rcss" ] || [ ! -x "$rcss" ]; then
  echo "compare_servers: rcssserver '$rcss' (RCSSSERVER or --rcssserver) is not an executable file" >&2; exit 2
fi
case "$rcss" in *[[:space:]]*) echo "compare_servers: the rcssserver path '$rcss' has spaces: not supported" >&2; exit 2 ;; esac
/usr/bin/python3 -c 'import numpy, scipy.stats, matplotlib' 2>/dev/null || {
  echo "compare_servers: /usr/bin/python3 lacks numpy, scipy or matplotlib:" \
    "apt-get install -y python3-numpy python3-scipy python3-matplotlib (or scripts/setup.sh --no-build)" >&2; exit 2; }

# The synch_offset in effect: ours, unless a later --server-arg sets it.
effective=$synch_offset
for ((i = 0; i < ${#pass[@]}; i += 2)); do
  [ "${pass[i]}" = --server-arg ] && [[ "${pass[i + 1]}" == server::synch_offset=* ]] && effective=${pass[i + 1]#*=}
done
out=${out:-"$root/benchmark_results/compare_$(date -u +%Y%m%dT%H%M%SZ)"}
mkdir -p "$out"
common=(--episodes "$episodes" --policies "$policies" --seed "$seed" --server-arg "server::synch_offset=$synch_offset")
common+=("${pass[@]}")
[ -n "$bin" ] && common+=(--bin "$bin")

t0=$(date +%s)
for server in minisim rcssserver; do
  server_opt=()
  [ "$server" = rcssserver ] && server_opt=(--server-cmd "$rcss")
  echo "compare_servers: $server: $policies ($episodes episodes), synch_offset=$effective ..." >&2
  mkdir -p "$out/$server"
  rc=0
  "$root/scripts/benchmark_policies.sh" "${common[@]}" "${server_opt[@]}" --out "$out/$server" \
    >"$out/$server/benchmark.txt" || rc=$?
  if ((rc)); then
    echo "compare_servers: the run on $server failed (exit $rc; the lines above say which server or player)" >&2
    ((rc == 2)) && exit 2
    exit 1
  fi
done

/usr/bin/python3 "$root/scripts/compare_servers_report.py" --out "$out" \
  --setup "3v2, 20 x 20 m, synchronous, synch_offset=$effective, seed $seed" \
  minisim="$out/minisim" rcssserver="$out/rcssserver"
echo "compare_servers: done in $(( $(date +%s) - t0 )) s" >&2
