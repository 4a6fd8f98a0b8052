#!/usr/bin/env python3
"""The Motor Map (hexafly.MotorMap, hexafly's model) against the random search of
examples/own_agent.py on the speed-control environment (hexafly's model, from G1, learn's
1500 s, a constant reference: 0.57 BL/s by default), one episode per seed and agent; one CSV
row per episode, appended to OUT.csv (made with its header when missing):

    reference_bl_s, seed, agent, trials, time_to_band_s (first trial with |e| <= 0.05 BL/s; empty: never),
    in_band_share (trials of the episode's second half with |e| <= 0.05), mean_abs_error_last_20,
    falls, failed_trials

    PYTHONPATH=build/python python3 scripts/compare_agents.py FIRST-LAST OUT.csv [REFERENCE_BL_S [DURATION_S]]

Rendered into docs/RESULTS.md ("Another learner") by scripts/render_results.py."""
import csv
import importlib.util
import pathlib
import sys

import numpy as np

import hexafly

BAND = 0.05
spec = importlib.util.spec_from_file_location(
    "own_agent", pathlib.Path(__file__).resolve().parents[1] / "examples" / "own_agent.py")
own = importlib.util.module_from_spec(spec)
spec.loader.exec_module(own)


def episode(agent, seed, duration, reference):
    env = hexafly.envs.SpeedControl(params={"duration_s": duration}, reference=reference)
    obs, info = env.reset(seed=seed)
    t, e, falls, failed = [info["t_s"]], [obs[2]], info["falls"], info["failed_trials"]
    while True:
        obs, _, terminated, truncated, info = env.step(agent.act(obs, info))
        falls += info["falls"]
        failed += info["failed_trials"]
        if info["t_s"] is not None:
            t.append(info["t_s"])
            e.append(obs[2])
        if terminated or truncated:
            break
    t, e = np.array(t), np.abs(np.array(e))
    hit = np.flatnonzero(e <= BAND)
    late = e[t >= duration / 2]
    return {"trials": len(t), "time_to_band_s": float(t[hit[0]]) if len(hit) else "",
            "in_band_share": float(np.mean(late <= BAND)), "mean_abs_error_last_20": float(np.mean(e[-20:])),
            "falls": falls, "failed_trials": failed}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    first, last = (int(x) for x in sys.argv[1].split("-"))
    reference = float(sys.argv[3]) if len(sys.argv) > 3 else 0.57
    duration = float(sys.argv[4]) if len(sys.argv) > 4 else 1500.0
    out = pathlib.Path(sys.argv[2])
    rows = []
    for seed in range(first, last + 1):
        for name, agent in (("motor_map", hexafly.MotorMap(seed=seed, params={"duration_s": duration})),
                            ("random_search", own.RandomSearch(seed))):
            r = {"reference_bl_s": reference, "seed": seed, "agent": name,
                 **episode(agent, seed, duration, reference)}
            rows.append(r)
            print(f"seed {seed} {name}: {r['trials']} trials, band at {r['time_to_band_s']} s, "
                  f"in band {r['in_band_share']:.2f}", flush=True)
    old = list(csv.DictReader(open(out))) if out.exists() else []
    tmp = out.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(old + rows)
    tmp.replace(out)


if __name__ == "__main__":
    main()
