#!/usr/bin/env python3
"""What a frozen Motor Map can do on the measured speed landscape (idealised, noise-free).

Usage: python3 scripts/frozen_map_model.py LANDSCAPE.csv [--scale S]   (a landscape study's
landscape_base.csv: `hexafly --headless study landscape --seeds 1-3`, or the paper report's
landscape/landscape.csv; S: the error in BL/s at which a frozen map's step reaches full size,
learning.frozen_error_scale_bl_s, 0.125 by default as in hexafly; 0.25 is the learning's).
Standard library only.

Reads a landscape study's CSV (phi2, phi3, speed_mean_bl_s on a 15-degree grid) and plays
frozen controllers on its bilinear, periodic interpolation:
  blind:  a map with the error as its only input: one direction d+ when too fast, d- when
          too slow, step = min(1, |e|/S) * L (the error-scaled rule); every pair of the
          36 x 36 directions is tried.
  tiles:  a 3 x 3 map with the phases as input (neurons at the tile centres), each neuron's
          direction the tile's mean descent direction, step = clamp(e/S, -1, 1) * L (the default rule).
  local:  an oracle that steps down the local gradient (upper bound).
Reports, per start, the fraction of direction pairs that reach the band within 33
iterations (150 s), and the tile map's and the oracle's outcome."""
import csv, math, sys

args = sys.argv[1:]
SCALE = 0.125
if '--scale' in args:
    k = args.index('--scale')
    SCALE = float(args[k + 1])
    del args[k:k + 2]
rows = list(csv.DictReader(open(args[0])))
step = 15
n = 360 // step
grid = [[math.nan] * n for _ in range(n)]
for r in rows:
    i, j = int(float(r['phi2'])) // step, int(float(r['phi3'])) // step
    v = r.get('speed_mean_bl_s', r.get('speed_bl_s'))
    grid[i][j] = float(v) if v else math.nan
# points that fell in every seed: their neighbours' mean less 0.2 BL/s (a fall is slow)
for i in range(n):
    for j in range(n):
        if math.isnan(grid[i][j]):
            nb = [grid[(i + a) % n][(j + b) % n] for a, b in ((1, 0), (-1, 0), (0, 1), (0, -1))]
            nb = [x for x in nb if not math.isnan(x)]
            grid[i][j] = sum(nb) / len(nb) - 0.2

def speed(p2, p3):
    x, y = (p2 % 360) / step, (p3 % 360) / step
    i, j = int(x), int(y)
    fx, fy = x - i, y - j
    g = lambda a, b: grid[a % n][b % n]
    return ((1 - fx) * (1 - fy) * g(i, j) + fx * (1 - fy) * g(i + 1, j) + (1 - fx) * fy * g(i, j + 1)
            + fx * fy * g(i + 1, j + 1))

def grad(p2, p3, h=7.5):
    return ((speed(p2 + h, p3) - speed(p2 - h, p3)) / (2 * h), (speed(p2, p3 + h) - speed(p2, p3 - h)) / (2 * h))

STARTS = {'G1': (270, 180), 'G2': (240, 120), 'G3': (180, 0)}
TARGET, BAND, TOL, ITERS = 0.57, 0.05, 0.025, 33

def run(start, target, policy):
    p = list(start)
    for k in range(ITERS + 1):
        e = speed(*p) - target
        if abs(e) <= BAND:
            return k
        d = policy(p, e)
        p[0] += d[0]; p[1] += d[1]
    return None

def blind(dp, dm, L):
    def pol(p, e):
        if abs(e) < TOL:
            return (0, 0)
        s = min(1, abs(e) / SCALE) * L
        d = dp if e > 0 else dm
        return (s * d[0], s * d[1])
    return pol

def unit(a):
    return (math.cos(math.radians(a)), math.sin(math.radians(a)))

def tile_dirs(k=3):
    w = 360 / k
    dirs = {}
    for a in range(k):
        for b in range(k):
            gx = gy = 0
            for u in range(8):
                for v in range(8):
                    g = grad(a * w + (u + 0.5) * w / 8, b * w + (v + 0.5) * w / 8)
                    gx += g[0]; gy += g[1]
            m = math.hypot(gx, gy) or 1
            dirs[(a, b)] = (-gx / m, -gy / m)
    return dirs

def tiles(L, k=3):
    dirs, w = tile_dirs(k), 360 / k
    def pol(p, e):
        if abs(e) < TOL:
            return (0, 0)
        a, b = int((p[0] % 360) // w), int((p[1] % 360) // w)
        s = max(-1, min(1, e / SCALE)) * L
        d = dirs[(a, b)]
        return (s * d[0], s * d[1])
    return pol

def local(L):
    def pol(p, e):
        if abs(e) < TOL:
            return (0, 0)
        g = grad(*p); m = math.hypot(*g) or 1
        s = max(-1, min(1, e / SCALE)) * L
        return (-s * g[0] / m, -s * g[1] / m)
    return pol

angles = range(0, 360, 10)
for L in (10, 20, 30, 40):
    ok = {s: set() for s in STARTS}
    for a in angles:
        for b in angles:
            for s, st in STARTS.items():
                if run(st, TARGET, blind(unit(a), unit(b), L)) is not None:
                    ok[s].add((a, b))
    both = ok['G2'] & ok['G3']
    all3 = both & ok['G1']
    N = len(angles) ** 2
    print(f"L={L:2d} deg: blind maps reaching 0.57+-0.05 within 150 s: G1 {len(ok['G1'])/N:.2f}, "
          f"G2 {len(ok['G2'])/N:.2f}, G3 {len(ok['G3'])/N:.2f}, G2 and G3 {len(both)/N:.2f}, all three {len(all3)/N:.2f}")
    for k in (3, 6):
        t = {s: run(st, TARGET, tiles(L, k)) for s, st in STARTS.items()}
        print(f"   {k}x{k} tile map (ideal directions): iterations to band {t}")
    print(f"   local-gradient oracle: {({s: run(st, TARGET, local(L)) for s, st in STARTS.items()})}")

# The step rule as a proportional controller: a full step L at |e| = S BL/s moves the speed
# by about |grad v| * L, so the loop gain is |grad v| * L / S (< 1: no overshoot; < 2: stable).
slopes = []
for i in range(n):
    for j in range(n):
        a = (grid[(i + 1) % n][j] - grid[(i - 1) % n][j]) / (2 * step)
        b = (grid[i][(j + 1) % n] - grid[i][(j - 1) % n]) / (2 * step)
        slopes.append(math.hypot(a, b))
slopes.sort()
q = lambda p: slopes[int(p * (len(slopes) - 1))]
print(f"|grad v| (BL/s per deg): median {q(.5):.4f}, p90 {q(.9):.4f}, max {slopes[-1]:.4f}")
for L in (10, 20, 30, 40):
    print(f"L={L:2d} deg: loop gain {q(.5) * L / SCALE:.2f} (median slope), {q(.9) * L / SCALE:.2f} (p90), "
          f"{slopes[-1] * L / SCALE:.2f} (steepest)")
