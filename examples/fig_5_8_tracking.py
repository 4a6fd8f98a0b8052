"""Fig. 5.8 from Python: a map learned once at 0.57 BL/s, frozen, follows 0.71 -> 0.57 ->
0.71 BL/s; the measured speed of each trial and the reference, over 5 seeds, with the runs in
band from the summaries.

    PYTHONPATH=build/python python3 examples/fig_5_8_tracking.py [OUT_DIR]

HEXAFLY_EXAMPLE_QUICK=1 runs 2 seeds with a 60 s learning and a 90 s track."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hexafly  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "results/example_fig_5_8"
quick = bool(os.environ.get("HEXAFLY_EXAMPLE_QUICK"))
params = {"learning.prelearn_duration_s": 60, "duration_s": 90} if quick else {}
seeds = range(1, 3) if quick else range(1, 6)

s = hexafly.study("track", seeds=seeds, params=params, out=os.path.join(out, "study"), overwrite=True)
fig, ax = plt.subplots(figsize=(8, 4))
for run in s.runs:
    trials = run.tables["track"]
    ax.plot(trials["t"], trials["speed_bl_s"], alpha=0.7, label=f"seed {run.summary['seed']}")
ax.step(trials["t"], trials["v_ref"], where="pre", color="k", linestyle="--", label="reference")
ax.set_xlabel("time (s)")
ax.set_ylabel("speed (BL/s)")
ax.set_title("Fig. 5.8: a frozen map tracks the reference")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "fig_5_8.png"), dpi=120)
t = s.table
print(f"in band: {int(t['in_band'].sum())} of {len(t)} runs")
print("figure:", os.path.join(out, "fig_5_8.png"))
