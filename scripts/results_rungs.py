"""docs/RESULTS.md: what each rung of the ladder from `paper` to `hexafly` answers, a mechanism
(with what was measured for it) or "engineering" (a rule that keeps good outcomes or filters,
with no mechanism of the robot behind it), and the per-run measures of the rungs' learning
(docs/results/models/ladder_*_trials.csv, scripts/collect_ladder_trials.py)."""
import csv
import os

from results_tables import median_iqr, number, table

# The change as ladder.csv names it -> (mechanism | engineering, what it answers).
RUNGS = {
    "base": ("—", "the Motor Map and protocol as printed"),
    "learning.gate=strict": (
        "mechanism", "the printed gate DRF > b_q learns trials whose reward fell once b_q has turned negative "
                     "near the target (learned worse, below); strict learns only improvements"),
    "learning.search_floor=0.8": (
        "engineering", "a search that never decays, chosen for the sticking robot's far slow basins (README); "
                       "with the printed, unscaled increment it keeps the steps wide at the target (step, below)"),
    "learning.steps=error": (
        "mechanism", "the step shrinks with the error, so a map near its target stops throwing the phases "
                     "(step, below)"),
    "learning.tolerance_bl_s=0.025": ("engineering", "a dead band: no step within 0.025 BL/s of the target"),
    "learning.confirm_windows=2": (
        "engineering", "a filter: the step is scaled by the smaller error of the last two windows"),
    "learning.step_length_deg=40": (
        "mechanism", "every full step is Table 5.2's 40° in the direction the map proposes, so a neuron whose "
                     "output was learned short still moves the phases as far as the error asks"),
    "learning.steps=signed_error": (
        "mechanism", "the step reverses with the error's sign: one output serves both sides of the target"),
    "learning.phase_box=false": (
        "mechanism", "the gait region excludes the slow gaits: see the speeds inside it, below"),
    "learning.map_input=error,phases": (
        "mechanism", "the winner depends on where the phases are, so each tile of the torus learns its own "
                     "slope of the landscape"),
    "learning.input_update=never": ("mechanism", "the tiles stay where they are, one per region of the torus"),
    "learning.frozen_error_scale_bl_s=0.125": (
        "mechanism", "a frozen map is a proportional controller; at the learning's gain its loop gain along "
                     "the slope is below 1 and the 0.57 segment is reached too late (README, \"A frozen map's "
                     "gain\")"),
    "learning.prelearn_speeds_bl_s=0.46,0.89,0.57,0.71,0.46,0.71,0.89,0.57,0.71,0.46": (
        "mechanism", "learned at one speed, the map meets only small errors; the neurons for large ones keep "
                     "their random outputs"),
    "learning.prelearn_rounds=4": (
        "engineering", "a map learned again until it passes a held-out check keeps the maps that pass (a "
                       "selection of outcomes, not a mechanism)"),
}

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
        kind, why = RUNGS.get(change, ("?", "(not described)"))
        rs = by.get(r["rung"], [])
        body.append([r["rung"], "`" + change + "`", kind, why] +
                    [median_iqr([number(x[m]) for x in rs], d) for m, _, d in MEASURES])
    return ["What each rung answers, and each rung's runs measured over their last 60 iterations (learn: the",
            "learning; track: the frozen test; medians over the seeds): learned worse, the share of the trials",
            "the map learned from whose reward fell (— for a frozen map, which learns nothing);",
            "step, the phase step's length; windows in band, within 0.05 BL/s; on the region's edge, phases on",
            "an edge of the gait region [180°, 270°] × [0°, 180°].", ""] + \
        table(["rung", "change", "kind", "what it answers"] + [h for _, h, _ in MEASURES], body) + [""] + \
        gait_region_speeds(root)
