"""A recording read into numpy: a short learn run's recording, the body's path in the arena
and the phases over time, from the recording's channels.

    PYTHONPATH=build/python python3 examples/recording_in_numpy.py [OUT_DIR]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hexafly  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "results/example_recording"
r = hexafly.run("learn", seed=2, out=out, overwrite=True, params={"duration_s": 60})
rec = hexafly.read_recording(r.folder)  # the folder's learn.hxrec
x, y = rec.channels["x"], rec.channels["y"]  # mm
print(f"{len(rec)} frames over {rec.time_s[-1]:.1f} s; path length "
      f"{np.sum(np.hypot(np.diff(x), np.diff(y))):.1f} mm; {len(rec.iterations())} trials")
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
a.plot(x, y)
a.set_aspect("equal")
a.set_xlabel("x (mm)")
a.set_ylabel("y (mm)")
a.set_title("the body's path")
b.plot(rec.time_s, rec.channels["phi2"], label="phi2")
b.plot(rec.time_s, rec.channels["phi3"], label="phi3")
b.set_xlabel("time (s)")
b.set_ylabel("phase (deg)")
b.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "recording.png"), dpi=120)
print("figure:", os.path.join(out, "recording.png"))
