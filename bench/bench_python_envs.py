#!/usr/bin/env python3
"""The speed-control environments stepped together: a vector of N environments (default 4) on
one C++ thread against the same vector on two, each reset and stepped K trials (default 8,
about 36 s of simulated time per environment) with zero actions. Prints the median wall time of
each over 5 repetitions and their ratio (the vector's speed-up). A benchmark, not a test: run
it on a quiet machine with at least two cores.

    PYTHONPATH=build/python python3 bench/bench_python_envs.py [N] [K]"""
import statistics
import sys
import time

import numpy as np

from hexafly.envs import SpeedControlVector

n = int(sys.argv[1]) if len(sys.argv) > 1 else 4
k = int(sys.argv[2]) if len(sys.argv) > 2 else 8


def episode(vec):
    t0 = time.perf_counter()
    vec.reset(seed=1)
    for _ in range(k):
        vec.step(np.zeros((n, 2)))
    return time.perf_counter() - t0


vectors = {t: SpeedControlVector(n, threads=t) for t in (1, 2)}
times = {1: [], 2: []}
for _ in range(5):
    for t, vec in vectors.items():
        times[t].append(episode(vec))
one, two = statistics.median(times[1]), statistics.median(times[2])
print(f"{n} environments, {k} trials each: one thread {one:.2f} s, two threads {two:.2f} s; "
      f"speed-up {one / two:.2f} (median of 5)")
