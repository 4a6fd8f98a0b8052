"""docs/RESULTS.md's section on the baseline that needs no learning (docs/MODEL.md §3): the gait
line's integral controller on each experiment of the paper, beside both models' runs on the same
seeds (docs/results/models/), with McNemar's exact test against each model."""
import csv
import os

from results_models import EXPERIMENTS, SEEDS, read, read_rows
from results_tables import clopper_pearson, mcnemar, median_iqr, number, p_text, segments_in_band, table, wilcoxon


def read_runs(path, split=None):
    """{seed: row} of a study.csv (one condition when split = (column, value)); None when absent."""
    rows = read_rows(path, split)
    return None if rows is None else {int(r["seed"]): r for r in rows}


def read_baseline(exp, root):
    """The gait line's runs, from the models' study (a paper report's, which runs every model)."""
    return (read(exp, root) or {}).get("gait_line")


def in_band_cell(rs, passes):
    k, n = sum(passes), len(rs)
    lo, hi = clopper_pearson(k, n)
    return f"{k}/{n} ({100 * lo:.0f}–{100 * hi:.0f} %)"


def segment_speeds(rs):
    cols = [c for c in rs[0] if c.startswith("segment") and c.endswith(".mean_speed_bl_s")]
    return " / ".join(median_iqr([number(r[c]) for r in rs], 2) for c in cols)


def versus(base, other, rule):
    common = [s for s in sorted(base) if s in other]
    if not common:
        return "—"
    f, l, p = mcnemar([rule(other[s]) for s in common], [rule(base[s]) for s in common])
    return f"{f}, {l}, {p_text(p)}"


def times_p(base, other):
    """Wilcoxon's signed-rank test on the time to band, baseline against a model, same seeds."""
    common = [s for s in sorted(base) if s in other]
    key = "segment1.time_to_band_s"
    return p_text(wilcoxon([number(other[s].get(key)) for s in common], [number(base[s].get(key)) for s in common]))


def render_baseline(root):
    out = ["## A baseline that needs no learning: the gait line", "",
           "The paper's claim that \"a non-linear mapping provided by the MM is needed\", against a classical",
           "controller built from the printed data alone: an integral law on the line through G3, G2 and G1",
           "(docs/MODEL.md §3), on the same seeds " + SEEDS + " as both models above, in band as above.",
           "The last two columns are McNemar's exact test of the baseline against each model (runs in band",
           "under the baseline only, under the model only, p). Time to band: from the (first) segment's",
           "start to its first window within 0.05 BL/s, with Wilcoxon's signed-rank test against `hexafly`'s.", ""]
    body = []
    for exp in EXPERIMENTS:
        base = read_baseline(exp, root)
        if not base:
            body.append([exp["name"], "(not measured yet)", "", "", "", "", "", ""])
            continue
        models = read(exp, root) or {}
        rs = [base[s] for s in sorted(base)]
        rule = exp["pass"]
        hexafly = models.get("hexafly", {})
        body.append([exp["name"], in_band_cell(rs, [rule(r) for r in rs]), segment_speeds(rs),
                     median_iqr([number(r.get("segment1.time_to_band_s")) for r in rs], 0),
                     median_iqr([number(hexafly[s].get("segment1.time_to_band_s")) for s in sorted(hexafly)], 0),
                     times_p(base, hexafly),
                     versus(base, models.get("paper", {}), rule), versus(base, hexafly, rule)])
    out += table(["experiment", "gait line: in band", "segment speeds (BL/s)", "time to band (s)",
                  "`hexafly`: time to band (s)", "Wilcoxon p", "vs `paper`", "vs `hexafly`"], body) + [""]
    out += ["Commands (each with `--seeds " + SEEDS + " --set learning.controller=gait_line`):", ""]
    out += ["    hexafly --headless " + e["command"] for e in EXPERIMENTS if e["command"]] + [""]
    return out + render_beyond(root) + render_line(root)


# Beyond the paper's tests: other seeds, another profile, and the robot whose feet stick.
BEYOND = [
    {"name": "track 0.50 → 0.75 → 0.62 → 0.45 BL/s (600 s), default robot", "line": "profile.csv",
     "models": "profile_models.csv", "targets": [0.5, 0.75, 0.62, 0.45],
     "command": "study track --seeds 321-340 --profile 0.5,0.75,0.62,0.45 --duration 600"},
    {"name": "track 0.71 → 0.57 → 0.71 BL/s, feet that stick (slip 0, stride 1.5 mm)", "line": "sticking_track.csv",
     "models": "sticking_models.csv", "targets": [0.71, 0.57, 0.71],
     "command": "study track --seeds 321-340 --set physics.friction_slip=0 --set controller.stride_mm=1.5"},
]


def render_beyond(root):
    base = os.path.join(root, "docs", "results", "baseline")
    out = ["### Beyond the paper's tests", "",
           "Seeds 321-340, the baseline (`--model gait_line`) and both models (`--vary model=hexafly,paper`), in",
           "band as above; McNemar's exact test of the baseline against each model.", ""]
    body = []
    for b in BEYOND:
        line = read_runs(os.path.join(base, b["line"]))
        if not line:
            continue
        rule = segments_in_band(b["targets"])
        rs = [line[s] for s in sorted(line)]
        row = [b["name"], in_band_cell(rs, [rule(r) for r in rs]), segment_speeds(rs)]
        for m in ("paper", "hexafly"):
            runs = read_runs(os.path.join(base, b["models"]), ("model", m))
            if not runs:
                row += ["(not measured yet)", ""]
                continue
            ms = [runs[s] for s in sorted(runs)]
            row += [in_band_cell(ms, [rule(r) for r in ms]), versus(line, runs, rule)]
        body.append(row)
    out += table(["test", "gait line: in band", "segment speeds (BL/s)", "`paper`: in band", "vs `paper`",
                  "`hexafly`: in band", "vs `hexafly`"], body) + [""]
    return out + ["    hexafly --headless " + b["command"] for b in BEYOND] + [""]


def render_line(root):
    """The speed along the gait line, on the default robot and on the sticking one (the landscapes'
    15° grid): what a one-dimensional controller needs, one sign along the line."""
    base = os.path.join(root, "docs", "results", "landscape")
    files = [("default robot", "landscape_slip_physics.friction_slip=0.0003.csv"),
             ("feet that stick, stride 1.5 mm", "landscape_sticking_controller.stride_mm=1.5.csv")]
    rows = []
    for name, f in files:
        path = os.path.join(base, f)
        if not os.path.exists(path):
            return []
        g = {(float(r["phi2"]), float(r["phi3"])): r["speed_mean_bl_s"] for r in csv.DictReader(open(path))}
        rows.append([name] + [f"{float(g[(p2 % 360, (2 * p2 - 360) % 360)]):.2f}"
                              if g.get((p2 % 360, (2 * p2 - 360) % 360)) else "fell" for p2 in range(180, 361, 15)])
    head = ["robot"] + [f"{p2 % 360}°, {(2 * p2 - 360) % 360}°" for p2 in range(180, 361, 15)]
    return ["The speed along the gait line, (φ2, φ3) from G3 (180°, 0°) through G2 (240°, 120°) and G1 (270°, 180°)",
            "to (360°, 360°), from the landscapes above (mean of seeds 1-3, BL/s):", ""] + table(head, rows) + [""]
