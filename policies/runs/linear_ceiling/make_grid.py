#!/usr/bin/env python3
"""Writes the 27 policies of the linear-ceiling grid into DIR: policies/reference_linear_hold_3v2.json with its hold
bias in {-4.5, -5, -5.5}, the pass rows' weight on the open angle in {0.5, 1, 2} and on the nearest taker's distance
in {0, 0.44, 1.5}. Usage: make_grid.py DIR (then build/bin/evaluate_policy --policies hand,nn:DIR/g_...json,...)."""
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[3]
if len(sys.argv) != 2:
    sys.exit(__doc__)
out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
base = json.loads((ROOT / "policies/reference_linear_hold_3v2.json").read_text())
for hold_bias in (-4.5, -5.0, -5.5):
    for angle in (0.5, 1.0, 2.0):
        for taker in (0.0, 0.44, 1.5):
            policy = json.loads(json.dumps(base))
            for block in policy["blocks"]:
                layer = block["layers"][0]
                layer["biases"][0] = hold_bias
                layer["weights"][1][9] = layer["weights"][2][10] = taker   # min d(K_i, T) of K2, K3
                layer["weights"][1][11] = layer["weights"][2][12] = angle  # open angle of K2, K3
            policy["provenance"] = {"command": f"make_grid.py: hold bias {hold_bias}, angle {angle}, taker {taker}"}
            (out / f"g_{hold_bias:.1f}_{angle:.1f}_{taker:.2f}.json").write_text(json.dumps(policy, indent=1))
