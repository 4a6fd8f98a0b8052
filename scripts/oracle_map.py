#!/usr/bin/env python3
"""A Motor Map that knows the landscape: every tile's direction is the mean -grad v of a
measured landscape over the whole tile (a yardstick for learned maps, README "A map that knows
the whole slope").

Takes a saved tiled map (e.g. a run's track_map.json) for everything but the outputs, and a
landscape.csv of `hexafly --headless landscape`; writes the map with each neuron's w_out set to
the mean of -grad v (central differences, bilinear in between) over its tile, sampled on a 5 deg
grid, scaled to 40 deg. --unit averages unit vectors (each point's direction counts alike).
--rotate DEG turns every tile's direction by DEG, clockwise or anticlockwise at random
(--seed): a map that is wrong by a known angle everywhere, to measure how right a map must be.

    python3 scripts/oracle_map.py LANDSCAPE.csv TEMPLATE_MAP.json OUT.json [--unit]
                                  [--rotate DEG --seed N]
"""
import argparse
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from track_directions import load_landscape  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("landscape")
    ap.add_argument("template")
    ap.add_argument("out")
    ap.add_argument("--unit", action="store_true")
    ap.add_argument("--rotate", type=float, default=0.0, metavar="DEG")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    grad = load_landscape(a.landscape)
    m = json.load(open(a.template))
    rows, cols = m["params"]["rows"], m["params"]["cols"]
    if m["params"]["input_dim"] != 5 or m["params"].get("tiled_angle_radius", 0) <= 0:
        sys.exit(f"{a.template}: not a map that tiles the phase torus (input_dim 5, tiled_angle_radius > 0)")
    w2, w3 = 360.0 / cols, 360.0 / rows
    for q, n in enumerate(m["neurons"]):
        lo2, lo3 = (q % cols) * w2, (q // cols) * w3  # neuron (row, col): phi3 along rows
        s = [0.0, 0.0]
        n2, n3 = max(1, int(w2 / 5)), max(1, int(w3 / 5))
        for i in range(n2):
            for j in range(n3):
                g = grad(lo2 + (i + 0.5) * w2 / n2, lo3 + (j + 0.5) * w3 / n3)
                norm = math.hypot(*g) if a.unit else 1.0
                if norm > 0:
                    s[0] -= g[0] / norm
                    s[1] -= g[1] / norm
        if a.rotate:
            r = math.radians(a.rotate) * rng.choice((-1.0, 1.0))
            s = [s[0] * math.cos(r) - s[1] * math.sin(r), s[0] * math.sin(r) + s[1] * math.cos(r)]
        length = math.hypot(*s)
        n["w_out"] = [40.0 * s[0] / length, 40.0 * s[1] / length] if length > 0 else [0.0, 0.0]
    with open(a.out, "w") as f:
        json.dump(m, f, indent=1)


if __name__ == "__main__":
    main()
