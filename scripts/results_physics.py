"""docs/RESULTS.md: ODE's iterative solver (physics.stepper=quick) against the exact one on the
three gaits' walks, with the inertia floor that keeps it from blowing up (docs/results/physics/)."""
import csv
import os
import statistics

from results_tables import mcnemar, median_iqr, number, p_text, table, wilcoxon


def render_solver(root):
    base = os.path.join(root, "docs", "results", "physics")
    out = ["## ODE's iterative solver", "",
           "Walks of 30 s from rest in each gait, seeds 501-510, under the exact solver (`dWorldStep`, the",
           "default) and the iterative one (`dWorldQuickStep`, 20 sweeps), each with a floor under every body's",
           "principal moments of inertia (`physics.min_inertia`, mg·mm²). Speed: median (interquartile range)",
           "over the seeds of the runs that did not blow up for good (three blow-ups within 10 s end a run); upright:",
           "runs standing at the end; blown up: runs ended so. (The iterative solver reorders its constraint rows",
           "with ODE's one global random generator, so its runs also depend on what else the process stepped.)", "",
           "    hexafly --headless study walk --seeds 501-510 --set duration_s=30 --vary controller.gait=G1,G2,G3 "
           "--vary physics.min_inertia=0,0.1",
           "    hexafly --headless study walk --seeds 501-510 --set duration_s=30 --set physics.stepper=quick "
           "--vary controller.gait=G1,G2,G3 --vary physics.min_inertia=0,0.03,0.1,0.3,1", ""]
    body = []
    for name, solver in (("solver_exact.csv", "exact"), ("solver_quick.csv", "quick")):
        path = os.path.join(base, name)
        if not os.path.exists(path):
            continue
        by = {}
        for r in csv.DictReader(open(path)):
            by.setdefault(r["physics.min_inertia"], {}).setdefault(r["controller.gait"], []).append(r)
        for floor in sorted(by, key=float):
            cells = []
            for gait in ("G1", "G2", "G3"):
                rows = by[floor].get(gait, [])
                ran = [r for r in rows if r["status"] == "ok"]
                up = sum(number(r["upright"]) == 1 for r in ran)
                blew = len(rows) - len(ran)
                cells.append(f"{median_iqr([number(r['speed_bl_s']) for r in ran], 3)}, {up}/{len(rows)} upright" +
                             (f", {blew} blown up" if blew else ""))
            body.append([solver, floor] + cells)
    if not body:
        return out + ["(not measured yet)", ""]
    return out + table(["solver", "inertia floor", "G1 (BL/s)", "G2 (BL/s)", "G3 (BL/s)"], body) + [""] + \
        render_step_size(root)


def render_step_size(root):
    path = os.path.join(root, "docs", "results", "physics", "step_size.csv")
    out = ["### The step size", "",
           "The exact solver at dt = 10 ms (the default) and 20 ms (half the steps), the same walks and seeds;",
           "each gait's speed (median, interquartile range) and its change from 10 ms, and the gaps between the",
           "gaits' medians.", "",
           "    hexafly --headless study walk --seeds 501-510 --set duration_s=30 --vary controller.gait=G1,G2,G3 "
           "--vary dt_s=0.01,0.02", ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["dt_s"], {}).setdefault(r["controller.gait"], []).append(number(r["speed_bl_s"]))
    med = {dt: {g: statistics.median(v) for g, v in gaits.items()} for dt, gaits in by.items()}
    ref = med.get("0.01", {})
    body = []
    for dt in sorted(by, key=float):
        cells = []
        for g in ("G1", "G2", "G3"):
            change = f", {100 * (med[dt][g] / ref[g] - 1):+.1f} %" if g in ref and dt != "0.01" else ""
            cells.append(median_iqr(by[dt].get(g, []), 3) + change)
        gaps = f"{med[dt]['G2'] - med[dt]['G1']:.3f} / {med[dt]['G3'] - med[dt]['G2']:.3f}"
        body.append([f"{1e3 * float(dt):.0f} ms"] + cells + [gaps])
    return out + table(["dt", "G1 (BL/s)", "G2 (BL/s)", "G3 (BL/s)", "gaps G2−G1 / G3−G2"], body) + [""] + \
        render_step_size_learn(root)


def render_step_size_learn(root):
    path = os.path.join(root, "docs", "results", "physics", "step_size_learn.csv")
    out = ["`learn` 0.57 BL/s from G1 (1500 s, the walled arena, the reflex on) at both step sizes, seeds",
           "521-540, paired by seed: in band (mean |error| of the last 20 trials ≤ 0.05 BL/s) with McNemar's test,",
           "falls (median, interquartile range; total) with Wilcoxon's.", "",
           "    hexafly --headless study learn --target 0.57 --seeds 521-540 --vary dt_s=0.01,0.02", ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(r["dt_s"], {})[r["seed"]] = r
    ref = by.get("0.01", {})
    body = []
    for dt in sorted(by, key=float):
        runs = by[dt]
        seeds = sorted(s for s in runs if s in ref)
        inb = [number(runs[s]["in_band"]) == 1 for s in seeds]
        falls = [number(runs[s]["falls"]) for s in seeds]
        row = [f"{1e3 * float(dt):.0f} ms", f"{sum(inb)}/{len(seeds)}", f"{median_iqr(falls, 0)}; {sum(falls):.0f}"]
        if dt == "0.01":
            row += ["—", "—"]
        else:
            fixed, lost, p = mcnemar([number(ref[s]["in_band"]) == 1 for s in seeds], inb)
            row += [f"{fixed}, {lost}, {p_text(p)}", p_text(wilcoxon([number(ref[s]["falls"]) for s in seeds], falls))]
        body.append(row)
    return out + table(["dt", "in band", "falls", "vs 10 ms: brought in, lost, p", "falls p"], body) + [""]
