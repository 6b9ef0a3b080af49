#!/usr/bin/env bash
# Records the fixture of tests/minisim/core/physics_replay_test.cpp: our agents on rcssserver 15.0.1 (classic keepaway,
# all five players tracing their datagrams), cut at game time --cycles, as game.rcg (the game log without the 17 slots
# nobody plays), commands.txt (what each player sent for each cycle) and episodes.kwy.
# Usage: scripts/dev/record_physics_replay.sh --out DIR [--cycles N] [--seed S] [--bin DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
out="" cycles=1000 seed=1 bin=build/bin
while (($#)); do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --cycles) cycles=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "record_physics_replay: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "record_physics_replay: --out DIR is required (see --help)" >&2; exit 2; }
mkdir -p "$out"
rec=$(mktemp -d)
trap 'rm -rf "$rec"' EXIT
scripts/dev/record_our_agents.sh --out "$rec" --server rcssserver --cycles "$cycles" --seed "$seed" --bin "$bin" \
  --trace-all >/dev/null
# A disabled slot is "((l 4) 0 0 -12 -37 0 0 0 0 (v h 360) (s ...) (c ...))": state 0; drop it from every show.
python3 - "$rec/game.rcg" "$out/game.rcg" <<'PY'
import re, sys
slot = re.compile(r" \(\([lr] \d+\) \d+ 0 [^()]*\(v [^()]*\) \(s [^()]*\)(?: \(f [^()]*\))? \(c [^()]*\)\)")
with open(sys.argv[1]) as f, open(sys.argv[2], "w") as g:
    for line in f:
        g.write(slot.sub("", line) if line.startswith("(show ") else line)
PY
scripts/dev/physics_replay_commands.py --max-time "$cycles" "$rec"/keeper{1,2,3}.txt "$rec"/taker{1,2}.txt \
  >"$out/commands.txt"
cp "$rec/episodes.kwy" "$out/episodes.kwy"
echo "record_physics_replay: seed $seed, cut at game time $cycles: $out ($(du -sh "$out" | cut -f1))"
