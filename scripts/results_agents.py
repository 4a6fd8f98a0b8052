"""docs/RESULTS.md: another learner on the speed-control environment beside the Motor Map
(scripts/compare_agents.py; examples/own_agent.py's random search), the same seeds."""
import csv
import math
import os

from results_tables import mcnemar, median_iqr, number, p_text, table, wilcoxon

AGENTS = [("motor_map", "Motor Map (`hexafly.MotorMap`, hexafly's model)"),
          ("random_search", "random search (examples/own_agent.py)")]


EPISODE_S = 1500.0


def never_is_inf(v):
    """A time to the band; an episode that never got there: its whole length."""
    x = number(v)
    return EPISODE_S if math.isnan(x) else x


def render_agents(root):
    path = os.path.join(root, "docs", "results", "agents", "agents.csv")
    out = ["## Another learner on the speed-control task", "",
           "The environment `hexafly.envs.SpeedControl` (hexafly's model, a constant reference from G1, 1500 s, one trial a",
           "step) driven by the Motor Map as an agent and by a random search on the phases written in a few lines",
           "of numpy (examples/own_agent.py: a random increment scaled by the error, kept when the reward rose,",
           "else taken back), one episode per seed and agent. Time to the band: the first trial within 0.05 BL/s",
           "(an episode that never got there counts as the longest); in band: the share of the second half's",
           "trials within it; the mean |error| of the last 20 trials; each as median (interquartile range) over",
           "the seeds, with Wilcoxon's signed-rank test between the agents on the same seeds; in band at the end:",
           "learn's criterion (that mean ≤ 0.05 BL/s), McNemar's exact test. The start gait G1 walks close to",
           "0.57 BL/s, so there the first trials are near the band already; 0.8 BL/s needs the phases moved.",
           "Both targets were measured under the current default (the error-only map, docs/MODEL.md §2).", "",
           "    PYTHONPATH=build/python python3 scripts/compare_agents.py FIRST-LAST docs/results/agents/agents.csv REF",
           ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(float(r["reference_bl_s"]), {}).setdefault(r["agent"], {})[int(r["seed"])] = r
    for ref in sorted(by):
        out += render_reference(ref, by[ref])
    return out


def render_reference(ref, by):
    seeds = sorted(set.intersection(*(set(by.get(a, {})) for a, _ in AGENTS)))
    out = [f"### {ref:.2f} BL/s", ""]
    if not seeds:
        return out + ["(no seed measured for both agents)", ""]
    out += [f"Seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} episodes per agent).", ""]
    cols = [("time_to_band_s", 0, never_is_inf), ("in_band_share", 2, number), ("mean_abs_error_last_20", 3, number),
            ("falls", 0, number)]
    body, end = [], {}
    for a, name in AGENTS:
        runs = by.get(a, {})
        end[a] = [number(runs[s]["mean_abs_error_last_20"]) <= 0.05 for s in seeds]
        cells = [median_iqr([get(runs[s][c]) for s in seeds], d) for c, d, get in cols]
        body.append([name] + cells[:3] + [f"{sum(end[a])}/{len(seeds)}", cells[3]])
    m, r = by.get("motor_map", {}), by.get("random_search", {})
    ps = [p_text(wilcoxon([get(m[s][c]) for s in seeds], [get(r[s][c]) for s in seeds])) for c, _, get in cols]
    body.append(["paired p"] + ps[:3] + [p_text(mcnemar(end["motor_map"], end["random_search"])[2]), ps[3]])
    return out + table(["agent", "time to the band (s)", "in band, second half", "mean \\|e\\| last 20 (BL/s)",
                        "in band at the end", "falls"], body) + [""]
