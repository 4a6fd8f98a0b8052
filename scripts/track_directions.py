#!/usr/bin/env python3
"""How well a frozen map's steps point down the speed landscape while it tracks.

For every track run folder (summary.json, track.csv, track_map.json) under the given study
condition folders, and for one segment of its profile (the second by default: the 0.57 of
0.71 -> 0.57 -> 0.71), each iteration's winner's direction w_out is compared with -grad v of a
measured landscape (landscape.csv of `hexafly --headless landscape`, central differences on
its periodic grid, bilinear in between): w_out is the step taken when the robot is too fast
(e > 0), so it should lower the speed, cos = 1. Prints the runs that miss (any segment out of
its +-0.05 band) against those that pass: the median over iterations of the cosine, the
length of the w_out used (short: the tile's rewarded directions disagreed) and the share of
iterations with cos < 0.3, with Mann-Whitney's two-sided p (normal approximation).

    python3 scripts/track_directions.py LANDSCAPE.csv STUDY/runs/COND [...] [--segment K]
"""
import argparse
import csv
import json
import math
import os
import statistics as st


def load_landscape(path):
    speed = {}
    for r in csv.DictReader(open(path)):
        speed[(float(r["phi2"]), float(r["phi3"]))] = float(r["speed_bl_s"])
    steps = sorted({k[0] for k in speed})
    step = steps[1] - steps[0]
    n = len(steps)

    def v(i, j):
        return speed[((i % n) * step, (j % n) * step)]

    def grad_node(i, j):
        return ((v(i + 1, j) - v(i - 1, j)) / (2 * step), (v(i, j + 1) - v(i, j - 1)) / (2 * step))

    def grad(p2, p3):
        x, y = (p2 % 360) / step, (p3 % 360) / step
        i, j = math.floor(x), math.floor(y)
        fx, fy = x - i, y - j
        g = [0.0, 0.0]
        for di, dj, w in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)), (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
            a = grad_node(i + di, j + dj)
            g[0] += w * a[0]
            g[1] += w * a[1]
        return g

    return grad


def in_band(seg):
    return seg["mean_speed_bl_s"] is not None and abs(seg["mean_speed_bl_s"] - seg["target_bl_s"]) <= 0.05


def run_measures(folder, grad, k):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    w_out = [n["w_out"] for n in json.load(open(os.path.join(folder, "track_map.json")))["neurons"]]
    seg = summary["segments"][k]
    cosines, lengths = [], []
    for x in csv.DictReader(open(os.path.join(folder, "track.csv"))):
        if not (seg["start_s"] <= float(x["t"]) < seg["end_s"]) or int(x["winner"]) < 0:
            continue
        g = grad(float(x["phi2"]), float(x["phi3"]))
        w = w_out[int(x["winner"])]
        gn, wn = math.hypot(*g), math.hypot(*w)
        if gn > 1e-12 and wn > 1e-12:
            cosines.append(-(g[0] * w[0] + g[1] * w[1]) / (gn * wn))
            lengths.append(wn)
    if not cosines:
        return None
    passes = all(in_band(s) for s in summary["segments"])
    return passes, st.median(cosines), st.median(lengths), sum(c < 0.3 for c in cosines) / len(cosines)


def mann_whitney(a, b):
    u = sum((x > y) + 0.5 * (x == y) for x in a for y in b)
    n1, n2 = len(a), len(b)
    z = (u - n1 * n2 / 2) / math.sqrt(n1 * n2 * (n1 + n2 + 1) / 12)
    return math.erfc(abs(z) / math.sqrt(2))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("landscape")
    ap.add_argument("conditions", nargs="+")
    ap.add_argument("--segment", type=int, default=2, help="the segment, from 1 (default 2)")
    a = ap.parse_args()
    grad = load_landscape(a.landscape)
    rows = []
    for cond in a.conditions:
        for s in sorted(os.listdir(cond)):
            d = os.path.join(cond, s)
            if os.path.exists(os.path.join(d, "track_map.json")):
                m = run_measures(d, grad, a.segment - 1)
                if m:
                    rows.append(m)
    miss = [r for r in rows if not r[0]]
    ok = [r for r in rows if r[0]]
    if not miss or not ok:
        print(f"{len(ok)} pass, {len(miss)} miss: nothing to compare")
        return
    for name, k in (("median cos(w_out, -grad v)", 1), ("median |w_out| used (deg)", 2), ("share of cos < 0.3", 3)):
        print(f"{name}: misses {st.median(r[k] for r in miss):.3f} (n {len(miss)}), "
              f"passes {st.median(r[k] for r in ok):.3f} (n {len(ok)}), "
              f"Mann-Whitney p = {mann_whitney([r[k] for r in miss], [r[k] for r in ok]):.2g}")


if __name__ == "__main__":
    main()
