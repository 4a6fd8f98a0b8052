"""A study read into pandas: G1 and G3 walked over 5 seeds, study.csv grouped by gait, and a
box plot of the speeds.

    PYTHONPATH=build/python python3 examples/study_in_pandas.py [OUT_DIR]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hexafly  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "results/example_study"
s = hexafly.study("walk", seeds=range(1, 6), vary={"controller.gait": ["G1", "G3"]},
                  params={"duration_s": 10}, out=out, overwrite=True)
t = s.table  # a row per run: the factors, the seed, the status and every metric
speed = [c for c in t.columns if c.startswith("speed") and c.endswith("_bl_s")][0]
print(t.groupby("controller.gait")[speed].describe()[["count", "mean", "std", "min", "max"]])
print("unit of", speed, "is", t.attrs["units"][speed])
fig, ax = plt.subplots(figsize=(5, 4))
t.boxplot(column=speed, by="controller.gait", ax=ax)
ax.set_ylabel(f"{speed} ({t.attrs['units'][speed]})")
fig.suptitle("")
fig.tight_layout()
fig.savefig(os.path.join(out, "speeds.png"), dpi=120)
print("figure:", os.path.join(out, "speeds.png"))
