"""docs/RESULTS.md: the departures measured against leaving them out, on seeds they were not
developed on (a departure that does not pay for itself leaves hexafly's default and stays
selectable; docs/MODEL.md §2). Each test pairs runs with and without the departure by seed:
in band under each, McNemar's exact test; it pays when it brings significantly more runs into
the band than it loses (p < 0.05)."""
import csv
import math
import os
import statistics

from results_addback import FORMER, pooled_runs, render_addback, render_fresh, render_fresh_track
from results_tables import learn_in_band, mcnemar, number, p_text, table, track_in_band

VARYING = "0.46,0.89,0.57,0.71,0.46,0.71,0.89,0.57,0.71,0.46"


def paired(path, column, with_value, rule):
    """{seed: passes} with and without the departure, from a study varying `column`."""
    runs = {}
    for r in csv.DictReader(open(path)):
        runs.setdefault(r[column] == with_value, {})[r["seed"]] = rule(r)
    return runs.get(True, {}), runs.get(False, {})


def row(name, kind, test, with_, without, span=None):
    seeds = sorted(s for s in with_ if s in without)
    f, l, p = mcnemar([without[s] for s in seeds], [with_[s] for s in seeds])
    pays = f > l and p < 0.05
    span = span or f"{min(int(s) for s in seeds)}–{max(int(s) for s in seeds)}"
    return [name, kind, test, span, f"{sum(with_[s] for s in seeds)}/{len(seeds)}",
            f"{sum(without[s] for s in seeds)}/{len(seeds)}", f"{f}, {l}, {p_text(p)}",
            "pays" if pays else "does not pay"]


def ladder_rung(path, change, rule=track_in_band, names=False):
    """A ladder rung against the one below, from ladder.csv and its study.csv (rung column);
    with names, also the two rungs' names (the trials files' rung numbers)."""
    study = path.replace(".csv", "_study.csv")
    if not os.path.exists(study):
        return None
    by = {}
    for r in csv.DictReader(open(study)):
        by.setdefault(r["rung"], {})[r["seed"]] = rule(r)
    rungs = sorted(by, key=lambda k: int(k.split(" ", 1)[0]))
    for below, here in zip(rungs, rungs[1:]):
        if here.split(" ", 1)[1] == change:
            return (by[here], by[below], here, below) if names else (by[here], by[below])
    return None


def ladder_rung_row(base, k, name, test, rule):
    """A KEPT entry's rung on an earlier default's ladder (k["ladder"]), as a kept-table row."""
    found = ladder_rung(os.path.join(base, f"{k['ladder']}_{name}.csv"), f"{k['param']}={k['with']}", rule, True)
    if not found:
        return None
    with_, without, here, below = found
    trials = trial_rows(os.path.join(base, f"{k['ladder']}_{name}_trials.csv"))
    rung = {here.split(" ", 1)[0]: k["with"], below.split(" ", 1)[0]: k["without"]}
    rows = [dict(r, **{k["param"]: rung[r["rung"]]}) for r in trials if r["rung"] in rung]
    return row(k["label"], k["kind"], test + ", on the ladder of the default of the time, against the rung below",
               with_, without) + last60(rows, k)


def loo_tables(base):
    """The leave-one-out tests at the current default (scripts/collect_loo.py): per CSV, the
    departure, the experiment, and the runs in band with it and without, paired by seed."""
    rows = []
    for f in sorted(os.listdir(base)):
        if not (f.startswith("loo_learn_") or f.startswith("loo_track_")):
            continue
        kind = f.split("_")[1]
        rule = learn_in_band if kind == "learn" else track_in_band
        with_, without, name, values = {}, {}, None, {}
        for r in csv.DictReader(open(os.path.join(base, f))):
            name = name or next(iter(r))
            side = with_ if r["with_departure"] == "1" else without
            side[r["seed"]] = rule(r)
            values[r["with_departure"]] = r[name]
        test = "learn 0.57 BL/s from G1" if kind == "learn" else "track 0.71 → 0.57 → 0.71 BL/s"
        rows.append((name, values.get("1"), values.get("0"), test, with_, without))
    return rows


def render_loo(base):
    rows = sorted(loo_tables(base), key=lambda r: (r[0], r[3]))
    if not rows:
        return [], {}
    out = ["#### Each departure left out of the default of the time", "",
           "Every departure then in `hexafly`'s default, left out one at a time (set to the paper's value)",
           "while the others stay, on seeds none of them was developed on; paired by seed with the default.",
           "The verdicts change the default together, once every departure has been tested in the same default",
           "(the default below is the one these runs had) and those that do not pay have been left out",
           "together (below). A departure that brings more runs into the band than it loses with",
           "0.05 ≤ p < 0.3 is measured on 20 more held-out seeds (341–360) and decided on all 40.",
           ""]
    body, decided = [], {}
    for name, on, off, test, with_, without in rows:
        r = row(f"`{name}={on}` (without: {off})", "", test, with_, without)
        seeds = sorted(s for s in with_ if s in without)
        f, l, p = mcnemar([without[s] for s in seeds], [with_[s] for s in seeds])
        undecided = r[7] != "pays" and f > l and p < 0.3 and len(seeds) < 40
        verdict = "undecided: 20 more seeds" if undecided else r[7]
        body.append([r[0], r[2], r[3], r[4], r[5], r[6], verdict])
        decided.setdefault(f"`{name}={on}`", []).append((test.split(" ")[0], verdict))
    out += table(["departure", "test", "seeds", "in band with it", "without", "brought in, lost, p", "verdict"],
                 body) + [""]
    out += ["One at a time, a departure pays when it pays on one test, and does not when it pays on none",
            "and is undecided on none:", ""]
    fates = {}
    for dep, tests in decided.items():
        pays = [t for t, v in tests if v == "pays"]
        open_ = [t for t, v in tests if v.startswith("undecided")]
        fates[dep] = ("leaves the default" if not pays and not open_ else
                      f"pays (on {' and '.join(pays)})" if pays else f"undecided on {' and '.join(open_)}")
        out.append(f"- {dep}: " + (fates[dep] if fates[dep] != "leaves the default" else "does not pay"))
    out.append("")
    out += ["Command: the default, and the default with one departure left out, on the same seeds, e.g.", "",
            "    hexafly --headless study learn --target 0.57 --seeds 321-340",
            "    hexafly --headless study learn --target 0.57 --seeds 321-340 --set learning.gate=paper",
            "    scripts/collect_loo.py DIR learning.gate=paper learn   # joins them into docs/results/models/", ""]
    return out, fates


def render_together(base, fates):
    """The departures that did not pay one at a time, left out together, against the default,
    paired by seed (scripts/collect_loo_together.py)."""
    body, left, lost_any = [], set(), False
    for kind in ("learn", "track"):
        path = os.path.join(base, f"loo_together_{kind}.csv")
        if not os.path.exists(path):
            continue
        rule = learn_in_band if kind == "learn" else track_in_band
        test = "learn 0.57 BL/s from G1" if kind == "learn" else "track 0.71 → 0.57 → 0.71 BL/s"
        with_, without, measured = {}, {}, {"1": {}, "0": {}}
        for r in csv.DictReader(open(path)):
            (with_ if r["with_departures"] == "1" else without)[r["seed"]] = rule(r)
            left.update(r["left_out"].split("; "))
            for k in ("learned_worse_share", "step_last60_deg"):
                if r.get(k):
                    measured[r["with_departures"]].setdefault(k, []).append(float(r[k]))

        def median_of(flag, k, fmt):
            v = measured[flag].get(k)
            return fmt.format(statistics.median(v)) if v else "—"
        r = row("", "", test, with_, without)
        seeds = sorted(s for s in with_ if s in without)
        f, l, p = mcnemar([without[s] for s in seeds], [with_[s] for s in seeds])
        lost_any = lost_any or (f > l and p < 0.05)
        body.append([r[2], r[3], r[4], r[5], r[6],
                     median_of("1", "learned_worse_share", "{:.2f}") + " / " + median_of("0", "learned_worse_share", "{:.2f}"),
                     median_of("1", "step_last60_deg", "{:.1f}") + " / " + median_of("0", "step_last60_deg", "{:.1f}")])
    if not body:
        return []
    leaving = [d for d, fate in fates.items() if fate == "leaves the default"]
    out = ["#### Left out together", "",
           "The departures that did not pay one at a time (" + ", ".join(leaving) + "), left out of the",
           "default together, on seeds none of the tests above used, paired by seed with the default:", "",
           "    " + "; ".join(sorted(left)), "",
           "(a learn run uses none of a frozen map's values).", ""]
    out += table(["test", "seeds", "in band, the default", "without them", "brought in, lost, p",
                  "learned trials whose reward fell, median share (with / without)",
                  "step over the last 60 trials, median deg (with / without)"], body) + [""]
    out += ["(The trial measures are scripts/collect_ladder_trials.py's, from each run's learn.csv, or for",
            "track its frozen test's track.csv, where the map learns nothing.)", ""]
    if lost_any:
        out += ["Together they pay for themselves: left out at once they lose runs the default keeps, although",
                "none does when it alone is left out, so the default of the time kept them all. The two right-hand",
                "columns show what they answer together: without them the map learns from trials whose reward",
                "fell (the printed gate; the strict gate, DRF > max(b, 0), never does) and keeps stepping at its",
                "target (which the dead band, the two-window error and signed steps each calm), so each is",
                "redundant while the others stay. Ladders from the reduced default, adding them back one at a",
                "time (below), showed which of them the default needs.", ""]
    out += ["Command: the default, and the same study with them left out, e.g.", "",
            "    hexafly --headless study learn --target 0.57 --seeds 361-380" + FORMER,
            "    hexafly --headless study learn --target 0.57 --seeds 361-380 --set learning.gate=paper ...",
            "    scripts/collect_loo_together.py WITH WITHOUT learn", ""]
    return out


# Left by the track ladders from learn's answer (docs/results/models/fresh_track_ladder*.csv).
LEFT_ON_THE_LADDERS = (
    (("learning.steps=signed_error", "learning.map_input=error,phases"),
     "`learning.map_input=error,phases` with `learning.steps=signed_error` (the tiled map)", "mechanism"),
    (("learning.confirm_windows=2",), "`learning.confirm_windows=2` (a two-window error)", "engineering"),
    (("learning.input_update=never",), "`learning.input_update=never` (fixed input weights)", "mechanism"))


KEPT_TESTS = (("learn", "learn 0.57 BL/s from G1", learn_in_band, "study learn --target 0.57"),
              ("track", "track, each run on its learn run's map", track_in_band, "study track --maps-from LEARN_STUDY"))
# A former default's seed set: what its runs had on both sides, and the setting that repeats it.
STRICT_GATE = ("the strict gate on both sides", "--set learning.gate=strict")
KEPT = (  # a departure of a default left out of it: its CSVs kept_<stem>_<test><suffix>.csv, seed sets
    # (suffix, seeds[, a former default]); "left": it did not pay and left the default (rendered
    # under "Departures that left the default")
    {"stem": "steps", "param": "learning.steps", "with": "error", "without": "paper", "kind": "mechanism",
     "label": "`learning.steps=error` with the dead band, 40° steps and the frozen gain",
     "sets": (("", "321-340", STRICT_GATE), ("_2", "421-440", STRICT_GATE), ("_3", "441-460"))},
    {"stem": "gate", "param": "learning.gate", "with": "strict", "without": "paper", "kind": "mechanism",
     "label": "`learning.gate=strict` (learn only from a true improvement)", "sets": (("", "421-440"),),
     "left": True, "ladder": "gate_ladder"},
)
KEPT_HEAD = ["departure", "kind", "test", "seeds", "in band with it", "without", "brought in, lost, p", "verdict",
             "learned worse", "step (°)", "windows in band"]
KEPT_MEASURES = ["Medians over the runs, with and without: learned worse, the share of all the trials",
                 "the map learned from whose reward fell (— for a frozen map); over each run's last 60 iterations,",
                 "the step's length and the windows within 0.05 BL/s.", ""]


def render_kept(base):
    """Departures of the current default left out of it, the others kept, paired by seed."""
    out = ["### Departures kept, left out of the current default", "",
           "Each left out of the default while the others stay, paired by seed with the default.",
           "Error-scaled steps with the departures that act only on them (the dead band, 40° steps, the",
           "frozen gain) are one rule: `learning.steps=paper` leaves all four out. Seeds 321-340 are those of",
           "an earlier default's leave-one-out tests; 421-440 and 441-460 were used for nothing before; sets",
           "measured under the same default are then pooled. The runs of 321-340 and 421-440 had the strict",
           "gate on both sides (`learning.gate=strict`, the default of their time; it left the default after",
           "them, \"The strict gate, left out of the default of the time\" below); 441-460 ran under the",
           "current default.", ""] + KEPT_MEASURES
    body, commands = kept_rows(base, [k for k in KEPT if not k.get("left")])
    if not body:
        return out + ["(not measured yet)", ""]
    unpaid = sorted({r[0] for r in body} - {r[0] for r in body if r[7] == "pays"})  # on no test
    note = ["Still in the default while not paying here: " + "; ".join(unpaid) + ".", ""] if unpaid else []
    return out + table(KEPT_HEAD, body) + [""] + note + commands + \
        ["    scripts/collect_ladder_trials.py STUDY docs/results/models/kept_RULE_TEST_trials.csv TEST.csv", ""]


def render_kept_left(base):
    """The departures a kept-departure test showed not to pay, which then left the default."""
    out = []
    for k in (k for k in KEPT if k.get("left")):
        body, commands = kept_rows(base, [k])
        if k.get("ladder"):
            body = [r for r in (ladder_rung_row(base, k, name, test, rule) for name, test, rule, _ in KEPT_TESTS)
                    if r] + body
        if not body:
            continue
        ladder = ["On the ladder from `paper` of the default of its time (seeds 301-320, the rung below it the",
                  f"printed model; docs/results/models/{k['ladder']}_*.csv), and left out of that default"] \
            if k.get("ladder") else ["Left out of the default of its time"]
        out += [f"#### {k['label'].split(' (')[0]}, left out of the default of the time", ""] + ladder + [
                "while the others stayed, on seeds none of them was developed on, paired by seed. It brought no",
                "more runs into the band than it lost, so it left the default. The report's tables (\"The",
                "paper's model beside hexafly's\", the ladder, the baseline) were measured again without it.", ""] + \
            KEPT_MEASURES
        out += table(KEPT_HEAD, body) + [""] + commands + [""]
    return out


def kept_rows(base, entries):
    """The rows (one per test and seed set, and the sets pooled) and commands of KEPT entries."""
    body, commands = [], []
    for k in entries:
        for name, test, rule, command in KEPT_TESTS:
            groups = {}  # the sets measured under the same default, pooled
            for suffix, seeds, *former in k["sets"]:
                stem = f"kept_{k['stem']}_{name}{suffix}"
                path = os.path.join(base, stem + ".csv")
                if not os.path.exists(path):
                    continue
                where, setting = (f", {former[0][0]}", " " + former[0][1]) if former else ("", "")
                with_, without = paired(path, k["param"], k["with"], rule)
                rows = trial_rows(os.path.join(base, stem + "_trials.csv"))
                pooled, trials, spans, lines = groups.setdefault(where, (({}, {}), [], [], []))
                lines.append(row(k["label"], k["kind"], test + where, with_, without) + last60(rows, k))
                pooled[0].update(with_)
                pooled[1].update(without)
                trials += rows
                spans.append(seeds.replace("-", "–"))
                commands.append(f"    hexafly --headless {command} --seeds {seeds} "
                                f"--vary {k['param']}={k['with']},{k['without']}{setting}")
            for where, (pooled, trials, spans, lines) in groups.items():
                body += lines
                if len(spans) > 1:
                    body.append(row(k["label"], k["kind"], test + where + ", the sets pooled", *pooled,
                                    span=", ".join(spans)) + last60(trials, k))
    return body, commands


def trial_rows(path):
    """scripts/collect_ladder_trials.py's per-run measures of a study varying one departure."""
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def last60(rows, k):
    """Medians over the runs, with the departure and without, of collect_ladder_trials.py's
    measures (learned worse over the whole run, the others over its last 60 iterations)."""
    def cell(column, digits):
        m = [statistics.median([number(r[column]) for r in rows if r[k["param"]] == v] or [math.nan])
             for v in (k["with"], k["without"])]
        return ", ".join("—" if math.isnan(x) else f"{x:.{digits}f}" for x in m)
    return [cell("learned_worse_share", 2), cell("step_last60_deg", 1), cell("in_band_last60_share", 2)]


def render_departures(root):
    base = os.path.join(root, "docs", "results", "models")
    out = render_kept(base) + ["### Departures that left the default", "",
           "Each departure against leaving it out, paired by seed on seeds it was not developed on: runs in",
           "band with it and without, the runs it brought into the band and lost, McNemar's exact p. One that",
           "does not pay (p ≥ 0.05, or no more brought in than lost) leaves `hexafly`'s default and stays",
           "selectable (docs/MODEL.md §2).", ""]
    body = []
    rounds = ladder_rung(os.path.join(base, "former_ladder_track.csv"), "learning.prelearn_rounds=4")
    if rounds:
        body.append(row("`learning.prelearn_rounds=4` (learn again until a held-out check passes)", "engineering",
                        "track, the last rung of an earlier default's ladder", *rounds))
    loo = os.path.join(base, "loo_prelearn.csv")
    if os.path.exists(loo):
        body.append(row("`learning.prelearn_speeds_bl_s=" + VARYING + "` (a varying learning reference)",
                        "mechanism", "track, left out of the default of the time (with rounds)",
                        *paired(loo, "learning.prelearn_speeds_bl_s", VARYING, track_in_band)))
    floor = os.path.join(base, "loo_search_floor.csv")
    if os.path.exists(floor):
        body.append(row("`learning.search_floor=0.8` (a search that never decays)", "engineering",
                        "learn 0.57 BL/s from G1, left out of the default", 
                        *paired(floor, "learning.search_floor", "0.8", learn_in_band)))
    ladders = "track, the two track ladders from learn's answer"
    for changes, label, kind in LEFT_ON_THE_LADDERS:
        pooled = pooled_runs(base, changes)
        if pooled:
            body.append(row(label, kind, ladders, *pooled))
    if not body:
        lines, fates = render_loo(base)
        return out + ["(not measured yet)", ""] + lines + render_together(base, fates) + render_addback(base) + render_fresh(base) + render_fresh_track(base)
    out += table(["departure", "kind", "test", "seeds", "in band with it", "without", "brought in, lost, p",
                  "verdict"], body) + [""]
    out += ["Commands (the ladder's: above; the others with `--seeds 321-340`):", "",
            "    hexafly --headless study track --vary \"learning.prelearn_speeds_bl_s=" + VARYING + ";0.57\" "
            "--set learning.prelearn_rounds=4",
            "    hexafly --headless study learn --target 0.57 --vary learning.search_floor=0.8,0.2", ""]
    lines, fates = render_loo(base)
    return out + render_kept_left(base) + lines + render_together(base, fates) + render_addback(base) + render_fresh(base) + render_fresh_track(base)
