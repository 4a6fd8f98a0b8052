#!/usr/bin/env python3
"""Renders docs/RESULTS.md from the measured data kept in docs/results/ (each study's study.csv,
as `hexafly --headless study` wrote it), so that no measured number is typed by hand.

    python3 scripts/render_results.py            # writes docs/RESULTS.md and the README's results table
    python3 scripts/render_results.py --check    # exit 1 if either differs from the data

What each table shows, and the command that measured its data, is in docs/results/README.md and in
the SECTIONS below. Statistics: medians with interquartile ranges over seeds; "in band" is
mean_abs_error_last_20 <= 0.05 BL/s (for track: every segment's last third within 0.05);
paired tests on the same seeds against the section's reference condition: McNemar's exact
test on in-band outcomes, Wilcoxon's signed-rank test on falls and other per-run numbers
(scipy.stats)."""
import csv
import math
import os
import sys

from results_agents import render_agents
from results_baseline import render_baseline
from results_contact import render_contact
from results_landscape import render_landscape
from results_models import render_models
from results_physics import render_solver
from results_summary import splice
from results_tables import learn_in_band, mcnemar, median_iqr, number, p_text, segments_in_band, table, wilcoxon

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUT = os.path.join(ROOT, "docs", "RESULTS.md")
README = os.path.join(ROOT, "README.md")

# The reflex's turn (docs/MODEL.md §1). Each section: a title, its studies' study.csv files
# under docs/results/ (each with the turn it ran, or None when the file varies the turn's two
# switches itself), the reference turn (paired tests are against it), the rule a run passes
# by, and the commands that measured it.
OLD = "reversed coxa, at once"
NEW = "whole leg, in swing (default)"
TURN_NAMES = {
    ("false", "false"): OLD,
    ("true", "false"): "whole leg, at once",
    ("false", "true"): "reversed coxa, in swing",
    ("true", "true"): NEW,
}
OLD_SET = "--set learning.turn_whole_leg=false --set learning.turn_in_swing=false"


def turn_name(row):
    return TURN_NAMES[(row["learning.turn_whole_leg"], row["learning.turn_in_swing"])]






def band_within(seconds):
    """The speed entered the band (0.05 BL/s) within the first `seconds` of the test."""
    def rule(row):
        return number(row.get("segment1.time_to_band_s")) <= seconds
    return rule


SECTIONS = [
    {
        "title": "Ablation: default `learn` (0.57 BL/s from G1, walled arena, 1500 s), seeds 1-20",
        "files": [("turns/ablation.csv", None)],
        "pass": learn_in_band, "pass_name": "in band (err20 ≤ 0.05)",
        "commands": ["study learn --seeds 1-20 --target 0.57 --vary learning.turn_whole_leg=false,true "
                     "--vary learning.turn_in_swing=false,true"],
    },
    {
        "title": "Default `learn` (0.57 BL/s from G1, walled arena, 1500 s), seeds 21-60",
        "files": [("turns/walls_reversed_coxa.csv", OLD), ("turns/walls_default.csv", NEW)],
        "pass": learn_in_band, "pass_name": "in band (err20 ≤ 0.05)",
        "commands": ["study learn --seeds 21-60 --target 0.57 " + OLD_SET, "study learn --seeds 21-60 --target 0.57"],
    },
    {
        "title": "`learn` at the slowest target, 0.46 BL/s from G1 (walled arena, 1500 s), seeds 1-20",
        "files": [("turns/slow_reversed_coxa.csv", OLD), ("turns/slow_default.csv", NEW)],
        "pass": learn_in_band, "pass_name": "in band (err20 ≤ 0.05)",
        "commands": ["study learn --seeds 1-20 --target 0.46 " + OLD_SET, "study learn --seeds 1-20 --target 0.46"],
    },
    {
        "title": "`learn` with the two obstacles of resources/scenarios/learn_obstacles.json (600 s), seeds 1-20",
        "files": [("turns/obstacles_reversed_coxa.csv", OLD), ("turns/obstacles_default.csv", NEW)],
        "pass": learn_in_band, "pass_name": "in band (err20 ≤ 0.05)",
        "commands": ["study resources/scenarios/learn_obstacles.json --seeds 1-20 " + OLD_SET,
                     "study resources/scenarios/learn_obstacles.json --seeds 1-20"],
    },
    {
        "title": "`track` 0.71 → 0.57 → 0.71 BL/s (Fig. 5.8; the map learned first with the same turn), seeds 11-50",
        "files": [("turns/track_reversed_coxa.csv", OLD), ("turns/track_default.csv", NEW)],
        "pass": segments_in_band([0.71, 0.57, 0.71]), "pass_name": "every segment's last third within 0.05",
        "band_segment": 2,
        "commands": ["study track --seeds 11-50 " + OLD_SET, "study track --seeds 11-50"],
    },
    {
        "title": "`generalize` to 0.57 BL/s from G2 and G3 (Fig. 5.9; the map learned first with the same turn), seeds 11-20",
        "files": [("turns/generalize_reversed_coxa.csv", OLD), ("turns/generalize_default.csv", NEW)],
        "pass": band_within(150.0), "pass_name": "in band within 150 s",
        "split": "controller.gait",
        "commands": ["study generalize --seeds 11-20 --vary controller.gait=G2,G3 " + OLD_SET,
                     "study generalize --seeds 11-20 --vary controller.gait=G2,G3"],
    },
]


def read_conditions(sec):
    """{condition name: {seed: row}}; a split column (e.g. the start gait) joins the name."""
    conds = {}
    for path, label in sec["files"]:
        full = os.path.join(ROOT, "docs", "results", path)
        if not os.path.exists(full):
            continue
        for r in csv.DictReader(open(full)):
            name = label or turn_name(r)
            if sec.get("split"):
                name = f"{r[sec['split']]}: {name}"
            conds.setdefault(name, {})[int(r["seed"])] = r
    return conds


def outcome_cells(rs, passes, band):
    falls = [number(r["falls"]) for r in rs]
    turning = [number(r.get("falls_turning")) for r in rs]
    resc = [number(r["rescues"]) for r in rs]
    esc = [number(r["reflex_escapes"]) for r in rs]
    return [str(len(rs)), f"{sum(passes)}/{len(rs)}",
            median_iqr([number(r.get("mean_abs_error_last_20")) for r in rs], 3),
            median_iqr([number(r.get(band)) for r in rs], 1),
            f"{median_iqr(falls, 0)}; max {max(falls):.0f}",
            "—" if all(math.isnan(x) for x in turning) else f"{sum(turning):.0f} of {sum(falls):.0f}",
            f"{sum(f <= 1 for f in falls)}/{len(rs)}", f"{sum(f > 3 for f in falls)}/{len(rs)}",
            f"{sum(resc):.0f} ({sum(x > 0 for x in resc)})", f"{sum(esc):.0f} ({sum(x > 0 for x in esc)})"]


def mechanics_cells(rs):
    col = lambda name, d: median_iqr([number(r.get(name)) for r in rs], d)
    return [col("turn_rate_deg_s", 1), col("turning_s", 0),
            f"{col('turn_margin_mm', 2)} / {col('walk_margin_mm', 2)}",
            f"{col('turn_unstable_share', 2)} / {col('walk_unstable_share', 3)}",
            f"{col('turn_sideways_force_ratio', 2)} / {col('walk_sideways_force_ratio', 2)}"]


def paired_cells(sec, ref, runs):
    common = [s for s in sorted(runs) if s in ref]
    f, l, p = mcnemar([sec["pass"](ref[s]) for s in common], [sec["pass"](runs[s]) for s in common])
    paired = lambda name: p_text(wilcoxon([number(ref[s].get(name)) for s in common],
                                          [number(runs[s].get(name)) for s in common]))
    return [f"{f}, {l}, {p_text(p)}", paired("mean_abs_error_last_20"), paired(band_column(sec)), paired("falls")]


def band_column(sec):
    return f"segment{sec.get('band_segment', 1)}.time_to_band_s"


def render_turn_section(sec):
    conds = read_conditions(sec)
    out = [f"### {sec['title']}", ""]
    out += ["    hexafly --headless " + c for c in sec["commands"]] + [""]
    if not conds:
        return out + ["(not measured yet)", ""]
    outcomes, mechanics, pairs = [], [], []
    for name, runs in conds.items():
        prefix = name.split(": ")[0] + ": " if sec.get("split") else ""
        ref = conds.get(prefix + OLD, {})
        rs = [runs[s] for s in sorted(runs)]
        outcomes.append([name] + outcome_cells(rs, [sec["pass"](r) for r in rs], band_column(sec)))
        mechanics.append([name] + mechanics_cells(rs))
        if not name.endswith(OLD) and any(s in ref for s in runs):
            pairs.append([name] + paired_cells(sec, ref, runs))
    band = "time to band (s)" if sec.get("band_segment", 1) == 1 else f"segment {sec['band_segment']}'s time to band (s)"
    out += table(["turn", "n", sec["pass_name"], "err20 (BL/s)", band, "falls per run",
                  "falls begun in a turn", "runs with ≤ 1 fall", "runs with > 3 falls", "rescues (runs)",
                  "escapes (runs)"], outcomes) + [""]
    out += table(["turn", "turn rate (°/s)", "time turning (s)", "stability margin (mm), turning / walking",
                  "CoM outside the support polygon, turning / walking",
                  "feet's sideways / vertical force, turning / walking"], mechanics) + [""]
    if pairs:
        out += ["Paired with the reversed coxa on the same seeds:", ""]
        out += table(["turn", sec["pass_name"] + ": fixed, lost, p", "err20 p", "time to band p", "falls p"],
                     pairs) + [""]
    return out


GAIT_FALLS = {
    "title": "The falls the default turn leaves: phase pairs where the gait tips over on an open floor",
    "file": "turns/gait_falls_open_floor.csv",
    "command": 'study walk --seeds 1-10 --duration 120 --set arena.walls=false --vary '
               '"controller.phases_deg=300,135;305,125;309,139;315,125;316,71;17,105;300,180"',
    "text": ["A 120-s walk with no wall and no reflex at each phase pair: the first four are where the",
             "default turn's remaining falls began (seconds after any turn, found in the runs'",
             "trajectories); the next two, where seeds with such falls settled; (300°, 180°) is G1."],
}


def render_gait_falls(sec):
    rows = list(csv.DictReader(open(os.path.join(ROOT, "docs", "results", sec["file"]))))
    by = {}
    for r in rows:
        by.setdefault(r["controller.phases_deg"], []).append(r)
    out = [f"### {sec['title']}", "", "    hexafly --headless " + sec["command"], ""] + sec["text"] + [""]
    body = [[f"({p.replace(',', '°, ')}°)", str(len(rs)), f"{sum(r['upright'] == '1' for r in rs)}/{len(rs)}",
             median_iqr([number(r["speed_bl_s"]) for r in rs], 3)] for p, rs in by.items()]
    return out + table(["phases (φ2, φ3)", "n", "upright after 120 s", "speed (BL/s)"], body) + [""]


def header():
    lines = ["# Results", "",
             "Rendered by `python3 scripts/render_results.py` from the data in `docs/results/` (each table's",
             "command wrote its CSV); do not edit by hand. Medians (interquartile range) over seeds;",
             "paired tests on the same seeds against the table's reference: McNemar's exact test",
             "(runs fixed, runs lost, p) on passing, Wilcoxon's signed-rank test on err20, the time",
             "to the band and falls.", "",
             "The data measured before the motors' torque bounds reached ODE only when needed",
             "(`physics.torque_limit_rows=when_reached`, the default since \"Fidelity of the faster paths\"",
             "below) ran with every motor row bounded: add `--set physics.torque_limit_rows=always` to a",
             "command to repeat its runs bit for bit; the default gives the same solution with other",
             "rounding.", "",
             "A table whose commands name no model or map settings ran under `hexafly`'s default of its time;",
             "departures that have since left the default (\"Departures that left the default\" lists them, with",
             "the values that repeat them) were in it: the paired comparisons inside such a table hold between",
             "its conditions, on that default. Where the section says so, its data were measured again under",
             "the current one.", ""]
    return lines


TURN_INTRO = ["How the reflex turns the robot away from a wall: docs/MODEL.md §1. Each table pairs the",
             "default turn (the whole leg's stride reversed, changed only while a leg swings) with the",
             "reversed-coxa turn (`" + OLD_SET + "`) on the same seeds.",
             "A fall is a tip-over past 60° for 1 s, after which the robot is put back on its feet;",
             "*begun in a turn*: its tip-over began within 0.5 s of the reflex turning. Rescues: a",
             "robot blocked both ways lifted out; escapes: a blocked turn that turned the other way.",
             "The second table is over the upright steps of each run: the turn rate towards the side",
             "asked, the static stability margin (centre of mass to the support polygon's edge,",
             "negative outside), the share of steps with the centre of mass outside the support",
             "polygon (or no foot down), and the feet's summed sideways over vertical contact force.",
             ""]


def render():
    lines = header()
    lines += render_models(ROOT)
    lines += render_contact(ROOT)
    lines += render_baseline(ROOT)
    lines += render_landscape(ROOT)
    lines += render_agents(ROOT)
    lines += render_solver(ROOT)
    lines += ["## The avoidance reflex's turn", ""] + TURN_INTRO
    for sec in SECTIONS:
        lines += render_turn_section(sec)
    lines += render_gait_falls(GAIT_FALLS)
    return "\n".join(lines) + "\n"


def main(argv):
    """RESULTS.md, and the README's results table between its markers."""
    readme = open(README).read()
    outputs = [(OUT, render()), (README, splice(readme, ROOT))]
    if "--check" in argv:
        for path, text in outputs:
            old = open(path).read() if os.path.exists(path) else ""
            if old != text:
                print(f"{path} differs from what docs/results/ renders: run python3 scripts/render_results.py",
                      file=sys.stderr)
                return 1
        return 0
    for path, text in outputs:
        with open(path + ".tmp", "w") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
