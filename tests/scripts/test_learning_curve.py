# Test of scripts/learning_curve on synthetic runs: both input kinds, the moving average's final value, the PNG and
# CSV, and bad input. Run: /usr/bin/python3 tests/scripts/test_learning_curve.py (ctest: learning_curve_test);
# exits 77 (skipped) when numpy or matplotlib is missing.
import csv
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
SCRIPT = os.path.join(ROOT, "scripts", "learning_curve")


class LearningCurve(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def run_script(self, *args):
        return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)

    def test_both_inputs_final_averages_png_and_csv(self):
        a = os.path.join(self.d, "a.csv")
        with open(a, "w") as f:  # learn_sarsa --curve: 20 episodes of 1 s, then 20 of 3 s
            f.write("episode,hours,duration_s,reason\n")
            total = 0.0
            for i in range(40):
                d = 1.0 if i < 20 else 3.0
                total += d
                f.write(f"{i + 1},{total / 3600},{d},t\n")
        b = os.path.join(self.d, "b.episodes")
        with open(b, "w") as f:  # .kwy lines: durations in cycles of 0.1 s
            f.write("# keepaway log\n")
            for i in range(30):
                f.write(f"{i + 1}\t{i * 100}\t{i * 100 + 50}\t50\to\n")
        png = os.path.join(self.d, "c.png")
        r = self.run_script("--window", "10", "--hand", "2.5", "--ref", "hand elsewhere=2.7", "--out", png, "sarsa=" + a, b)
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = {line.split()[0]: line.split() for line in r.stdout.splitlines()[1:3]}
        self.assertEqual(rows["sarsa"][1], "40")
        self.assertAlmostEqual(float(rows["sarsa"][4]), 3.0)  # the last 10 episodes' mean
        self.assertAlmostEqual(float(rows["b.episodes"][4]), 5.0)
        self.assertAlmostEqual(float(rows["b.episodes"][2]), 30 * 5.0 / 3600, places=2)
        self.assertTrue(os.path.getsize(png) > 1000)
        with open(os.path.join(self.d, "c.csv")) as f:
            curve = list(csv.DictReader(f))
        self.assertEqual({c["run"] for c in curve}, {"sarsa", "b.episodes"})

    def test_bad_input_names_the_fault(self):
        bad = os.path.join(self.d, "bad.episodes")
        with open(bad, "w") as f:
            f.write("1\t0\tx\n")
        for args, fault in ((["--window", "0", bad], "--window"), ([os.path.join(self.d, "none.csv")], "cannot read"),
                            ([bad], "bad.episodes:1"), ([], "no runs"), (["--hand", "fast", bad], "--hand"),
                            (["--ref", "2.5", bad], "--ref")):
            r = self.run_script(*args)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(fault, r.stderr, args)
        self.assertEqual(self.run_script("--help").returncode, 0)


if __name__ == "__main__":
    unittest.main()
