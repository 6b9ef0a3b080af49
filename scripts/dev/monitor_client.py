#!/usr/bin/python3
"""A minimal RoboCup soccer monitor client (UDP) that records what a server sends it: connects with
(dispinit version V) to HOST:PORT, answers nothing, optionally sends commands after N datagrams, and writes every
datagram it receives, one per line as "<seconds since start> <text>" (NULs stripped), to --out.

Usage: scripts/dev/monitor_client.py --port P --version V --out FILE [--seconds S] [--retry]
         [--command AFTER:TEXT]... [--host 127.0.0.1] [--quit-after N]
  --retry               resend the dispinit every 0.1 s until the server answers (it may not listen yet)
  --idle-exit S         stop once S seconds pass without a datagram (after the first); the file ends "# done"
  --command AFTER:TEXT  send TEXT once AFTER datagrams have arrived (repeatable), e.g. 5:(dispstart)
  --quit-after N        stop listening (go away without a dispbye) after N datagrams
"""
import argparse
import socket
import sys
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--version", default="4", help="monitor protocol version; 'none' sends a bare (dispinit)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--quit-after", type=int, default=0)
    ap.add_argument("--command", action="append", default=[])
    ap.add_argument("--retry", action="store_true", help="resend the dispinit every 0.1 s until the server answers")
    ap.add_argument("--idle-exit", type=float, default=0.0, help="stop after this many seconds without a datagram")
    a = ap.parse_args()
    commands = []
    for c in a.command:
        after, _, text = c.partition(":")
        if not after.isdigit() or not text:
            sys.exit(f"monitor_client: --command wants AFTER:TEXT, got {c!r}")
        commands.append((int(after), text))
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.settimeout(0.2)
    init = "(dispinit)" if a.version == "none" else f"(dispinit version {a.version})"
    server = (a.host, a.port)
    s.sendto(init.encode() + b"\0", server)
    t0 = time.time()
    n = 0
    last_init = t0
    last_datagram = t0
    with open(a.out, "w") as out:
        out.write(f"# sent {init} to {a.host}:{a.port}\n")
        while time.time() - t0 < a.seconds:
            try:
                data, addr = s.recvfrom(65536)
            except socket.timeout:
                if n > 0 and a.idle_exit and time.time() - last_datagram > a.idle_exit:
                    break
                if n == 0 and a.retry and time.time() - last_init > 0.1:  # the server may not listen yet
                    s.sendto(init.encode() + b"\0", server)
                    last_init = time.time()
                continue
            server = addr  # the server answers from the monitor's own port: commands go there
            n += 1
            last_datagram = time.time()
            text = data.replace(b"\0", b"").decode("latin-1")
            out.write(f"{time.time() - t0:.3f} {text}\n")
            for after, text in commands:
                if after == n:
                    s.sendto(text.encode() + b"\0", server)
                    out.write(f"# sent {text}\n")
            if a.quit_after and n >= a.quit_after:
                out.write("# went away\n")
                break
        out.write("# done\n")
    print(f"monitor_client: {n} datagrams from {a.host}:{a.port} -> {a.out}")


if __name__ == "__main__":
    main()
