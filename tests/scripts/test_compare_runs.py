# Test of scripts/compare_runs on synthetic run directories: the table of final gains, medians, the PNG and CSV,
# runs without a result, and bad input. Run: /usr/bin/python3 tests/scripts/test_compare_runs.py (ctest:
# compare_runs_test); exits 77 (skipped) when numpy or matplotlib is missing.
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

try:
    import numpy  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError as e:
    print(f"skipped: {e} (apt-get install python3-numpy python3-matplotlib)")
    sys.exit(77)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "compare_runs")


def make_run(directory, bests, gains=None):
    os.makedirs(directory)
    with open(os.path.join(directory, "generations.csv"), "w") as f:
        f.write("generation,best,mean,best_list_min,best_list_max,evaluations,episodes,wall_seconds\n")
        for g, b in enumerate(bests):
            f.write(f"{g},{b},{b / 2},{b - 1},{b},10,100,1.0\n")
    if gains is not None:
        bench = []
        for server, evolved, hand in gains:
            bench.append({"server": server, "evolved": {"episodes": 100, "mean_s": evolved, "std_s": 1, "ci95_s": 0.2},
                          "hand": {"episodes": 100, "mean_s": hand, "std_s": 1, "ci95_s": 0.2},
                          "gain": evolved / hand, "diff_s": evolved - hand, "diff_ci95_s": 0.28})
        with open(os.path.join(directory, "result.json"), "w") as f:
            json.dump({"best_fitness": bests[-1], "benchmark": bench}, f)


class CompareRuns(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def run_script(self, *args):
        return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)

    def test_table_medians_png_and_csv(self):
        a, b, c = (os.path.join(self.d, n) for n in ("a", "b", "c"))
        make_run(a, [10, 12, 14], [("minisim", 18.0, 15.0), ("rcssserver", 17.0, 14.0)])
        make_run(b, [11, 13, 16], [("minisim", 19.5, 15.0)])
        make_run(c, [9, 10], None)  # still running: a curve, no gain
        out = os.path.join(self.d, "cmp.png")
        r = self.run_script("--out", out, "--label", f"thesis={a},{b}", "--label", f"open={c}")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 1000)
        self.assertIn("thesis, minisim: 2 runs, gain median 1.250, range 1.200-1.300", r.stdout)
        self.assertIn("thesis, rcssserver: 1 runs, gain median 1.214", r.stdout)
        self.assertRegex(r.stdout, r"thesis\s+minisim\s+18\.00\s+15\.00\s+1\.200\s+\+3\.00 \+/-\s*0\.28")
        with open(os.path.join(self.d, "cmp.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 3)
        self.assertEqual({row["server"] for row in rows}, {"minisim", "rcssserver"})

    def test_bad_input_is_named(self):
        r = self.run_script(os.path.join(self.d, "missing"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)
        bad = os.path.join(self.d, "bad")
        os.makedirs(bad)
        with open(os.path.join(bad, "generations.csv"), "w") as f:
            f.write("x,y\n1,2\n")
        r = self.run_script(bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a trainer generations.csv", r.stderr)
        r = self.run_script("--label", "noequals")
        self.assertEqual(r.returncode, 2)
        self.assertIn("NAME=RUN_DIR", r.stderr)
        self.assertEqual(self.run_script().returncode, 2)
        self.assertEqual(self.run_script("--help").returncode, 0)


if __name__ == "__main__":
    unittest.main()
