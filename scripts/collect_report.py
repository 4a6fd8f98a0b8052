#!/usr/bin/env python3
"""Copies what a paper report measured into docs/results/models/, the data docs/RESULTS.md is
rendered from (scripts/render_results.py), so the results docs come from one command:

    hexafly --headless paper --seeds 301-320 --ladder --out REPORT      (the full version)
    python3 scripts/collect_report.py REPORT
    python3 scripts/render_results.py

Each experiment's study.csv (every model's runs on the same seeds) -> models/<experiment>.csv,
experiments.csv (what each study measures), and with --ladder each ladder's ladder.csv,
study.csv and per-run measures (scripts/collect_ladder_trials.py) -> models/ladder_*.csv."""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "docs", "results", "models")
STUDIES = ["learn_g1", "learn_g2", "learn_fast", "track", "generalize", "fig510"]
LADDERS = {"learn": "learn.csv", "track": "track.csv"}


def main(report):
    if not os.path.exists(os.path.join(report, "report.json")):
        sys.exit(f"{report}: not a paper report (no report.json)")
    missing = [s for s in STUDIES if not os.path.exists(os.path.join(report, f"study_{s}", "study.csv"))]
    if missing:
        sys.exit(f"{report}: unfinished (no study.csv for {', '.join(missing)}; hexafly --headless --resume {report})")
    os.makedirs(OUT, exist_ok=True)
    for s in STUDIES:
        shutil.copyfile(os.path.join(report, f"study_{s}", "study.csv"), os.path.join(OUT, f"{s}.csv"))
    shutil.copyfile(os.path.join(report, "experiments.csv"), os.path.join(OUT, "experiments.csv"))
    with open(os.path.join(OUT, "provenance.csv"), "w") as f:  # every model's runs: the current defaults
        f.write("file,hexafly_former_default\n")
    for kind, iterations in LADDERS.items():
        d = os.path.join(report, f"study_ladder_{kind}")
        if not os.path.exists(os.path.join(d, "ladder.csv")):
            continue
        shutil.copyfile(os.path.join(d, "ladder.csv"), os.path.join(OUT, f"ladder_{kind}.csv"))
        shutil.copyfile(os.path.join(d, "study.csv"), os.path.join(OUT, f"ladder_{kind}_study.csv"))
        subprocess.run([sys.executable, os.path.join(HERE, "collect_ladder_trials.py"), d,
                        os.path.join(OUT, f"ladder_{kind}_trials.csv"), iterations], check=True)
    print(f"collected {report} into {os.path.normpath(OUT)}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
