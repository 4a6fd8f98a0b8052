"""docs/RESULTS.md: the gaits the feet walk while the map learns (Fig. 5.7's stepping diagram,
read from the contacts alone, core/cpg/contact_gait.h), under both models on the same seeds."""
import csv
import os

from results_tables import median_iqr, number, p_text, table, wilcoxon

SHARES = [("contact_g1_share", "G1"), ("contact_g2_share", "G2"), ("contact_g3_share", "G3"),
          ("contact_free_share", "free")]


def render_contact(root):
    path = os.path.join(root, "docs", "results", "models", "learn_g2.csv")  # the report's study
    out = ["## The gaits the feet walk while the map learns (Fig. 5.7)", "",
           "`learn` 0.57 BL/s from G2 (as Figs. 5.5 and 5.7 start), 1500 s, seeds 301-320, both models. The",
           "gait is read every step from the feet's contacts alone: each leg's lag behind L1 from the midpoints",
           "of its stance bouts over L1's last two cycles, φ2 and φ3 from those lags, named when within 30° of",
           "a gait of Table 5.1 and free otherwise. Shares of the time read (median, interquartile range, over",
           "the seeds); the gap is the mean distance between the feet's phases and the CPG's. Wilcoxon's",
           "signed-rank test between the models, same seeds.", "",
           "    hexafly --headless study learn --target 0.57 --gait G2 --seeds 301-320 --vary model=hexafly,paper", ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["model"], {})[int(r["seed"])] = r
    cols = SHARES + [("contact_command_gap_deg", "gap to the CPG (°)")]
    body = []
    for model in ("paper", "hexafly"):
        runs = by.get(model, {})
        body.append([f"`{model}`"] + [median_iqr([number(runs[s][c]) for s in sorted(runs)], 2 if "share" in c else 0)
                                      for c, _ in cols])
    p, h = by.get("paper", {}), by.get("hexafly", {})
    common = [s for s in sorted(p) if s in h]
    body.append(["Wilcoxon p"] + [p_text(wilcoxon([number(p[s][c]) for s in common], [number(h[s][c]) for s in common]))
                                  for c, _ in cols])
    return out + table(["model"] + [n for _, n in cols], body) + [""]
