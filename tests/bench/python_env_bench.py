#!/usr/bin/python3
"""Steps per second of the Python package's environments with always-hold keepers (a step is then about one cycle),
episodes reset as they end: KeepawayEnv on the episodes of seeds 1, 2, 3, ... (those build/bin/bench_inprocess
--benchmark_filter=KeepawayEnvSteps/1 plays in C++; pass its time per step as --cpp-us-per-step for the binding's
overhead), and VectorEnv on 1 and 2 envs (env steps in all, each match on its own thread). A benchmark, not a test.

Usage: PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_env_bench.py [--seconds 10] [--cpp-us-per-step US]
"""
import argparse
import time

import numpy as np

import keepaway


def bench_env(seconds):
    env = keepaway.KeepawayEnv(seed=1)
    seed = 1
    env.reset(seed=seed)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        _, _, terminated, truncated, _ = env.step(0)
        steps += 1
        if terminated or truncated:
            seed += 1
            env.reset(seed=seed)
    return steps / (time.perf_counter() - t0)


def bench_vector(n, seconds):
    venv = keepaway.VectorEnv(n, seed=1)
    venv.reset()
    hold = np.zeros(n, dtype=np.int64)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        venv.step(hold)
        steps += n
    return steps / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--cpp-us-per-step", type=float, default=None)
    a = ap.parse_args()
    one = bench_env(a.seconds)
    print(f"KeepawayEnv:          {one:8.0f} steps/s ({1e6 / one:.1f} us per step)")
    for n in (1, 2):
        v = bench_vector(n, a.seconds)
        print(f"VectorEnv({n}):         {v:8.0f} env steps/s")
    if a.cpp_us_per_step:
        print(f"binding overhead:     {1e6 / one - a.cpp_us_per_step:8.1f} us per step "
              f"(C++ KeepawayEnv {a.cpp_us_per_step:.1f} us per step)")


if __name__ == "__main__":
    main()
