#!/usr/bin/env python3
"""A study's summary.json as a Markdown table: one row per condition, mean ± SE (and the
median with quartiles when asked) of the chosen metrics, plus in-band counts for learning
studies.

    python3 scripts/study_table.py results/study/summary.json [METRIC ...] [--median] [--digits=N]

Without metrics: every metric of the study."""
import json
import sys


def cell(m, median, d):
    if m["n"] == 0 or m["mean"] is None:
        return "—"
    if median:
        return f"{m['median']:.{d}f} ({m['q25']:.{d}f}–{m['q75']:.{d}f})"
    se = m["se"] if m["se"] is not None else float("nan")
    return f"{m['mean']:.{d}f} ± {se:.{d}f}"


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    median = "--median" in argv
    digits = next((int(a.split("=")[1]) for a in argv if a.startswith("--digits=")), 3)
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    with open(args[0]) as f:
        s = json.load(f)
    conds = s["conditions"]
    metrics = args[1:] or list(conds[0]["metrics"].keys())
    factors = [f["name"] for f in s["study"]["factors"]]
    learning = "in_band" in conds[0]
    head = factors + ["n"] + metrics + (["in band (err20 ≤ 0.05)"] if learning else [])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for c in conds:
        row = [c["params"][f] for f in factors] + [str(c["n"])]
        row += [cell(c["metrics"][m], median, digits) if m in c["metrics"] else "—" for m in metrics]
        if learning:
            row.append(f"{c['in_band']}/{c['n']}")
        print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
