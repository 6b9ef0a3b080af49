# The examples run end to end (tiny settings): examples/cem_linear.py writes its curve, policy and final table.
import csv
import os
import subprocess
import sys

import keepaway

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_cem_linear_runs_and_writes_its_outputs(tmp_path):
    out = tmp_path / "cem"
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "cem_linear.py"), "--generations", "2",
                        "--population", "4", "--elite", "2", "--episodes", "3", "--final-episodes", "10",
                        "--jobs", "1", "--out", str(out)], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    assert "hand-coded" in r.stdout and "CEM linear (mean)" in r.stdout
    with open(out / "curve.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(x["generation"]) for x in rows] == [0, 1]
    assert all(float(x["best_s"]) >= float(x["elite_mean_s"]) >= float(x["mean_s"]) - 1e-9 for x in rows)
    assert keepaway.load_policy(out / "policy.json")["layer_sizes"] == [13, 3]
    bad = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "cem_linear.py"), "--elite", "30"],
                         capture_output=True, text=True, env=os.environ)
    assert bad.returncode != 0 and "elite" in bad.stderr
