"""A recording (docs/FORMATS.md "Recordings") read into numpy: every channel an array over
the frames, with the header and the events."""
import json

from . import _hexafly


class Recording:
    """read_recording(path): path is a .hxrec file, the part file a killed run left, or a
    result folder holding one.

    .header     the header (experiment, seed, settings, robot, arena, dt_s, ...), a dict
    .channels   {name: float32 array over the frames}, as the file stores them
    .time_s     each frame's time (s), from its step count and the header's dt_s
    .events     [{"t": ..., "kind": ..., ...}]: falls, reflex turns, iterations with the map's
                weights, reference segments, recoveries
    .truncated  why the file ended early (a killed run), or ""
    .frames()   the channels as a pandas DataFrame, a row per frame
    """

    def __init__(self, path):
        d = _hexafly.read_recording(str(path))
        self.file = d["file"]
        self.header = json.loads(d["header"])
        self.channels = d["channels"]
        self.events = [json.loads(e) for e in d["events"]]
        self.truncated = d["truncated"]
        import numpy as np
        if "step_hi" in self.channels:
            steps = self.channels["step_hi"].astype(np.int64) * 65536 + self.channels["step_lo"].astype(np.int64)
            self.time_s = steps * float(self.header.get("dt_s", 0.0))
        else:
            self.time_s = np.zeros(0)

    def __len__(self):
        return len(next(iter(self.channels.values()))) if self.channels else 0

    def frames(self):
        """The channels as a DataFrame indexed by time_s."""
        import pandas as pd
        return pd.DataFrame(self.channels, index=pd.Index(self.time_s, name="time_s"))

    def iterations(self):
        """The learning iterations' events, in order."""
        return [e for e in self.events if e.get("kind") == "iteration"]

    def __repr__(self):
        return f"hexafly.Recording({self.file!r}, {len(self)} frames)"


def read_recording(path):
    return Recording(path)
