#!/usr/bin/env python3
"""Writes hand-written keepers of the trainer's tied-pass layout with a hidden layer (`--tied-passes --hidden 2
--biases`, policies/FORMAT.md) into DIR: hold while the nearest taker is farther than TH metres, or while no teammate
is open by A0 degrees; otherwise pass to the most open teammate. Hold network: 5 tanh(g (d(K1, T1) - TH) / 10) + 5;
pass network: 5 tanh(g (ang - A0) / 90) + 0.05 tanh(ang / 90), so an open teammate scores about 5, a closed one -5
and the holder 10 or 0. With g = 10 every number is a gene within [-10, 10]; g = 50 makes the steps sharper.
Usage: make_rules.py DIR (then build/bin/evaluate_policy --policies hand,nn:DIR/rule_...json,...)."""
import itertools
import json
import pathlib
import sys

N, HIDDEN = 3, 2
HOLDER = [0, 3, 4, 7, 8]                              # d(K1, C), d(K1, T1), d(K1, T2), d(T1, C), d(T2, C)
TEAMMATE = {2: [1, 5, 9, 11], 3: [2, 6, 10, 12]}       # d(K1, Ki), d(Ki, C), min d(Ki, T), open angle of Ki


def network(th, a0, g):
    w1 = [[0.0] * 13 for _ in range(N * HIDDEN)]
    b1 = [0.0] * (N * HIDDEN)
    w1[0][HOLDER[1]] = g                 # hold unit 0: d(K1, T1), scaled x 0.1
    b1[0] = -g * th / 10
    for i, own in TEAMMATE.items():
        u = (i - 1) * HIDDEN
        w1[u][own[3]] = g                # pass unit 0: the open angle, scaled x 1/90
        b1[u] = -g * a0 / 90
        w1[u + 1][own[3]] = 1.0          # pass unit 1: the open angle again, a tie-breaker
    w2 = [[0.0] * (N * HIDDEN) for _ in range(N)]
    w2[0][0] = 5.0
    for i in TEAMMATE:
        w2[i - 1][(i - 1) * HIDDEN] = 5.0
        w2[i - 1][(i - 1) * HIDDEN + 1] = 0.05
    layers = [{"weights": w1, "biases": b1}, {"weights": w2, "biases": [5.0, 0.0, 0.0]}]
    return {"format": "keepaway-policy", "format_version": 1, "keepers": N, "takers": 2,
            "layer_sizes": [13, N * HIDDEN, N], "activation": "tanh", "output_activation": "linear",
            "input_scaling": {"offset": [0.0] * 13, "scale": [0.1] * 11 + [1 / 90, 1 / 90]},
            "blocks": [{"uniform": k, "layers": layers} for k in range(1, N + 1)],
            "provenance": {"command": f"make_rules.py: hold beyond {th} m or with nobody open by {a0} deg, gain {g}"}}


if len(sys.argv) != 2:
    sys.exit(__doc__)
out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
for th, a0, g in itertools.product((3.9, 4.1, 4.3, 4.5), (12, 16, 20, 24), (10, 50)):
    (out / f"rule_{th}_{a0}_g{g}.json").write_text(json.dumps(network(th, a0, g), indent=1))
