"""docs/RESULTS.md: the departures that did not pay one at a time, added back to the reduced
default (the ladder from it, learn and track), the ladder's answer on fresh learn seeds, and the
track ladder from that answer to the whole default, on fresh seeds (docs/MODEL.md §2)."""
import csv
import os
import statistics

from results_tables import clopper_pearson, learn_in_band, mcnemar, median_iqr, number, p_text, \
    segments_in_band, table, track_in_band, wilcoxon


def render_addback(base):
    """The departures that did not pay one at a time, added back to the reduced default one
    at a time: the study's ladder.csv (addback_KIND.csv) and its runs' trial measures
    (addback_KIND_trials.csv, scripts/collect_ladder_trials.py). Nothing until measured."""
    out = []
    for kind, test in (("learn", "learn 0.57 BL/s from G1"), ("track", "track 0.71 → 0.57 → 0.71 BL/s")):
        path = os.path.join(base, f"addback_{kind}.csv")
        if not os.path.exists(path):
            continue
        trials = trial_medians(os.path.join(base, f"addback_{kind}_trials.csv"),
                               ("learned_worse_share", "step_last60_deg"))

        def med(rung, k, fmt):
            v = trials.get((rung, k))
            return fmt.format(statistics.median(v)) if v else "—"
        body = []
        for r in csv.DictReader(open(path)):
            change = r["change"].split(" ", 1)[1]
            body.append([r["rung"], "the reduced default" if change == "base" else f"+ `{change}`", *rung_cells(r),
                         med(r["rung"], "learned_worse_share", "{:.2f}"), med(r["rung"], "step_last60_deg", "{:.1f}")])
        if not out:
            out += ["#### Added back one at a time", "",
                    "From the reduced default (the seven left out together, above), each added back in turn, on the",
                    "same seeds; the table is the study's `ladder.csv` with its runs' trial measures (medians).", ""]
        out += [f"{test}:", ""]
        out += table(["rung", "the default", "in band", "95% CI", "brought in, lost, p (vs the rung below)",
                      "learned trials whose reward fell", "step over the last 60 trials (deg)"], body) + [""]
    return out


# The map of the default these ladders started from (the tiled map, signed steps, a two-window error,
# fixed input weights), which has since left the default: what repeats its runs.
FORMER = (" --set learning.map_input=error,phases --set learning.steps=signed_error --set learning.confirm_windows=2"
          " --set learning.input_update=never")
# The departures that did not pay one at a time, set to the paper's values (the ladder's base).
REDUCED = (" --set learning.confirm_windows=1 --set learning.gate={gate} --set learning.input_update=rewarded"
           " --set learning.map_input=error --set learning.steps=error --set learning.tolerance_bl_s={tolerance}")
FRESH = (("reduced", "the reduced default (those departures left out together)",
          REDUCED.format(gate="paper", tolerance=0)),
         ("tolerance", "+ the dead band", REDUCED.format(gate="paper", tolerance=0.025)),
         ("gate_tolerance", "+ the strict gate and the dead band", REDUCED.format(gate="strict", tolerance=0.025)),
         ("default", "every one back (the default of the time)", FORMER))
# Learn's answer as a track ladder's base: the reduced default with the strict gate, the dead band
# and the frozen map at the learning's gain.
FROZEN_BASE = REDUCED.format(gate="strict", tolerance=0.025) + " --set learning.frozen_error_scale_bl_s=0"


def render_fresh(base):
    """The add-back ladder's answer on seeds it was not found on (fresh_learn.csv,
    scripts/collect_variants.py): the reduced default, the steps that paid on the ladder, and the
    whole default, paired by seed against the whole default."""
    path = os.path.join(base, "fresh_learn.csv")
    if not os.path.exists(path):
        return []
    runs = {}
    for r in csv.DictReader(open(path)):
        runs.setdefault(r["variant"], {})[r["seed"]] = r
    ref = runs.get("default", {})
    seeds = sorted(ref, key=int)
    body = []
    for name, label, _ in FRESH:
        if name not in runs:
            continue
        inb = [learn_in_band(runs[name][s]) for s in seeds]
        falls = [number(runs[name][s]["falls"]) for s in seeds]
        lo, hi = clopper_pearson(sum(inb), len(seeds))
        if name == "default":
            vs = ["—", "—"]
        else:
            f, l, p = mcnemar([learn_in_band(ref[s]) for s in seeds], inb)
            vs = [f"{f}, {l}, {p_text(p)}", p_text(wilcoxon([number(ref[s]["falls"]) for s in seeds], falls))]
        body.append([label, f"{sum(inb)}/{len(seeds)}", f"{100 * lo:.0f}–{100 * hi:.0f} %",
                     f"{median_iqr(falls, 0)}; {sum(falls):.0f}"] + vs)
    out = ["#### The ladder's answer on fresh seeds", "",
           "The steps that paid on the ladder, on seeds it was not found on "
           f"({seeds[0]}–{seeds[-1]}), learn 0.57 BL/s from",
           "G1, paired by seed against the whole default: in band (mean |error| of the last 20 trials ≤ 0.05",
           "BL/s) with its 95% interval and McNemar's test; falls (median, interquartile range; total) with",
           "Wilcoxon's. The reduced default is the ladder's base (the departures left out together set to the",
           "paper's values); each row adds to it:", ""]
    out += [f"    hexafly --headless study learn --target 0.57 --seeds {seeds[0]}-{seeds[-1]}{flags}"
            for _, _, flags in FRESH] + [""]
    return out + table(["the default", "in band", "95% CI", "falls", "vs the whole default: brought in, lost, p",
                        "falls p"], body) + [""]


def rung_cells(r):
    """A ladder.csv row's in-band count, its 95% interval and its test against the rung below."""
    lo, hi = number(r["in_band_ci_low"]), number(r["in_band_ci_high"])
    below = "—" if r["rung"] == "0" else \
        f"{r['fixed_vs_below']}, {r['lost_vs_below']}, {p_text(number(r['mcnemar_p_vs_below']))}"
    return f"{r['in_band']}/{r['n']}", f"{100 * lo:.0f}–{100 * hi:.0f} %", below


def trial_medians(path, measures):
    """{(rung, measure): [values]} from a ladder's per-run measures (scripts/collect_ladder_trials.py)."""
    trials = {}
    if os.path.exists(path):
        for r in csv.DictReader(open(path)):
            for k in measures:
                if r.get(k):
                    trials.setdefault((r["rung"], k), []).append(float(r[k]))
    return trials


def render_fresh_track(base):
    """The track ladders from learn's answer (the reduced default with the strict gate and the dead
    band) back to the whole default, on fresh seeds, each in its own order: each study's ladder.csv
    (fresh_track_ladder*.csv), its study.csv (each rung paired with the whole default, the top rung)
    and trial measures."""
    out = []
    for name in fresh_track_names(base):
        out += render_track_ladder(base, name, first=not out)
    return (out + render_track_verdicts(base) if out else []) + render_fig510_tiled(base)


def render_track_ladder(base, name, first):
    path = os.path.join(base, name + ".csv")
    spath = os.path.join(base, name + "_study.csv")
    if not os.path.exists(spath):
        return []
    runs = {}
    for r in csv.DictReader(open(spath)):
        runs.setdefault(r["rung"].split(" ", 1)[0], {})[r["seed"]] = r
    rows = list(csv.DictReader(open(path)))
    top = runs[rows[-1]["rung"]]
    seeds = sorted(top, key=int)
    trials = trial_medians(os.path.join(base, name + "_trials.csv"), ("in_band_last60_share",))

    def med(rung, k, fmt):
        v = trials.get((rung, k))
        return fmt.format(statistics.median(v)) if v else "—"
    body = []
    for r in rows:
        rung = r["rung"]
        count, ci, below = rung_cells(r)
        if rung == rows[-1]["rung"]:
            vs_top = "—"
        else:
            f, l, p = mcnemar([track_in_band(top[s]) for s in seeds], [track_in_band(runs[rung][s]) for s in seeds])
            vs_top = f"{f}, {l}, {p_text(p)}"
        change = r["change"].split(" ", 1)[1]
        body.append([rung, "learn's answer" if change == "base" else f"+ `{change}`", count, ci, below, vs_top,
                     med(rung, "in_band_last60_share", "{:.2f}")])
    command = [f"    hexafly --headless study track --seeds {seeds[0]}-{seeds[-1]}" + FROZEN_BASE +
               " --ladder " + " ".join(r["change"].split(" ", 1)[1] for r in rows[1:]), ""]
    head = table(["rung", "the default", "in band", "95% CI", "brought in, lost, p (vs the rung below)",
                  "brought in, lost, p (vs the former default)", "frozen windows in band"], body) + [""]
    if not first:
        return [f"The same ladder in another order, fresh seeds {seeds[0]}–{seeds[-1]}:", ""] + command + head
    out = ["#### The track ladder from learn's answer", ""]
    out += ["Learn's answer (the reduced default with the strict gate and the dead band) on `track` 0.71 → 0.57",
           f"→ 0.71 BL/s, fresh seeds {seeds[0]}–{seeds[-1]}, and the departures it leaves out added back one at a "
           "time up to",
           "the former default (every one back: the top rung); each rung paired by seed with the rung below and",
           "with the former default (McNemar's exact test); the share of the frozen test's last 60 windows",
           "within 0.05 BL/s (median over the seeds). Rung 1, learn's answer with the frozen gain, is",
           "`hexafly`'s default now (docs/MODEL.md §2).", ""]
    return out + command + head


def ladder_runs(base, name):
    """([change, ...] by rung, {rung: {seed: passes}}) of one track ladder study."""
    rows = list(csv.DictReader(open(os.path.join(base, name + ".csv"))))
    runs = {}
    for r in csv.DictReader(open(os.path.join(base, name + "_study.csv"))):
        runs.setdefault(int(r["rung"].split(" ", 1)[0]), {})[r["seed"]] = track_in_band(r)
    return [r["change"].split(" ", 1)[1] for r in rows], runs


def pooled_runs(base, changes):
    """The changes added together on every track ladder that adds them on adjacent rungs: each
    ladder's runs at the rung with the last and at the rung below the first, pooled over the
    ladders' (disjoint) seeds: ({seed: passes} with them, {seed: passes} without), or None."""
    with_, without = {}, {}
    for name in fresh_track_names(base):
        order, runs = ladder_runs(base, name)
        at = sorted(order.index(c) for c in changes if c in order)
        if len(at) != len(changes) or at[-1] - at[0] != len(changes) - 1:
            continue
        with_.update(runs[at[-1]])
        without.update(runs[at[0] - 1])
    return (with_, without) if with_ else None


def pooled_verdict(base, changes):
    """pooled_runs' (in band with them, without, brought in, lost, p, runs paired), McNemar's
    exact test, or None."""
    pooled = pooled_runs(base, changes)
    if pooled is None:
        return None
    with_, without = pooled
    seeds = sorted(with_, key=int)
    above, below = [with_[s] for s in seeds], [without[s] for s in seeds]
    return (sum(above), sum(below)) + mcnemar(below, above) + (len(seeds),)


def fresh_track_names(base):
    return sorted(f[:-4] for f in os.listdir(base) if f.startswith("fresh_track_ladder") and f.endswith(".csv")
                  and not f.endswith(("_study.csv", "_trials.csv")))


# What the two track ladders decide, each departure (or pair) added where both ladders add it.
DECIDED = (("learning.frozen_error_scale_bl_s=0.125",), ("learning.confirm_windows=2",),
           ("learning.steps=signed_error",), ("learning.map_input=error,phases",),
           ("learning.steps=signed_error", "learning.map_input=error,phases"), ("learning.input_update=never",))


def render_track_verdicts(base):
    body = []
    for changes in DECIDED:
        v = pooled_verdict(base, changes)
        if v is None:
            continue
        _, _, f, l, p, n = v
        verdict = "pays" if p < 0.05 and f > l else "does not pay"
        body.append([" with ".join(f"`{c}`" for c in changes), str(n), f"{f}, {l}, {p_text(p)}", verdict])
    if not body:
        return []
    return ["Both ladders together: each departure against the rung below it, on every ladder that adds it",
            "(in that ladder's order, so its company differs between them; a pair: the rung below the first",
            "against the rung with both), the seeds pooled:", ""] + \
        table(["added", "runs paired", "brought in, lost, p", "verdict"], body) + [""]


def render_fig510_tiled(base):
    """Fig. 5.10 (from the fastest point to 0.46 BL/s) on fresh seeds: the default, + the phases as
    the map's input, + signed steps: the study's ladder.csv (fig510_tiled.csv) and study.csv."""
    path = os.path.join(base, "fig510_tiled.csv")
    spath = os.path.join(base, "fig510_tiled_study.csv")
    if not os.path.exists(path) or not os.path.exists(spath):
        return []
    rule = segments_in_band([0.46])
    runs = {}
    for r in csv.DictReader(open(spath)):
        runs.setdefault(r["rung"].split(" ", 1)[0], {})[r["seed"]] = r
    rows = list(csv.DictReader(open(path)))
    seeds = sorted(runs["0"], key=int)
    body = []
    for r in rows:
        rung = r["rung"]
        count, ci, below = rung_cells(r)
        vs = "—"
        if rung != "0":
            f, l, p = mcnemar([rule(runs["0"][s]) for s in seeds], [rule(runs[rung][s]) for s in seeds])
            vs = f"{f}, {l}, {p_text(p)}"
        speeds = [number(runs[rung][s]["segment1.mean_speed_bl_s"]) for s in seeds]
        change = r["change"].split(" ", 1)[1]
        body.append([rung, "`hexafly`'s default" if change == "base" else f"+ `{change}`", count, ci, below, vs,
                     median_iqr(speeds, 2)])
    out = ["#### The tiled map on Fig. 5.10", "",
           "The tests above decided on `learn` and `track`. Fig. 5.10's test (the map learned at 0.57 BL/s from",
           f"G1, then from the fastest point (135°, 225°) to 0.46 BL/s, 300 s), fresh seeds {seeds[0]}–{seeds[-1]}: "
           "the default,",
           "and the tiled map added back (the phases as the map's input, then signed steps); each rung paired",
           "by seed with the rung below and with the default (McNemar's exact test); the segment's speed over",
           "its last third (median, interquartile range).", "",
           f"    hexafly --headless study track --profile 0.46 --duration 300 --phases 135,225 --seeds "
           f"{seeds[0]}-{seeds[-1]} --ladder " + " ".join(r["change"].split(" ", 1)[1] for r in rows[1:]), ""]
    return out + table(["rung", "the default", "in band", "95% CI", "brought in, lost, p (vs the rung below)",
                        "brought in, lost, p (vs the default)", "speed (BL/s)"], body) + [""]
