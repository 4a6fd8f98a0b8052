"""docs/RESULTS.md's section on the speed landscape's top (issue: Fig. 5.10 starts at about 0.89
BL/s and Fig. 5.6 at about 1.0, while Table 5.1's tripod walks 0.77): the shape of each measured
landscape (docs/results/landscape/, written by scripts/collect_landscapes.py from `study
landscape` folders) beside the paper's numbers."""
import csv
import math
import os
import textwrap

from results_tables import table

PAPER = {"G1": 0.6, "G2": 0.73, "G3": 0.77}
GAITS = {"G1": (270.0, 180.0), "G2": (240.0, 120.0), "G3": (180.0, 0.0)}
FIG_510_START, FIG_56_START = 0.89, 1.0


def read_grid(path):
    """{(phi2, phi3): mean speed or None when a seed fell there} and the grid step."""
    grid = {}
    for r in csv.DictReader(open(path)):
        up = r["upright_seeds"] == r["seeds"] and r["speed_mean_bl_s"] != ""
        grid[(float(r["phi2"]), float(r["phi3"]))] = float(r["speed_mean_bl_s"]) if up else None
    step = sorted({p for p, _ in grid})[1] - sorted({p for p, _ in grid})[0]
    return grid, step


def neighbours(p, step, diagonal):
    offs = [(-1, 0), (1, 0), (0, -1), (0, 1)] + ([(-1, -1), (-1, 1), (1, -1), (1, 1)] if diagonal else [])
    return [((p[0] + a * step) % 360.0, (p[1] + b * step) % 360.0) for a, b in offs]


def shape(grid, step):
    up = {p: v for p, v in grid.items() if v is not None}
    vs = list(up.values())
    g = {k: up.get(p) for k, p in GAITS.items()}
    top = max(up, key=up.get)
    maxima = sum(1 for p, v in up.items()
                 if all(grid.get(q) is None or v > grid[q] for q in neighbours(p, step, True)))
    mean = sum(vs) / len(vs)
    sd = math.sqrt(sum((v - mean) ** 2 for v in vs) / (len(vs) - 1))
    # Roughness: the RMS of each point's departure from the mean of its four neighbours, over
    # the landscape's SD (0 for a plane; about 1.1 for independent noise).
    res = []
    for p, v in up.items():
        ns = [grid[q] for q in neighbours(p, step, False) if grid.get(q) is not None]
        if len(ns) == 4:
            res.append(v - sum(ns) / 4)
    rough = math.sqrt(sum(r * r for r in res) / len(res)) / sd
    return {"g": g, "max": up[top], "top": top, "above_g3": sum(v > g["G3"] for v in vs) / len(vs),
            "fallen": len(grid) - len(up), "maxima": maxima, "rough": rough,
            "table_rms": math.sqrt(sum((g[k] - PAPER[k]) ** 2 for k in PAPER) / 3)}


def reading(shapes):
    """What the slip axis shows, in numbers from the table (stride 1.6 mm)."""
    axis = [(float(v["physics.friction_slip"]), s) for v, s in shapes if float(v["controller.stride_mm"]) == 1.6]
    if len(axis) < 2:
        return []
    (s0, a), (s1, b) = axis[0], axis[-1]
    reaching = [(v, s) for v, s in shapes if s["max"] >= FIG_510_START]
    best = min(reaching, key=lambda vs: vs[1]["table_rms"]) if reaching else None
    ordered = [f"{x:g}" for x, s in axis if s["g"]["G1"] < s["g"]["G2"] < s["g"]["G3"]]
    reach = [f"{x:g}" for x, s in axis if s["max"] / s["g"]["G3"] >= FIG_510_START / PAPER["G3"]]
    return textwrap.wrap(
        f"Along the slip axis the top falls from {a['max'] / a['g']['G3']:.2f} × G3 (slip {s0:g}) to "
        f"{b['max'] / b['g']['G3']:.2f} (slip {s1:g}) and the landscape smooths (roughness {a['rough']:.2f} to "
        f"{b['rough']:.2f}, local maxima {a['maxima']} to {b['maxima']}): with the wet pad's viscous slip a stance foot "
        "that pushes slower or faster than the body drags on it in proportion to the difference, so the body "
        "settles near the stance feet's mean and the gaits differ less; feet that stick hold until the friction "
        "limit, and the feet that push fastest carry the body. Fig. 5.10's start (at least 1.16 × G3) is reached with slip " + (", ".join(reach) or "none") +
        "; Table 5.1's order G1 < G2 < G3 holds with slip " + (", ".join(ordered) or "none") + "." +
        (fit_sentence(*best) if best else ""), 100)


def fit_sentence(v, s):
    gaits = " / ".join(f"{s['g'][k]:.2f}" for k in PAPER)
    return (f" Of the robots whose top reaches {FIG_510_START} BL/s, the one nearest Table 5.1 is "
            f"{condition_label(v)}: {gaits} (RMS {s['table_rms']:.3f}) with its top {s['max']:.2f} BL/s "
            f"({s['max'] / s['g']['G3']:.2f} × G3), {FIG_56_START - s['max']:.2f} short of Fig. 5.6's start.")


def condition_label(v):
    return f"slip {float(v['physics.friction_slip']):g}, stride {float(v['controller.stride_mm']):g} mm"


def render_landscape(root):
    base = os.path.join(root, "docs", "results", "landscape")
    path = os.path.join(base, "variants.csv")
    out = ["## The speed landscape's top", ""] + textwrap.wrap(
        "The paper's figures start learning at about 0.89 BL/s (Fig. 5.10) and about 1.0 (Fig. 5.6), 1.16-1.3 "
        "times Table 5.1's tripod, and call the phase space \"highly non-linear\". Each landscape below is 576 "
        "phase pairs (15° grid), each point settled one cycle and measured over two, the mean of the seeds (a "
        "point where any seed fell is left out); the robot is the default but for the pad slip "
        "(`physics.friction_slip`, the wet pad's viscous shear) and the stride (`controller.stride_mm`). Above "
        "G3: the share of upright points faster than G3; local maxima: points faster than their eight "
        "neighbours; roughness: the RMS of each point's departure from its four neighbours' mean over the "
        "landscape's SD (0 for a plane, about 1.1 for noise); Table 5.1 RMS: the gaits' distance from "
        "0.6 / 0.73 / 0.77.", 100) + [""]
    if not os.path.exists(path):
        return out + ["(not measured yet)", ""]
    body, shapes = [], []
    variants = sorted(csv.DictReader(open(path)),
                      key=lambda v: (float(v["physics.friction_slip"]), float(v["controller.stride_mm"])))
    for v in variants:
        grid, step = read_grid(os.path.join(base, v["file"]))
        if not any(x is not None for x in grid.values()):
            body.append([condition_label(v), v["seeds"], "no point upright in every seed (blown up or fallen)"] +
                        [""] * 7)
            continue
        s = shape(grid, step)
        shapes.append((v, s))
        g = s["g"]
        body.append([condition_label(v), v["seeds"], " / ".join(f"{g[k]:.2f}" for k in PAPER),
                     f"{s['table_rms']:.3f}", f"{s['max']:.2f} at ({s['top'][0]:.0f}°, {s['top'][1]:.0f}°)",
                     f"{s['max'] / g['G3']:.2f}", f"{100 * s['above_g3']:.0f} %", str(s["maxima"]),
                     f"{s['rough']:.2f}", str(s["fallen"])])
    out += table(["robot", "seeds", "G1 / G2 / G3 (BL/s)", "Table 5.1 RMS", "fastest point", "max / G3",
                  "above G3", "local maxima", "roughness", "points fallen"], body)
    out += [""] + reading(shapes)
    out += ["", f"The paper: G1 / G2 / G3 0.60 / 0.73 / 0.77, a point at about {FIG_510_START} "
            f"({FIG_510_START / PAPER['G3']:.2f} × G3) and one at about {FIG_56_START} "
            f"({FIG_56_START / PAPER['G3']:.2f} × G3).", "",
            "    hexafly --headless study landscape --seeds 1-3 --vary physics.friction_slip=0,5e-05,0.0001,0.0002,"
            "0.0003,0.0005 --out slip",
            "    hexafly --headless study landscape --seeds 1-3 --vary controller.stride_mm=1.4,1.8 --out stride",
            "    hexafly --headless study landscape --seeds 1-3 --set physics.friction_slip=0 --vary controller.stride_mm=1.5 "
            "--out sticking",
            "    scripts/collect_landscapes.py slip stride sticking", ""]
    return out
