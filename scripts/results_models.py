"""docs/RESULTS.md's section on the two models (docs/MODEL.md §2): each experiment of the paper
under `--model paper` and `--model hexafly` on the same seeds (one study per experiment, varying
the model), with the in-band count, its 95% Clopper-Pearson interval and McNemar's exact test
between the models."""
import csv
import os

from results_departures import render_departures
from results_rungs import render_rungs
from results_tables import clopper_pearson, learn_in_band, mcnemar, median_iqr, number, p_text, segments_in_band, table

SEEDS = "301-320"






EXPERIMENTS = [
    {"name": "learn 0.57 BL/s from G1", "paper": "Fig. 5.6: converges to 0.57 (from G2 or \"about 1 BL/s\")",
     "file": "learn_g1.csv", "pass": learn_in_band, "command": "study learn --target 0.57"},
    {"name": "learn 0.57 BL/s from G2", "paper": "Figs. 5.5, 5.7: learning starts from G2",
     "file": "learn_g2.csv", "pass": learn_in_band, "command": "study learn --target 0.57 --gait G2"},
    {"name": "learn 0.57 BL/s from the fastest point (135°, 225°)", "paper": "Fig. 5.6: starts at about 1 BL/s",
     "file": "learn_fast.csv", "pass": learn_in_band, "command": "study learn --target 0.57 --phases 135,225"},
    {"name": "track 0.71 → 0.57 → 0.71 BL/s", "paper": "Fig. 5.8: converges to each reference",
     "file": "track.csv", "pass": segments_in_band([0.71, 0.57, 0.71]), "command": "study track"},
    {"name": "generalize to 0.57 BL/s from G2", "paper": "Fig. 5.9: reaches 0.57 from another gait",
     "file": "generalize.csv", "split": ("controller.gait", "G2"), "pass": segments_in_band([0.57]),
     "command": "study generalize --vary controller.gait=G2,G3"},
    {"name": "generalize to 0.57 BL/s from G3", "paper": "(the paper shows G2 only)",
     "file": "generalize.csv", "split": ("controller.gait", "G3"), "pass": segments_in_band([0.57]),
     "command": None},
    {"name": "Fig. 5.10: from the fastest point to 0.46 BL/s (300 s)", "paper": "Fig. 5.10: 0.89 → 0.46",
     "file": "fig510.csv", "pass": segments_in_band([0.46]),
     "command": "study track --profile 0.46 --duration 300 --phases 135,225"},
]


def read_rows(path, split=None):
    """A study.csv's rows ({column: text}), those of one condition when split = (column, value);
    None when the file is not there."""
    if not os.path.exists(path):
        return None
    return [r for r in csv.DictReader(open(path)) if not split or r[split[0]] == split[1]]


def read(exp, root):
    """An experiment's runs under the models: {model: {seed: row}}."""
    rows = read_rows(os.path.join(root, "docs", "results", "models", exp["file"]), exp.get("split"))
    if rows is None:
        return None
    by = {}
    for r in rows:
        by.setdefault(r["model"], {})[int(r["seed"])] = r
    return by


def model_cells(rs, passes):
    k, n = sum(passes), len(rs)
    lo, hi = clopper_pearson(k, n)
    speeds = [c for c in rs[0] if c.startswith("segment") and c.endswith(".mean_speed_bl_s")]
    seg = " / ".join(median_iqr([number(r[c]) for r in rs], 2) for c in speeds)
    return [f"{k}/{n} ({100 * lo:.0f}–{100 * hi:.0f} %)", seg,
            median_iqr([number(r.get("segment1.time_to_band_s")) for r in rs], 0),
            median_iqr([number(r.get("falls")) for r in rs], 0)]


def former_default_note(root):
    """The studies whose hexafly runs were measured under a former default (provenance.csv)."""
    from results_summary import former_default
    old = former_default(root)
    if not old:
        return []
    out = ["**Measured under the former default.** `hexafly`'s runs in these files used values that have",
           "since left its default (\"Departures that left the default\", below); the paper report's full version",
           "measures them again (docs/results/README.md):", ""]
    return out + table(["file", "former values"], [[f"`{f}`", f"`{v}`"] for f, v in sorted(old.items())]) + [""]


def render_models(root):
    out = ["## The paper's model beside hexafly's", "",
           "Each experiment of the paper under both models (docs/MODEL.md §2), seeds " + SEEDS + ", one study",
           "varying the model; the command is `hexafly --headless COMMAND --seeds " + SEEDS +
           " --vary model=hexafly,paper`.",
           "In band: learn, the mean |error| of the last 20 iterations ≤ 0.05 BL/s; track, generalize",
           "and Fig. 5.10, every reference segment's last third within 0.05 BL/s of its target (a run's",
           "`in_band`). 95% Clopper-Pearson intervals; McNemar's exact test between the models on the",
           "same seeds (runs in band under `hexafly` only, under `paper` only, p).", ""]
    out += former_default_note(root)
    body = []
    for exp in EXPERIMENTS:
        by = read(exp, root)
        if not by:
            body.append([exp["name"], exp["paper"], "(not measured yet)", "", "", "", "", "", "", ""])
            continue
        h, p = by.get("hexafly", {}), by.get("paper", {})
        row = [exp["name"], exp["paper"]]
        for runs in (p, h):
            rs = [runs[s] for s in sorted(runs)]
            cells = model_cells(rs, [exp["pass"](r) for r in rs]) if rs else ["—"] * 4
            row += [cells[0], cells[1]]
        common = [s for s in sorted(h) if s in p]
        f, l, pv = mcnemar([exp["pass"](p[s]) for s in common], [exp["pass"](h[s]) for s in common])
        row += [f"{f}, {l}, {p_text(pv)}"]
        body.append(row)
    out += table(["experiment", "the paper", "`paper`: in band", "`paper`: segment speeds (BL/s)",
                  "`hexafly`: in band", "`hexafly`: segment speeds (BL/s)", "hexafly only, paper only, p"],
                 [r[:7] for r in body]) + [""]
    out += ["Commands (each with `--seeds " + SEEDS + " --vary model=hexafly,paper`):", ""]
    out += ["    hexafly --headless " + e["command"] for e in EXPERIMENTS if e["command"]] + [""]
    return out + render_ladders(root) + render_departures(root) + render_input(root)


LADDERS = [
    {"title": "learn 0.57 BL/s from G1", "ladder": "ladder_learn.csv", "study": "ladder_learn_study.csv",
     "command": "study learn --target 0.57 --model paper --ladder paper-to-hexafly", "trials": "ladder_learn_trials.csv"},
    {"title": "track 0.71 → 0.57 → 0.71 BL/s", "ladder": "ladder_track.csv", "study": "ladder_track_study.csv",
     "command": "study track --model paper --ladder paper-to-hexafly --maps-from LEARN_LADDER",
     "trials": "ladder_track_trials.csv"},
]


def render_ladders(root):
    out = ["### The departure ladder: from `paper` to `hexafly`, one departure a rung", "",
           "Each rung adds one departure to the rung below (the list and each departure's meaning:",
           "`hexafly --headless models`), on the same seeds " + SEEDS + "; the table is the study's",
           "`ladder.csv` (95% Clopper-Pearson intervals; McNemar's exact test against the rung below).",
           "Each track rung tests the map that the learn ladder's rung of the same rules learned",
           "(`--maps-from LEARN_LADDER`, the learn ladder's folder: the same rules and seed learn the same",
           "map, so it is the map the test would have learned itself; the frozen gain, which no learning",
           "uses, tests the rung below's). `hexafly --headless paper --ladder` runs both this way.", ""]
    for lad in LADDERS:
        path = os.path.join(root, "docs", "results", "models", lad["ladder"])
        out += [f"#### {lad['title']}", "", "    hexafly --headless " + lad["command"] + " --seeds " + SEEDS, ""]
        if not os.path.exists(path):
            out += ["(not measured yet)", ""]
            continue
        body = []
        for r in csv.DictReader(open(path)):
            lo, hi = number(r["in_band_ci_low"]), number(r["in_band_ci_high"])
            vs = "—" if r["rung"] == "0" else f"{r['fixed_vs_below']}, {r['lost_vs_below']}, " \
                                               f"{p_text(number(r['mcnemar_p_vs_below']))}"
            body.append([r["rung"], "`" + r["change"].split(" ", 1)[1] + "`", f"{r['in_band']}/{r['n']}",
                         f"{100 * lo:.0f}–{100 * hi:.0f} %", vs, r["falls_median"]])
        out += table(["rung", "change", "in band", "95% CI", "fixed, lost, p (vs the rung below)",
                      "falls (median)"], body) + [""]
        out += render_map_order(root, lad)
        out += render_rungs(root, lad)
    return out


def render_map_order(root, lad):
    """Figs. 5.4-5.6: how the lattice is ordered by the error weights, rung by rung."""
    path = os.path.join(root, "docs", "results", "models", lad["study"])
    if not os.path.exists(path):
        return []
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["rung"], []).append(r)
    body = [[k.split(" ", 1)[0], median_iqr([number(r.get("map_topographic_rho")) for r in rs], 2),
             median_iqr([number(r.get("map_error_span_bl_s")) for r in rs], 2),
             median_iqr([number(r.get("neurons_won_5")) for r in rs], 0)] for k, rs in by.items()]
    return ["The map's order at the end of each rung's learning (Figs. 5.4-5.6: \"each neuron specializes",
            "to a specific range of the input value\"): Spearman's ρ of the neurons' lattice distance and",
            "their error weights' distance (1: lattice neighbours stand for neighbouring errors; — when the",
            "weights do not differ, as in the tiled map), the span of the error weights, and the neurons",
            "that won at least 5 trials.", ""] + \
        table(["rung", "topographic ρ", "error weights' span (BL/s)", "neurons winning ≥ 5"], body) + [""]


def render_input(root):
    """Item 4c: "The MM input layer receives both the actual speed of the robot and the target
    speed" read as (e, v_ref), under the paper model, on its track test."""
    base = os.path.join(root, "docs", "results", "models")
    ab, varying = os.path.join(base, "input_ref.csv"), os.path.join(base, "input_ref_varying.csv")
    out = ["### The map's input: the error alone, or the error and the reference", "",
           "\"The MM input layer receives both the actual speed of the robot and the target speed\": the",
           "`paper` model reads it as the error alone (§5.5's first trial); here it is read as (e, v_ref),",
           "on `track` 0.71 → 0.57 → 0.71, seeds " + SEEDS + ", learned at 0.57 as printed and, in the",
           "last row, on the varying reference that would let the reference input matter.", "",
           "    hexafly --headless study track --model paper --vary \"learning.map_input=error;error,reference\"",
           "    hexafly --headless study track --model paper --set learning.map_input=error,reference "
           "--set learning.prelearn_speeds_bl_s=0.46,0.89,0.57,0.71,0.46,0.71,0.89,0.57,0.71,0.46", ""]
    if not os.path.exists(ab):
        return out + ["(not measured yet)", ""]
    rule = segments_in_band([0.71, 0.57, 0.71])
    conds = {}
    for r in csv.DictReader(open(ab)):
        conds.setdefault("`paper`, input " + r["learning.map_input"], {})[int(r["seed"])] = r
    if os.path.exists(varying):
        conds["`paper`, input error,reference, varying learning reference"] = {
            int(r["seed"]): r for r in csv.DictReader(open(varying))}
    ref = conds.get("`paper`, input error", {})
    body = []
    for name, runs in conds.items():
        rs = [runs[s] for s in sorted(runs)]
        cells = model_cells(rs, [rule(r) for r in rs])
        common = [s for s in sorted(runs) if s in ref]
        f, l, p = mcnemar([rule(ref[s]) for s in common], [rule(runs[s]) for s in common])
        body.append([name, cells[0], cells[1], "—" if runs is ref else f"{f}, {l}, {p_text(p)}"])
    return out + table(["map", "in band", "segment speeds (BL/s)", "vs the error alone: fixed, lost, p"],
                       body) + [""]
