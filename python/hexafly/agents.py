"""hexafly.MotorMap: the Motor Map as an agent of hexafly.envs.SpeedControl.

The same map and rules as `learn` (lab/envs/motor_map_agent.h: the class the program's learner
decides with), fed the environment's events: driven by the loop in hexafly.envs' help with the
same model, params and seed as the environment's reset, it reproduces
`hexafly --headless learn --seed SEED` trial for trial and weight for weight (with the
environment's max_step_deg=None, or where no step of the map was clipped; hexafly's model's
steps never exceed 40 deg).
"""
import numpy as np

from . import _hexafly


class MotorMap:
    """The Motor Map of `model` (hexafly's or the paper's, or any registry params of the
    learning), its weights drawn from `seed` as a learn run with that seed draws them."""

    def __init__(self, model="hexafly", seed=1, params=None):
        from . import _values
        self._agent = _hexafly.MotorMapAgent(_values(params, model, seed))
        self.seed = int(seed)

    def act(self, observation, info):
        """Learns from the trials of the step that gave (observation, info) and returns the
        next action [dphi2, dphi3] in deg (zeros where the step ended without a trial)."""
        step = info.get("step") if isinstance(info, dict) else None
        if step is None:
            raise ValueError("MotorMap.act needs the info of hexafly.envs.SpeedControl's reset() or step()")
        a = self._agent.observe(step)
        return np.zeros(2) if a is None else np.array(a, dtype=np.float64)

    @property
    def iterations(self):
        """Every trial as learn.csv has its columns (a pandas DataFrame)."""
        import pandas as pd
        cols = self._agent.iterations
        df = pd.DataFrame(cols)
        for c in ("iteration", "winner", "improved"):
            df[c] = df[c].astype(int)
        return df

    @property
    def neurons(self):
        return self._agent.neurons

    def save(self, path):
        """Writes the map as learn writes learn_map.json (the workbench and --map-file read it)."""
        self._agent.save(str(path))
