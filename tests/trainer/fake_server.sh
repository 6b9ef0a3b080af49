#!/usr/bin/env bash
# Fake rcssserver-compatible server for trainer tests: takes the trainer's server:: tokens, --max-episodes N and
# --seed S, and writes a .kwy log of N episodes whose durations follow from the seed. Leading options pick a fault:
#   --mode ok | crash | crash-once | hang | hang-once | partial   (the "-once" faults hit only a match's attempt 1)
#   --delay SECONDS   pause before writing the log (a slow match)
set -u
mode=ok; delay=0; n=1; seed=1; dir=.; name=rcssserver
while [ $# -gt 0 ]; do
  case "$1" in
    --mode) mode=$2; shift 2 ;;
    --delay) delay=$2; shift 2 ;;
    --max-episodes) n=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    server::keepaway_log_dir=*) dir=${1#*=}; shift ;;
    server::keepaway_log_fixed_name=*) name=${1#*=}; shift ;;
    *) shift ;;
  esac
done
first=false
case "$PWD" in *-a1) first=true ;; esac
case "$mode" in
  crash) exit 3 ;;
  crash-once) if $first; then exit 3; fi ;;
  hang) exec sleep 600 ;;
  hang-once) if $first; then exec sleep 600; fi ;;
esac
sleep "$delay"
log="$dir/$name.kwy"
{
  printf '# Keepers: 3\n# Takers:  2\n# Region:  20 x 20\n#\n'
  start=0
  count=$n
  if [ "$mode" = partial ]; then count=$((n - 1)); fi
  for ((i = 1; i <= count; i++)); do
    d=$((5 + (seed * 7 + i * 13) % 40))
    printf '%d\t%d\t%d\t%d\to\n' "$i" "$start" "$((start + d))" "$d"
    start=$((start + d))
  done
} > "$log"
exit 0
