#!/usr/bin/env bash
# A server command for the process evaluator: minisim with two monitors attached once the first episode has ended
# (after the players' joins, which the evaluator follows by counting the server's sockets): protocol 3, which goes
# away without a word after QUIT_AFTER datagrams, and protocol 4, to the end. Their datagrams go to
# OUT/monitor_v3.txt and _v4.txt (each ends "# done" once its monitor has finished). minisim replaces this shell, so
# its pid is the server's.
# Usage: minisim_with_monitors.sh MINISIM MONITOR_CLIENT QUIT_AFTER OUT MINISIM_ARGS...
set -euo pipefail
minisim=$1 client=$2 quit_after=$3 out=$4
shift 4
port=6000 log_dir=. log_name=rcssserver
for a in "$@"; do
  case "$a" in
    server::port=*) port=${a#*=} ;;
    server::keepaway_log_dir=*) log_dir=${a#*=} ;;
    server::keepaway_log_fixed_name=*) log_name=${a#*=} ;;
  esac
done
kwy="$log_dir/$log_name.kwy"
mkdir -p "$out"
(
  for _ in $(seq 1 1200); do
    [ -f "$kwy" ] && [ "$(grep -cv '^#' "$kwy" || true)" -ge 1 ] && break
    sleep 0.05
  done
  /usr/bin/python3 "$client" --port "$port" --version 3 --retry --idle-exit 2 --seconds 300 --quit-after "$quit_after" \
    --out "$out/monitor_v3.txt" >/dev/null 2>&1 &
  exec /usr/bin/python3 "$client" --port "$port" --version 4 --retry --idle-exit 2 --seconds 300 \
    --out "$out/monitor_v4.txt" >/dev/null 2>&1
) &
exec "$minisim" "$@"
