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
           "The environment `hexafly.envs.SpeedControl` (hexafly's model, 0.57 BL/s from G1, 1500 s, one trial a",
           "step) driven by the Motor Map as an agent and by a random search on the phases written in a few lines",
           "of numpy (examples/own_agent.py: a random increment scaled by the error, kept when the reward rose,",
           "else taken back), one episode per seed and agent. Time to the band: the first trial within 0.05 BL/s",
           "(an episode that never got there counts as the longest); in band: the share of the second half's",
           "trials within it; both as median (interquartile range) over the seeds, and Wilcoxon's signed-rank",
           "test between the agents on the same seeds; in band at the end: learn's criterion (mean |error| of",
           "the last 20 trials ≤ 0.05 BL/s), McNemar's exact test.", "",
           "    PYTHONPATH=build/python python3 scripts/compare_agents.py FIRST-LAST docs/results/agents/agents.csv",
           ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["agent"], {})[int(r["seed"])] = r
    seeds = sorted(set.intersection(*(set(by.get(a, {})) for a, _ in AGENTS)))
    if not seeds:
        return out + ["(no seed measured for both agents)", ""]
    out += [f"Seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} episodes per agent).", ""]
    body = []
    end = {}
    for a, name in AGENTS:
        runs = by.get(a, {})
        band = [never_is_inf(runs[s]["time_to_band_s"]) for s in seeds]
        end[a] = [number(runs[s]["mean_abs_error_last_20"]) <= 0.05 for s in seeds]
        body.append([name, median_iqr(band, 0), median_iqr([number(runs[s]["in_band_share"]) for s in seeds], 2),
                     f"{sum(end[a])}/{len(seeds)}", median_iqr([number(runs[s]["falls"]) for s in seeds], 0)])
    m, r = by.get("motor_map", {}), by.get("random_search", {})
    _, _, p_end = mcnemar(end["motor_map"], end["random_search"])
    body.append(["paired p", p_text(wilcoxon([never_is_inf(m[s]["time_to_band_s"]) for s in seeds],
                                             [never_is_inf(r[s]["time_to_band_s"]) for s in seeds])),
                 p_text(wilcoxon([number(m[s]["in_band_share"]) for s in seeds],
                                 [number(r[s]["in_band_share"]) for s in seeds])), p_text(p_end),
                 p_text(wilcoxon([number(m[s]["falls"]) for s in seeds], [number(r[s]["falls"]) for s in seeds]))])
    return out + table(["agent", "time to the band (s)", "in band, second half", "in band at the end", "falls"],
                       body) + [""]
