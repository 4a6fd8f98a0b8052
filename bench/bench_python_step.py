#!/usr/bin/env python3
"""The cost of stepping hexafly from Python: Simulation.step(1) called from a Python loop
against step(n) looping in C++, on the default learn robot, after a 2 s warm-up. Prints the
median time per step of each over 9 repetitions and their ratio (the Python overhead per
step). A benchmark, not a test: run it on a quiet machine.

    PYTHONPATH=build/python python3 bench/bench_python_step.py [STEPS]"""
import statistics
import sys
import time

import hexafly

steps = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
sim = hexafly.Simulation("learn", seed=1)
sim.step(200)


def per_step(fn):
    t0 = time.perf_counter()
    fn()
    return (time.perf_counter() - t0) / steps


def python_loop():
    for _ in range(steps):
        sim.step(1)


def cpp_loop():
    sim.step(steps)


py, cpp = [], []
for _ in range(9):
    py.append(per_step(python_loop))
    cpp.append(per_step(cpp_loop))
mp, mc = statistics.median(py), statistics.median(cpp)
print(f"step(1) from Python: {mp * 1e6:.1f} us a step; step({steps}) in C++: {mc * 1e6:.1f} us a step; "
      f"ratio {mp / mc:.3f} (median of 9, {steps} steps each)")
