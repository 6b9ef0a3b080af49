#!/usr/bin/env python3
"""Extracts, from record_our_agents.sh transcripts ("< CYCLE TEXT" / "> CYCLE TEXT"), the datagrams each player sent
for each cycle: those after its last (sense_body T) of game time T, up to its (done). Prints "T SIDE UNUM DATAGRAM".
Usage: physics_replay_commands.py [--max-time N] TRANSCRIPT... > commands.txt"""
import re
import sys


def extract(path, max_time):
    side = unum = None
    per_time = {}  # time -> datagrams after the latest sense_body of that time
    current = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            m = re.match(r"^([<>]) (\d+) (.*)$", line)
            if not m:
                continue
            way, text = m.group(1), m.group(3)
            if way == "<":
                init = re.match(r"^\(init ([lr]) (\d+) ", text)
                if init:
                    side, unum = init.group(1), int(init.group(2))
                sb = re.match(r"^\(sense_body (\d+) ", text)
                if sb:
                    current = int(sb.group(1))
                    per_time[current] = []  # a later sense_body of the same time starts the cycle again
                continue
            if current is None or text.startswith("(init ") or text == "(done)":
                continue
            per_time[current].append(text)
    if side is None:
        sys.exit(f"physics_replay_commands: no (init l|r UNUM ...) reply in {path}")
    for t in sorted(per_time):
        if max_time is not None and t > max_time:
            continue
        for d in per_time[t]:
            yield t, side, unum, d


def main(argv):
    max_time = None
    if len(argv) >= 2 and argv[0] == "--max-time":
        max_time = int(argv[1])
        argv = argv[2:]
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    rows = []
    for path in argv:
        rows.extend(extract(path, max_time))
    rows.sort(key=lambda r: (r[0], r[1], r[2]))  # stable: each player's datagrams keep their order
    print("# TIME SIDE UNUM DATAGRAM: what each player sent after its last (sense_body TIME), in sending order")
    for t, side, unum, d in rows:
        print(f"{t} {side} {unum} {d}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
