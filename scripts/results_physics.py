"""docs/RESULTS.md: ODE's iterative solver (physics.stepper=quick) against the exact one on the
three gaits' walks, with the inertia floor that keeps it from blowing up (docs/results/physics/)."""
import csv
import os
import statistics

from results_fidelity import render_fidelity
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
        render_step_size(root) + render_learn_time(root) + render_command_time(root) + render_fidelity(root)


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
    tuned = os.path.join(root, "docs", "results", "physics", "step_size_learn_tuned.csv")
    if os.path.exists(tuned):
        for name, flags in (("servo_gain_30", "physics.servo_gain_per_s=30"),
                            ("servo_gain_30+joint_erp_0.4", "physics.servo_gain_per_s=30, physics.joint_erp=0.4")):
            runs = {r["seed"]: r for r in csv.DictReader(open(tuned)) if r["variant"] == name}
            seeds = sorted(s for s in runs if s in ref)
            if not seeds:
                continue
            inb = [number(runs[s]["in_band"]) == 1 for s in seeds]
            falls = [number(runs[s]["falls"]) for s in seeds]
            fixed, lost, p = mcnemar([number(ref[s]["in_band"]) == 1 for s in seeds], inb)
            body.append([f"20 ms, {flags}", f"{sum(inb)}/{len(seeds)}", f"{median_iqr(falls, 0)}; {sum(falls):.0f}",
                         f"{fixed}, {lost}, {p_text(p)}",
                         p_text(wilcoxon([number(ref[s]["falls"]) for s in seeds], falls))])
    return out + table(["dt", "in band", "falls", "vs 10 ms: brought in, lost, p", "falls p"], body) + [""] + \
        render_step_size_falls(root)


# One factor at a time at 20 ms (step_size_ablation.csv's variants): the flags and what they change.
ABLATION = (
    ("ref_10ms", "dt_s=0.01", "the default step"),
    ("base_20ms", "dt_s=0.02", "half the steps"),
    ("servo_gain_30", "physics.servo_gain_per_s=30", "the servo's gain per step (gain x dt) back to 0.6"),
    ("joint_erp_0.4", "physics.joint_erp=0.4", "the joints' error reduction per second back to 10 ms's"),
    ("servo_gain_30+joint_erp_0.4", "physics.servo_gain_per_s=30 physics.joint_erp=0.4", "both"),
    ("min_inertia_0.01", "physics.min_inertia=0.01", "the legs' moments raised (their thinnest ~4000x; the body's untouched)"),
    ("min_inertia_0.1", "physics.min_inertia=0.1", "every moment at least 0.1 mg·mm² (the legs' ~1000x, the body's roll 2.9x)"),
    ("adhesion_stance", "physics.adhesion_when=stance", "adhesion over the whole stance, not the power stroke"),
    ("adhesion_half", "physics.adhesion_nN=10000", "half the adhesion"),
    ("friction_slip_0", "physics.friction_slip=0", "no pad slip"),
    ("contact_stiffness_x4", "physics.contact_stiffness=1.6e6", "contacts 4x stiffer"),
    ("contact_damping_x4", "physics.contact_damping=6000", "contacts 4x more damped"),
    ("servo_damping_2000", "physics.servo_damping=2000", "compliant servos"),
    ("turn_coxa", "learning.turn_whole_leg=false learning.turn_in_swing=false", "the reflex turns with the coxa, at once"),
    ("no_walls", "arena.walls=false", "no walls (so no turns)"),
    ("avoid_trigger_6", "learning.avoid_trigger_mm=6", "the reflex turns 6 mm from a wall (the legs off it)"),
    ("no_reflex", "learning.avoidance=false", "no reflex (the robot pushes against the walls)"),
)


def render_learn_time(root):
    path = os.path.join(root, "docs", "results", "physics", "learn_time.csv")
    out = ["### The cost of a learn", "",
           "A 1500-s `learn` (seed 1, one thread) timed under each setting one after the other on one machine",
           "(`build/bench/hexafly_bench_learn`, median of the runs; scripts/bench_learn_csv.py writes the CSV):",
           "wall time and its ratio to the first row's. The exact stepper's dense LCP (ODE's `solveL1Straight`,",
           "`solveL1Transposed`, `factorMatrixAsLDLT`) is most of a step; `physics.torque_limit_rows=when_reached`",
           "moves the 18 motor rows out of its pivoting (above: the same walk).", ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    rows = list(csv.DictReader(open(path)))
    ref = number(rows[0]["median_s"]) if rows else None  # the first row: today's stepper
    body = [[r["label"], f"`{r['settings']}`" if r["settings"] else "—", r["runs"],
             f"{number(r['median_s']):.1f} s ({number(r['min_s']):.1f}–{number(r['max_s']):.1f})",
             f"{ref / number(r['median_s']):.2f}×" if ref else "—"] for r in rows]
    return out + table(["setting", "flags", "runs", "wall time (min–max)", "speed-up"], body) + [""]


def render_command_time(root):
    path = os.path.join(root, "docs", "results", "physics", "command_time.csv")
    out = ["### The cost of a report and of a study", "",
           "Whole commands timed one after the other on one machine (scripts/bench_commands_csv.py: the",
           "wall time of `hexafly --headless COMMAND --out TEMP --quiet`, median of the runs); the speed-up",
           "is over the first row of its group.", ""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    rows = list(csv.DictReader(open(path)))
    first = {}
    body = []
    for r in rows:
        ref = first.setdefault(r["group"], number(r["median_s"]))
        wall = number(r["median_s"])
        minutes = f" = {wall / 60:.1f} min" if wall >= 120 else ""
        body.append([r["group"], r["label"], f"`{r['command']}`", r["runs"],
                     f"{wall:.1f} s{minutes} ({number(r['min_s']):.1f}–{number(r['max_s']):.1f})",
                     f"{ref / wall:.2f}×"])
    cores = sorted({r["cores"] for r in rows})
    return out + table(["what", "setting", "command", "runs", "wall time (min–max)", "speed-up"], body) + [
        "", f"({'/'.join(cores)} cores.)", ""]


def render_step_size_falls(root):
    base = os.path.join(root, "docs", "results", "physics")
    out = ["### Where the step size's falls come from", "",
           "Shorter learns (300 s, seeds 521-530), falls counted as above; *in a turn*: the tip-over began",
           "within 0.5 s of the reflex turning. First the step size alone:", "",
           "    hexafly --headless study learn --target 0.57 --seeds 521-530 --set duration_s=300 "
           "--vary dt_s=0.005,0.01,0.0125,0.015,0.0175,0.02", ""]
    sweep = os.path.join(base, "step_size_sweep.csv")
    ablation = os.path.join(base, "step_size_ablation.csv")
    if not os.path.exists(sweep) or not os.path.exists(ablation):
        return out + ["(not measured yet)", ""]

    def cells(rows, ref):
        falls = [number(rows[s]["falls"]) for s in sorted(rows)]
        turning = sum(number(r["falls_turning"]) for r in rows.values())
        seeds = sorted(s for s in rows if s in ref)
        p = wilcoxon([number(ref[s]["falls"]) for s in seeds], [number(rows[s]["falls"]) for s in seeds])
        return [f"{sum(falls):.0f}", f"{sum(f > 0 for f in falls)}/{len(falls)}", f"{turning:.0f}",
                f"{sum(number(r['in_band']) == 1 for r in rows.values())}/{len(rows)}", p_text(p)]
    by = {}
    for r in csv.DictReader(open(sweep)):
        by.setdefault(r["dt_s"], {})[r["seed"]] = r
    ref = by.get("0.01", {})
    body = [[f"{1e3 * float(dt):g} ms"] + cells(by[dt], ref) for dt in sorted(by, key=float)]
    head = ["falls", "runs with a fall", "in a turn", "in band", "falls p (Wilcoxon, vs {})"]
    out += table(["dt"] + head[:-1] + [head[-1].format("10 ms")], body) + [""]
    out += ["Then one factor at a time at 20 ms (`--set dt_s=0.02` and the setting), the same seeds, against",
            "20 ms as it is:", ""]
    by = {}
    for r in csv.DictReader(open(ablation)):
        by.setdefault(r["variant"], {})[r["seed"]] = r
    ref = by.get("base_20ms", {})
    body = [[f"`{flags}`", what] + cells(by[name], ref) for name, flags, what in ABLATION if name in by]
    out += table(["setting", "what it changes"] + head[:-1] + [head[-1].format("20 ms")], body) + [""]
    out += ["The falls grow with the step from 12.5 ms on, most of them begun in the reflex's turns. No",
            "numerical constant brings 20 ms back to 10 ms: the servo's gain per step and the joints' error",
            "reduction per second set to 10 ms's remove most falls over 300 s but not over 1500 s (the table",
            "above); what removes them changes the robot (adhesion over the whole stance, the moments of",
            "inertia raised); stiffer contacts make it worse. A trace of one fall (seed 526 at 186 s, 20 ms with the servo gain 30) shows",
            "the whole robot pitching some 40° within one step with four feet down and every joint within",
            "4° of its target: an impulse the contacts and servos do not report, not a slow tip. The",
            "mechanism is not found; 20 ms stays an option (`--set dt_s=0.02`), not the default.", ""]
    return out
