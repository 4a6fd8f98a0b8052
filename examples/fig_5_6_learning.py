"""Fig. 5.6 from Python: the Motor Map learns 0.57 BL/s from the fastest point of the phase
space (135, 225 deg), as the figure starts at about 1 BL/s, under the paper's model and
hexafly's, same seed; the speed of each trial against time, with the reference.

    PYTHONPATH=build/python python3 examples/fig_5_6_learning.py [OUT_DIR]

HEXAFLY_EXAMPLE_QUICK=1 shortens the learning to 60 s (what the test suite runs)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hexafly  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "results/example_fig_5_6"
duration = 60 if os.environ.get("HEXAFLY_EXAMPLE_QUICK") else 1500
os.makedirs(out, exist_ok=True)

fig, ax = plt.subplots(figsize=(8, 4))
for model in ("paper", "hexafly"):
    r = hexafly.run("learn", seed=1, model=model, out=os.path.join(out, model), overwrite=True,
                    params={"controller.phases_deg": [135, 225], "reference.speeds_bl_s": [0.57],
                            "duration_s": duration})
    trials = r.tables["learn"]  # a row per trial: t (s), speed_bl_s, v_ref, error, ...
    ax.plot(trials["t"], trials["speed_bl_s"], label=f"--model {model}")
    print(f"{model}: mean |error| over the last 20 trials {r.summary['mean_abs_error_last_20']:.3f} BL/s")
ax.axhline(0.57, color="k", linestyle="--", linewidth=1, label="reference 0.57 BL/s")
ax.set_xlabel("time (s)")
ax.set_ylabel("speed (BL/s)")
ax.set_title("Fig. 5.6: learning 0.57 BL/s from the fastest point, seed 1")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "fig_5_6.png"), dpi=120)
print("figure:", os.path.join(out, "fig_5_6.png"))
