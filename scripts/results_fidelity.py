"""docs/RESULTS.md: the faster paths against today's stepper on every test (docs/results/physics/
fidelity/, scripts/collect_variants.py and the landscape studies' per-point files): the gait
speeds within 1 % with their order and gaps, the landscape's points within twice their
seed-to-seed SD, learn, track and generalize in band (McNemar's test, paired by seed), and the
reflex's turns and falls (Wilcoxon's). A path that fails any stays an option."""
import csv
import os
import statistics

from results_tables import learn_in_band, mcnemar, number, p_text, segments_in_band, table, wilcoxon

# (variant, its settings, what it is); the first is the reference.
VARIANTS = (
    ("reference", "physics.torque_limit_rows=always", "the former stepper: dt 10 ms, every motor row bounded"),
    ("limit_rows", "physics.torque_limit_rows=when_reached", "the motors' rows bounded only when a limit is reached (the default)"),
    ("step_20ms", "dt_s=0.02", "half the steps"),
    ("step_20ms_tuned", "dt_s=0.02 physics.servo_gain_per_s=30 physics.joint_erp=0.4",
     "half the steps, the servo and joints matched to 10 ms"),
)
# The studies, per test (the reference's and 20 ms's from one study varying dt_s).
COMMANDS = (  # SETTINGS: a column's; the reference's and 20 ms's also physics.torque_limit_rows=always
    "study walk --seeds 501-510 --set duration_s=30 --vary controller.gait=G1,G2,G3 [--vary dt_s=0.01,0.02 | SETTINGS]",
    "study learn --target 0.57 --seeds 521-540 [--vary dt_s=0.01,0.02 | SETTINGS]",
    "study track --seeds 541-560 [--vary dt_s=0.01,0.02 | SETTINGS]",
    "study generalize --seeds 541-560 [--vary dt_s=0.01,0.02 | SETTINGS]",
    "study landscape --seeds 561-570 [--vary dt_s=0.01,0.02 | SETTINGS]",
)


def by_variant(path):
    out = {}
    if os.path.exists(path):
        for r in csv.DictReader(open(path)):
            out.setdefault(r["variant"], []).append(r)
    return out


def gaits(base):
    runs = by_variant(os.path.join(base, "gaits.csv"))
    med = {v: {g: statistics.median(number(r["speed_bl_s"]) for r in rows if r["controller.gait"] == g)
               for g in ("G1", "G2", "G3")} for v, rows in runs.items()}
    ref = med.get("reference")
    cells = {}
    for v, m in med.items():
        change = [100 * (m[g] / ref[g] - 1) for g in m] if ref else []
        ordered = m["G1"] < m["G2"] < m["G3"]
        gaps = (m["G2"] - m["G1"], m["G3"] - m["G2"])
        ok = all(abs(c) <= 1 for c in change) and ordered
        cells[v] = (", ".join(f"{c:+.1f} %" for c in change) +
                    f"; gaps {gaps[0]:.3f} / {gaps[1]:.3f}" + ("" if ordered else "; order lost"), ok)
    return cells


def landscape(base):
    def load(v):
        path = os.path.join(base, f"landscape_{v}.csv")
        return {(r["phi2"], r["phi3"]): r for r in csv.DictReader(open(path))} if os.path.exists(path) else None
    ref = load("reference")
    cells = {}
    for v, _, _ in VARIANTS:
        cur = load(v)
        if not cur or not ref:
            continue
        points = [k for k in ref if k in cur]
        if v == "reference":
            sd = statistics.median(number(ref[k]["speed_sd_bl_s"]) for k in points)
            cells[v] = (f"{len(points)} points; seed-to-seed SD median {sd:.3f} BL/s", True)
            continue
        within = sum(abs(number(cur[k]["speed_mean_bl_s"]) - number(ref[k]["speed_mean_bl_s"])) <=
                     2 * number(ref[k]["speed_sd_bl_s"]) for k in points)
        diffs = [abs(number(cur[k]["speed_mean_bl_s"]) - number(ref[k]["speed_mean_bl_s"])) for k in points]
        diffs = [d for d in diffs if d == d]
        cells[v] = (f"{within}/{len(points)} points within 2 SD; median difference "
                    f"{statistics.median(diffs):.3f} BL/s", within >= 0.95 * len(points))
    return cells


def in_band(base, name, rule):
    runs = by_variant(os.path.join(base, name))
    ref = {r["seed"]: r for r in runs.get("reference", [])}
    cells = {}
    for v, rows in runs.items():
        cur = {r["seed"]: r for r in rows}
        seeds = sorted(s for s in cur if s in ref)
        a, b = [rule(ref[s]) for s in seeds], [rule(cur[s]) for s in seeds]
        f, l, p = mcnemar(a, b)
        cells[v] = (f"{sum(b)}/{len(seeds)}" + ("" if v == "reference" else f" ({f} in, {l} out, p {p_text(p)})"),
                    v == "reference" or p >= 0.05)
    return cells, runs


def reflex(runs):
    ref = {r["seed"]: r for r in runs.get("reference", [])}
    cells = {}
    for v, rows in runs.items():
        cur = {r["seed"]: r for r in rows}
        seeds = sorted(s for s in cur if s in ref)
        falls = sum(number(cur[s]["falls"]) for s in seeds)
        rate = statistics.median(number(cur[s]["turn_rate_deg_s"]) for s in seeds)
        if v == "reference":
            cells[v] = (f"{falls:.0f} falls; turns {rate:.1f}°/s", True)
            continue
        pf = wilcoxon([number(ref[s]["falls"]) for s in seeds], [number(cur[s]["falls"]) for s in seeds])
        pr = wilcoxon([number(ref[s]["turn_rate_deg_s"]) for s in seeds],
                      [number(cur[s]["turn_rate_deg_s"]) for s in seeds])
        cells[v] = (f"{falls:.0f} falls (p {p_text(pf)}); turns {rate:.1f}°/s (p {p_text(pr)})",
                    pf >= 0.05 and pr >= 0.05)
    return cells


def render_fidelity(root):
    base = os.path.join(root, "docs", "results", "physics", "fidelity")
    out = ["### Fidelity of the faster paths", "",
           "Each path against the stepper as it was (every motor row bounded, dt 10 ms: the reference and",
           "the 20-ms columns ran with `physics.torque_limit_rows=always`, the second column is the",
           "default of now) on the same seeds: the gait speeds (walks of 30 s, seeds",
           "501-510) within 1 % of the reference's medians, in the same order, with their gaps; the",
           "landscape (seeds 561-570) point by point within twice the reference's seed-to-seed SD (95 % of",
           "the points or more passes); learn 0.57 BL/s from G1 (seeds 521-540), track 0.71 → 0.57 → 0.71",
           "and generalize to 0.57 from G2 (seeds 541-560) in band, with McNemar's test (p ≥ 0.05 passes);",
           "the reflex in learn: falls and the turn rate, with Wilcoxon's test. ✓ passes, ✗ fails.", "",
           "    hexafly --headless " + "\n    hexafly --headless ".join(COMMANDS), ""]
    learn, learn_runs = in_band(base, "learn.csv", learn_in_band)
    tests = (("gait speeds (vs the reference)", gaits(base)), ("landscape", landscape(base)),
             ("learn in band", learn),
             ("track in band", in_band(base, "track.csv", segments_in_band([0.71, 0.57, 0.71]))[0]),
             ("generalize in band", in_band(base, "generalize.csv", segments_in_band([0.57]))[0]),
             ("reflex (learn)", reflex(learn_runs)))
    if not any(cells for _, cells in tests):
        return out + ["(not measured yet)", ""]
    shown = [v for v in VARIANTS if any(v[0] in cells for _, cells in tests)]
    body = []
    for name, cells in tests:
        row = [name]
        for v, _, _ in shown:
            text, ok = cells.get(v, ("—", None))
            row.append(text if ok is None or v == "reference" else f"{'✓' if ok else '✗'} {text}")
        body.append(row)
    head = ["test"] + [f"{what} (`{flags}`)" if flags else what for _, flags, what in shown]
    return out + table(head, body) + [""]
