#!/usr/bin/python3
"""Cross-entropy search over a linear keeper policy, numpy only: the smallest learner on top of the keepaway
package. One linear layer (13 inputs x 3 actions and 3 biases, every keeper the same) is sampled around a Gaussian
mean; each candidate plays --episodes in-process episodes on the generation's common seed; the best --elite refit
the Gaussian. At the end the mean policy is measured on 1,000 fresh episodes next to always-hold, random and
hand-coded, and the learning curve goes to a PNG.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/cem_linear.py [--generations 20] [--population 24]
         [--elite 6] [--episodes 25] [--jobs 2] [--seed 1] [--out DIR]
Writes DIR/curve.csv, DIR/curve.png (needs python3-matplotlib), DIR/policy.json (policies/FORMAT.md) and prints the
final table.
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np

import keepaway

SCALE = [0.1] * 11 + [1 / 90.0] * 2  # the trainer's input scaling: 0.1 per metre, 1/90 per degree


def policy_of(theta, provenance=None):
    w = theta[:39].reshape(3, 13)
    return keepaway.linear_policy(w, theta[39:], input_scaling={"offset": [0.0] * 13, "scale": SCALE},
                                  provenance=provenance)


def score(theta, path, episodes, seed, jobs):
    keepaway.save_policy(path, policy_of(theta))
    return float(keepaway.evaluate(path, episodes=episodes, seed=seed, jobs=jobs, episodes_per_match=episodes).mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--generations", type=int, default=20)
    ap.add_argument("--population", type=int, default=24)
    ap.add_argument("--elite", type=int, default=6)
    ap.add_argument("--episodes", type=int, default=25, help="episodes per candidate and generation")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--final-episodes", type=int, default=1000)
    ap.add_argument("--out", default="cem_out")
    a = ap.parse_args()
    if not (1 <= a.elite < a.population) or a.generations < 1 or a.episodes < 1:
        sys.exit("cem_linear: need 1 <= elite < population, generations >= 1, episodes >= 1")
    os.makedirs(a.out, exist_ok=True)
    rng = np.random.default_rng(a.seed)
    print(f"cem_linear: seed {a.seed}, {a.generations} generations of {a.population}, {a.episodes} episodes each",
          flush=True)
    mean, std = np.zeros(42), np.full(42, 3.0)
    rows, t0 = [], time.time()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "candidate.json")
        for g in range(a.generations):
            seed = int(rng.integers(2**31))
            thetas = mean + std * rng.standard_normal((a.population, 42))
            scores = np.array([score(t, path, a.episodes, seed, a.jobs) for t in thetas])
            elite = thetas[np.argsort(scores)[-a.elite:]]
            mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.05  # a floor keeps the search from freezing
            rows.append((g, float(scores.mean()), float(np.sort(scores)[-a.elite:].mean()), float(scores.max()),
                         time.time() - t0))
            print(f"generation {g + 1}/{a.generations}: mean {rows[-1][1]:.2f} s, elite {rows[-1][2]:.2f} s, "
                  f"best {rows[-1][3]:.2f} s, {rows[-1][4]:.0f} s", flush=True)
    policy_path = os.path.join(a.out, "policy.json")
    keepaway.save_policy(policy_path, policy_of(mean, {"command": " ".join(sys.argv), "trainer_seed": a.seed}))
    with open(os.path.join(a.out, "curve.csv"), "w") as f:
        f.write("generation,mean_s,elite_mean_s,best_s,wall_s\n")
        for r in rows:
            f.write(",".join(f"{x:.4f}" if isinstance(x, float) else str(x) for x in r) + "\n")
    final_seed = 10**6 + a.seed  # fresh episodes: no generation drew this seed's matches
    print(f"\nfinal: {a.final_episodes} fresh episodes each (seed {final_seed})")
    results = {}
    for name, spec in (("always hold", "hold"), ("random", "random"), ("hand-coded", "hand"),
                       ("CEM linear (mean)", policy_path)):
        d = keepaway.evaluate(spec, episodes=a.final_episodes, seed=final_seed, jobs=a.jobs)
        results[name] = d
        print(f"  {name:<20} {d.mean():6.2f} s  (95 % CI +/-{1.96 * d.std(ddof=1) / np.sqrt(d.size):.2f})")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("cem_linear: no matplotlib (apt-get install python3-matplotlib): no PNG")
        return
    fig, ax = plt.subplots(figsize=(7, 4.2))
    g = [r[0] + 1 for r in rows]
    ax.plot(g, [r[1] for r in rows], label="population mean")
    ax.plot(g, [r[2] for r in rows], label=f"elite ({a.elite}) mean")
    for name, style in (("always hold", ":"), ("random", "-."), ("hand-coded", "--")):
        ax.axhline(results[name].mean(), linestyle=style, color="gray", label=f"{name} ({results[name].mean():.2f} s)")
    ax.set_xlabel("generation")
    ax.set_ylabel(f"episode duration (s), {a.episodes} episodes per candidate")
    ax.set_title(f"Cross-entropy search over a linear keeper policy (seed {a.seed})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "curve.png"), dpi=110)
    print(f"curve: {os.path.join(a.out, 'curve.png')}")


if __name__ == "__main__":
    main()
