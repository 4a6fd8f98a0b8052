"""The README's results table: each experiment of the paper, what the paper shows, and the runs
in band under each model (docs/results/models/, a paper report's full version), rendered between
the README's markers
<!-- results:begin --> and <!-- results:end -->."""
import csv
import os

from results_baseline import in_band_cell, read_baseline
from results_models import EXPERIMENTS, SEEDS, read
from results_tables import table

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def cell(runs, rule):
    if not runs:
        return "—"
    rs = [runs[s] for s in sorted(runs)]
    return in_band_cell(rs, [rule(r) for r in rs])


def former_default(root):
    """{study file: the former default's values its hexafly runs were measured under}, from
    docs/results/models/provenance.csv (scripts/collect_report.py clears it)."""
    path = os.path.join(root, "docs", "results", "models", "provenance.csv")
    if not os.path.exists(path):
        return {}
    return {r["file"]: r["hexafly_former_default"] for r in csv.DictReader(open(path)) if r["hexafly_former_default"]}


def render_summary(root):
    body = []
    for exp in EXPERIMENTS:
        by = read(exp, root) or {}
        body.append([exp["name"], exp["paper"], cell(by.get("paper"), exp["pass"]),
                     cell(by.get("hexafly"), exp["pass"]), cell(read_baseline(exp, root), exp["pass"])])
    lines = [BEGIN, "", "Runs in band over seeds " + SEEDS + " (95% Clopper-Pearson interval), each experiment under",
             "the paper's model as printed, hexafly's, and the gait line, a controller that needs no learning;",
             "docs/RESULTS.md has the speeds, times, paired tests and the ladder between the models.", ""]
    lines += table(["experiment", "the paper", "`paper`", "`hexafly`", "`gait_line`"], body) + [""]
    if former_default(root):
        lines += ["`hexafly`'s runs here were measured under its former default (docs/RESULTS.md names the",
                  "departures that have since left it and the command that measures them again).", ""]
    return lines + [END]


def splice(readme_text, root):
    """readme_text with the block between the markers rendered again (unchanged without markers)."""
    a, b = readme_text.find(BEGIN), readme_text.find(END)
    if a < 0 or b < a:
        return readme_text
    return readme_text[:a] + "\n".join(render_summary(root)) + readme_text[b + len(END):]
