# Test of scripts/compare_servers_report.py on synthetic .episodes files (no server needed): table, CSV, KS, PNG.
# Run: /usr/bin/python3 tests/scripts/test_compare_servers_report.py (ctest: compare_servers_report_test); exits 77
# (skipped) when numpy, scipy or matplotlib is missing.
import csv
import os
import subprocess
import sys
import tempfile
import unittest

try:
    import numpy as np
    from scipy import stats
    import matplotlib  # noqa: F401  (the report needs it)
except ImportError as e:
    print(f"skipped: {e} (apt-get install python3-numpy python3-scipy python3-matplotlib)")
    sys.exit(77)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REPORT = os.path.join(ROOT, "scripts", "compare_servers_report.py")

# Durations in cycles and end kinds: 'hold' known by hand, 'hand' drawn with a fixed seed.
HOLD_A = [(30, "o"), (20, "t"), (40, "t"), (30, "o"), (25, "t"), (35, "o"), (30, "t"), (28, "t")]
HOLD_B = [(31, "t"), (22, "t"), (41, "o"), (29, "t"), (26, "t"), (36, "t")]
rng = np.random.default_rng(7)
HAND_A = [(int(c), "t" if rng.random() < 0.4 else "o") for c in rng.integers(20, 400, 200)]
HAND_B = [(int(c), "t" if rng.random() < 0.5 else "o") for c in rng.integers(30, 500, 150)]


def write_run(directory, episodes, cycle_s=None):
    """A benchmark_policies.sh output dir: policies.tsv and one .episodes file (tab-separated .kwy lines) a policy;
    without cycle_s the older policies.tsv of two columns."""
    os.makedirs(directory)
    with open(os.path.join(directory, "policies.tsv"), "w") as index:
        index.write("policy\tepisodes_file\n" if cycle_s is None else "policy\tepisodes_file\tcycle_s\n")
        for policy, eps in episodes.items():
            tag = policy.replace(":", "_").replace("/", "_")
            index.write(f"{policy}\t{tag}.episodes\n" if cycle_s is None else f"{policy}\t{tag}.episodes\t{cycle_s}\n")
            with open(os.path.join(directory, f"{tag}.episodes"), "w") as f:
                start = 0
                for i, (cycles, end) in enumerate(eps, 1):
                    f.write(f"{i}\t{start}\t{start + cycles}\t{cycles}\t{end}\n")
                    start += cycles


def expected(eps):
    d = np.array([c for c, _ in eps]) / 10.0
    ends = [e for _, e in eps]
    sd = np.std(d, ddof=1)
    return {"episodes": len(d), "mean_s": d.mean(), "std_s": sd, "ci95_s": 1.96 * sd / np.sqrt(len(d)),
            "taken_share": ends.count("t") / len(d), "out_share": ends.count("o") / len(d)}, d


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        write_run(os.path.join(t, "a"), {"hold": HOLD_A, "hand": HAND_A})
        # The second run lists the policies in another order and has one more, which the report leaves out.
        write_run(os.path.join(t, "b"), {"hand": HAND_B, "random": HOLD_B, "hold": HOLD_B})
        cls.out = os.path.join(t, "out")
        env = dict(os.environ, MPLCONFIGDIR=os.path.join(t, "mpl"))
        cls.proc = subprocess.run([sys.executable, REPORT, "--out", cls.out, "--setup", "3v2, test",
                                   f"minisim={t}/a", f"rcssserver={t}/b"], capture_output=True, text=True, env=env)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def rows(self):
        with open(os.path.join(self.out, "compare_servers.csv")) as f:
            return list(csv.DictReader(f))

    def test_runs(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)

    def test_csv_numbers(self):
        rows = self.rows()
        self.assertEqual([r["policy"] for r in rows], ["hold", "hand"])
        for row, (a, b) in zip(rows, [(HOLD_A, HOLD_B), (HAND_A, HAND_B)]):
            ea, da = expected(a)
            eb, db = expected(b)
            for name, e in (("minisim", ea), ("rcssserver", eb)):
                self.assertEqual(int(row[f"{name}_episodes"]), e["episodes"])
                for field in ("mean_s", "std_s", "ci95_s", "taken_share", "out_share"):
                    self.assertAlmostEqual(float(row[f"{name}_{field}"]), e[field], places=4, msg=f"{name}_{field}")
            ks = stats.ks_2samp(da, db)
            self.assertAlmostEqual(float(row["mean_ratio"]), ea["mean_s"] / eb["mean_s"], places=4)
            self.assertAlmostEqual(float(row["ks_statistic"]), ks.statistic, places=5)
            self.assertAlmostEqual(float(row["ks_pvalue"]), ks.pvalue, places=5)

    def test_known_values(self):
        hold = self.rows()[0]
        # HOLD_A: 238 cycles over 8 episodes, 5 taken; HOLD_B: 185 cycles over 6, 5 taken.
        self.assertAlmostEqual(float(hold["minisim_mean_s"]), 2.975, places=6)
        self.assertAlmostEqual(float(hold["minisim_taken_share"]), 0.625, places=6)
        self.assertAlmostEqual(float(hold["rcssserver_mean_s"]), 185 / 60, places=5)
        self.assertAlmostEqual(float(hold["rcssserver_out_share"]), 1 / 6, places=5)

    def test_table(self):
        out = self.proc.stdout
        self.assertIn("minisim", out)
        self.assertIn("rcssserver", out)
        hold_line = next(line for line in out.splitlines() if line.startswith("hold "))
        self.assertIn(" 3.08 ", hold_line)
        self.assertIn("62.5%", hold_line)
        self.assertIn("83.3%", hold_line)
        self.assertFalse(any(line.startswith("random ") for line in out.splitlines()))

    def test_cycle_length_from_policies_tsv(self):
        # A run at server::simulator_step=200 lists 0.2 s a cycle: its durations are twice as long in seconds.
        t = self.tmp.name
        write_run(os.path.join(t, "slow"), {"hold": HOLD_A}, cycle_s=0.2)
        write_run(os.path.join(t, "fast"), {"hold": HOLD_A}, cycle_s=0.1)
        out = os.path.join(t, "out_cycle")
        env = dict(os.environ, MPLCONFIGDIR=os.path.join(t, "mpl"))
        proc = subprocess.run([sys.executable, REPORT, "--out", out, f"slow={t}/slow", f"fast={t}/fast"],
                              capture_output=True, text=True, env=env)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(out, "compare_servers.csv")) as f:
            row = next(csv.DictReader(f))
        self.assertAlmostEqual(float(row["slow_mean_s"]), 2 * 2.975, places=6)
        self.assertAlmostEqual(float(row["fast_mean_s"]), 2.975, places=6)
        self.assertAlmostEqual(float(row["mean_ratio"]), 2.0, places=6)

    def test_png(self):
        png = os.path.join(self.out, "compare_servers.png")
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(png), 10000)

    def test_bad_arguments(self):
        bad = subprocess.run([sys.executable, REPORT, "--out", self.out, "just-a-dir", "x=y"], capture_output=True)
        self.assertEqual(bad.returncode, 2)
        missing = subprocess.run([sys.executable, REPORT, "--out", self.out, "a=/nonexistent", "b=/nonexistent"],
                                 capture_output=True, text=True)
        self.assertEqual(missing.returncode, 1)
        self.assertIn("policies.tsv", missing.stderr)


if __name__ == "__main__":
    unittest.main()
