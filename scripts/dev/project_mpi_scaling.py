#!/usr/bin/env python3
"""Projects the MPI evaluator's speed-up for N ranks from measured costs, by simulating how rank 0 hands out a
thesis-default generation's matches (FIFO, each to the first free thread, one batch at a time through rank 0).

Inputs (measured here, see the README): --episode-ms (one episode of hand-coded length on one thread, including its
share of the match start), --dispatch-us (rank 0's CPU per handed-out batch, from bench_mpi with instant fake
evaluations), --durations (a CSV with a duration_s column, e.g. evaluate_policy --csv; episode costs are drawn
from it in proportion to their durations). A generation is two evaluate() calls the GA makes one after the other:
the population's N_D matches, then the best-list candidates' N_B matches (--reevals per generation)."""
import argparse
import csv
import heapq
import sys

import numpy as np


def makespan(tasks_s, slots, dispatch_s):
    """FIFO list scheduling: task i starts on the first free slot, no earlier than rank 0 can hand it out."""
    free = [0.0] * slots
    heapq.heapify(free)
    clock = 0.0  # rank 0 hands out one batch per dispatch_s
    end = 0.0
    for t in tasks_s:
        start = max(heapq.heappop(free), clock)
        clock = start + dispatch_s
        finish = start + t
        end = max(end, finish)
        heapq.heappush(free, finish)
    return end


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--episode-ms", type=float, required=True)
    ap.add_argument("--dispatch-us", type=float, required=True)
    ap.add_argument("--durations", required=True, help="CSV with a duration_s column")
    ap.add_argument("--population", type=int, default=50)
    ap.add_argument("--nd", type=int, default=10)
    ap.add_argument("--nb", type=int, default=50)
    ap.add_argument("--reevals", type=float, default=6.0, help="best-list candidates measured again per generation")
    ap.add_argument("--episodes-per-match", type=int, default=0, help="split evaluations into matches of this many")
    ap.add_argument("--jobs", type=int, default=1, help="threads per rank")
    ap.add_argument("--ranks", default="1,2,16,64,256")
    ap.add_argument("--generations", type=int, default=200, help="generations simulated (averaged)")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    with open(a.durations) as f:
        d = np.array([float(r["duration_s"]) for r in csv.DictReader(f)])
    if d.size == 0:
        sys.exit("no durations in " + a.durations)
    cost = d / d.mean() * a.episode_ms / 1000.0  # seconds of one thread per episode
    rng = np.random.default_rng(a.seed)

    def matches(n, episodes):
        per = a.episodes_per_match if a.episodes_per_match > 0 else episodes
        out = []
        for _ in range(n):
            left = episodes
            while left > 0:
                k = min(per, left)
                out.append(float(rng.choice(cost, k).sum()))
                left -= k
        return out

    def reevals():  # a fractional mean: floor or ceil, in proportion
        low = int(np.floor(a.reevals))
        return low + int(rng.random() < a.reevals - low)

    gens = [(matches(a.population, a.nd), matches(reevals(), a.nb)) for _ in range(a.generations)]
    work = sum(sum(x) + sum(y) for x, y in gens)
    dispatch = a.dispatch_us * 1e-6
    def per_generation(slots):
        return sum(makespan(x, slots, dispatch) + makespan(y, slots, dispatch) for x, y in gens) / len(gens)

    base = per_generation(a.jobs)  # one rank
    print(f"# per generation: {a.population} matches of {a.nd} episodes, then {a.reevals:g} of {a.nb}; "
          f"episodes-per-match {a.episodes_per_match or 'all'}; {a.episode_ms} ms per episode, "
          f"{a.dispatch_us} us of rank 0 per batch; {a.jobs} thread(s) per rank")
    print("ranks,threads,s_per_generation,speedup,efficiency,rank0_busy_share")
    for ranks in [int(x) for x in a.ranks.split(",")]:
        slots = ranks * a.jobs
        t = per_generation(slots)
        batches = sum(len(x) + len(y) for x, y in gens) / len(gens)
        speedup = base / t
        print(f"{ranks},{slots},{t:.4f},{speedup:.1f},{speedup / ranks:.2f},{batches * dispatch / t:.3f}")
    print(f"# total work per generation {work / len(gens):.3f} thread-s")


if __name__ == "__main__":
    main()
