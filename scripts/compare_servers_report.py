# Report of scripts/compare_servers.sh: episode durations of two servers side by side (table, CSV, PNG of the CDFs).
# Usage: /usr/bin/python3 scripts/compare_servers_report.py --out DIR [--setup TEXT] NAME_A=DIR_A NAME_B=DIR_B
# Each DIR is a benchmark_policies.sh output directory: policies.tsv lists its policies and their .episodes files
# (the .kwy episode lines: episode, start, end, duration in cycles, o|t) and the run's seconds per cycle. Writes DIR/compare_servers.csv and
# DIR/compare_servers.png; needs Debian's python3-numpy, python3-scipy and python3-matplotlib.
import argparse
import csv
import math
import os
import sys

import numpy as np
from scipy import stats

DEFAULT_CYCLE_S = 0.1  # rcssserver's simulator_step, when policies.tsv does not give the run's


def read_episodes(path, cycle_s=DEFAULT_CYCLE_S):
    """Durations in seconds and end kinds ('o' or 't') of a .episodes (or .kwy) file, cycle_s seconds a cycle."""
    durations, ends = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#"):
                continue
            fields = line.split()
            if len(fields) < 5:
                continue
            durations.append(int(fields[3]) * cycle_s)
            ends.append(fields[4])
    if not durations:
        raise ValueError(f"{path}: no episode lines")
    return np.array(durations), ends


def read_run(directory):
    """{policy: (durations, ends)} in the order of DIR/policies.tsv."""
    index = os.path.join(directory, "policies.tsv")
    runs = {}
    with open(index, encoding="utf-8") as f:
        rows = csv.reader(f, delimiter="\t")
        next(rows, None)
        for row in rows:
            if len(row) >= 2:
                cycle_s = float(row[2]) if len(row) >= 3 and row[2] else DEFAULT_CYCLE_S
                runs[row[0]] = read_episodes(os.path.join(directory, row[1]), cycle_s)
    if not runs:
        raise ValueError(f"{index}: no policies")
    return runs


def summary(durations, ends):
    n = len(durations)
    sd = float(np.std(durations, ddof=1)) if n > 1 else 0.0
    return {
        "episodes": n,
        "mean_s": float(np.mean(durations)),
        "std_s": sd,
        "ci95_s": 1.96 * sd / math.sqrt(n),
        "taken_share": ends.count("t") / n,
        "out_share": ends.count("o") / n,
    }


FIELDS = ["episodes", "mean_s", "std_s", "ci95_s", "taken_share", "out_share"]


def compare(runs_a, runs_b):
    """One row per policy found in both runs: the two summaries, the mean ratio a/b and the two-sample KS test."""
    rows = []
    for policy, (dur_a, ends_a) in runs_a.items():
        if policy not in runs_b:
            print(f"compare_servers_report: {policy} is missing from the second run; left out", file=sys.stderr)
            continue
        dur_b, ends_b = runs_b[policy]
        ks = stats.ks_2samp(dur_a, dur_b)
        sa, sb = summary(dur_a, ends_a), summary(dur_b, ends_b)
        rows.append({"policy": policy, "a": sa, "b": sb, "ratio": sa["mean_s"] / sb["mean_s"],
                     "ks_d": float(ks.statistic), "ks_p": float(ks.pvalue), "dur_a": dur_a, "dur_b": dur_b})
    return rows


def print_table(rows, name_a, name_b, setup):
    cols = f"{'eps':>5} {'mean s':>7} {'std s':>6} {'95% CI':>8} {'taken':>6} {'out':>6}"
    print(f"keepaway episode durations, {name_a} vs {name_b}" + (f" ({setup})" if setup else ""))
    print(f"{'':<14}" + "".join(f"  {(' ' + name + ' ').center(len(cols), '-')}" for name in (name_a, name_b)))
    print(f"{'policy':<14}  {cols}  {cols}  {'ratio':>6} {'KS D':>6} {'KS p':>8}")
    for r in rows:
        line = f"{r['policy']:<14}"
        for s in (r["a"], r["b"]):
            line += (f"  {s['episodes']:5d} {s['mean_s']:7.2f} {s['std_s']:6.2f} {'+/-' + format(s['ci95_s'], '.2f'):>8}"
                     f" {100 * s['taken_share']:5.1f}% {100 * s['out_share']:5.1f}%")
        line += f"  {r['ratio']:6.3f} {r['ks_d']:6.3f} {r['ks_p']:8.3g}"
        print(line)
    print(f"ratio = mean {name_a} / mean {name_b}; KS D and p: two-sample Kolmogorov-Smirnov test of the durations;"
          " taken/out: shares of the episodes")


def write_csv(rows, name_a, name_b, path):
    header = ["policy"] + [f"{name}_{f}" for name in (name_a, name_b) for f in FIELDS]
    header += ["mean_ratio", "ks_statistic", "ks_pvalue"]
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            values = [r["policy"]]
            for s in (r["a"], r["b"]):
                values += [s["episodes"]] + [f"{s[f]:.6g}" for f in FIELDS[1:]]
            values += [f"{r['ratio']:.6g}", f"{r['ks_d']:.6g}", f"{r['ks_p']:.6g}"]
            w.writerow(values)


def plot(rows, name_a, name_b, setup, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = len(rows)
    fig, axes = plt.subplots(1, k, figsize=(4.8 * k, 4.4), squeeze=False)
    colours = {name_a: "#3b75af", name_b: "#d9822b"}
    for ax, r in zip(axes[0], rows):
        for name, dur, s in ((name_a, r["dur_a"], r["a"]), (name_b, r["dur_b"], r["b"])):
            x = np.sort(dur)
            y = np.arange(1, len(x) + 1) / len(x)
            ax.step(np.concatenate(([0.0], x)), np.concatenate(([0.0], y)), where="post", color=colours[name], lw=1.8,
                    label=f"{name}: n={s['episodes']}, mean {s['mean_s']:.2f} s")
            ax.axvline(s["mean_s"], color=colours[name], ls="--", lw=1)
        ax.set_title(f"{r['policy']}\nratio {r['ratio']:.3f}, KS D {r['ks_d']:.3f}, p {r['ks_p']:.3g}", fontsize=11)
        ax.set_xlabel("episode duration (s)")
        ax.set_xlim(left=0)
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=9)
    axes[0][0].set_ylabel("share of episodes at most this long")
    fig.suptitle(f"Keepaway episode durations, {name_a} vs {name_b} (empirical CDFs, dashed: means)"
                 + (f"\n{setup}" if setup else ""), fontsize=12)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Compares benchmark_policies.sh runs of two servers.")
    parser.add_argument("--out", required=True, help="directory for compare_servers.csv and compare_servers.png")
    parser.add_argument("--setup", default="", help="set-up line for the titles, e.g. '3v2, 20 x 20 m, synch_offset=80'")
    parser.add_argument("runs", nargs=2, metavar="NAME=DIR", help="a server name and its benchmark_policies.sh --out")
    args = parser.parse_args(argv)
    named = []
    for item in args.runs:
        name, sep, directory = item.partition("=")
        if not sep or not name or not directory:
            parser.error(f"expected NAME=DIR, got '{item}'")
        named.append((name, directory))
    (name_a, dir_a), (name_b, dir_b) = named
    try:
        runs_a, runs_b = read_run(dir_a), read_run(dir_b)
    except (OSError, ValueError) as e:
        print(f"compare_servers_report: {e}", file=sys.stderr)
        return 1
    rows = compare(runs_a, runs_b)
    if not rows:
        print(f"compare_servers_report: no policy in both {dir_a} and {dir_b}", file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    print_table(rows, name_a, name_b, args.setup)
    csv_path = os.path.join(args.out, "compare_servers.csv")
    png_path = os.path.join(args.out, "compare_servers.png")
    write_csv(rows, name_a, name_b, csv_path)
    plot(rows, name_a, name_b, args.setup, png_path)
    print(f"CSV: {csv_path}")
    print(f"chart: {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
