"""docs/RESULTS.md: what each rung of the ladder from `paper` to `hexafly` answers, a mechanism
(with what was measured for it) or "engineering" (a rule that keeps good outcomes or filters,
with no mechanism of the robot behind it), as ladder.csv's `kind` and `answers` columns give
them (the program's models table, `hexafly --headless models`), and the per-run measures of
the rungs' learning (docs/results/models/ladder_*_trials.csv, scripts/collect_ladder_trials.py)."""
import csv
import os

from results_tables import median_iqr, number, table

MEASURES = [("learned_worse_share", "learned worse", 2), ("step_last60_deg", "step (°)", 1),
            ("in_band_last60_share", "windows in band", 2), ("box_edge_last60_share", "on the region's edge", 2)]


def gait_region_speeds(root):
    """The default landscape inside the paper's gait region [180, 270] x [0, 180]."""
    path = os.path.join(root, "docs", "results", "landscape", "landscape_slip_physics.friction_slip=0.0003.csv")
    if not os.path.exists(path):
        return []
    pts = [(float(r["phi2"]), float(r["phi3"]), float(r["speed_mean_bl_s"])) for r in csv.DictReader(open(path))
           if r["speed_mean_bl_s"] and 180 <= float(r["phi2"]) <= 270 and 0 <= float(r["phi3"]) <= 180]
    slow = [p for p in pts if abs(p[2] - 0.57) <= 0.03]
    where = ", ".join(f"({a:.0f}°, {b:.0f}°)" for a, b, _ in slow)
    return [f"The speeds inside the gait region on the default robot's landscape (the 15° grid, seeds 1-3): "
            f"{len(pts)} points from {min(p[2] for p in pts):.2f} to {max(p[2] for p in pts):.2f} BL/s; within "
            f"0.03 of 0.57 only {where}, at least {min(abs(p[1] - 180) for p in slow):.0f}° of φ3 from G1 "
            f"(270°, 180°), where learning starts; 0.46 BL/s is not inside it.", ""]


def render_rungs(root, lad):
    path = os.path.join(root, "docs", "results", "models", lad.get("trials", ""))
    ladder = os.path.join(root, "docs", "results", "models", lad["ladder"])
    if not lad.get("trials") or not os.path.exists(path) or not os.path.exists(ladder):
        return []
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["rung"], []).append(r)
    body = []
    for r in csv.DictReader(open(ladder)):
        change = r["change"].split(" ", 1)[1]
        kind, why = (r.get("kind") or "—"), (r.get("answers") or "the Motor Map and protocol as printed")
        rs = by.get(r["rung"], [])
        body.append([r["rung"], "`" + change + "`", kind, why] +
                    [median_iqr([number(x[m]) for x in rs], d) for m, _, d in MEASURES])
    return ["What each rung answers, and each rung's runs measured over their last 60 iterations (learn: the",
            "learning; track: the frozen test; medians over the seeds), but for learned worse, the share of all",
            "the trials the map learned from whose reward fell (— for a frozen map, which learns nothing);",
            "step, the phase step's length; windows in band, within 0.05 BL/s; on the region's edge, phases on",
            "an edge of the gait region [180°, 270°] × [0°, 180°].", ""] + \
        table(["rung", "change", "kind", "what it answers"] + [h for _, h, _ in MEASURES], body) + [""] + \
        gait_region_speeds(root)
