"""hexafly.Simulation: the robot stepped from Python."""
import json

from . import _hexafly


class Simulation:
    """The robot of an experiment (walk: an open floor; learn, track, generalize: the walled
    arena with the learning session, reflex and righting as a run has them), built from the
    registry values as that run builds it, so that the same seed gives the same trajectory.

        sim = hexafly.Simulation("walk", seed=1, params={"controller.gait": "G1"})
        sim.step(300)               # 300 physics steps (3 s at dt = 0.01 s), GIL released
        sim.state["joint_angle_deg"]

    state: a dict of the latest step; its arrays are read-only views of the simulation's own
    memory (no copies), so they change with the next step: .copy() one to keep it.

    step() releases the GIL, so simulations step in parallel on Python threads; one
    simulation is used by one thread at a time.
    """

    def __init__(self, experiment="learn", seed=1, params=None, model=None):
        from . import _values
        self._sim = _hexafly.Simulation(experiment, _values(params, model, seed))
        self.experiment = experiment

    def step(self, n=1):
        """n physics steps of dt; raises RuntimeError if the simulation blows up."""
        self._sim.step(int(n))
        return self

    def run_until(self, t_s):
        """Steps until the simulated time reaches t_s."""
        n = int(round((t_s - self._sim.time_s) / self._sim.dt_s))
        if n > 0:
            self._sim.step(n)
        return self

    @property
    def state(self):
        return self._sim.state

    @property
    def time_s(self):
        return self._sim.time_s

    @property
    def dt_s(self):
        return self._sim.dt_s

    @property
    def trajectory_hash(self):
        """The hash of every step's body pose and joint angles so far (a walk's summary.json
        `trajectory_hash` over the same steps)."""
        return self._sim.trajectory_hash

    @property
    def settings(self):
        return json.loads(self._sim.settings_json)

    def set_phases(self, phi2_deg, phi3_deg):
        """Imposes the phases (deg) of legs L2 and L3 behind L1 on the command network."""
        self._sim.set_phases(float(phi2_deg), float(phi3_deg))

    def set_period(self, seconds):
        """The stepping period (s), live (the learning windows follow it)."""
        self._sim.set_period(float(seconds))

    def set_reference(self, speeds_bl_s, starts_s=None):
        """The learning session's reference speed(s), BL/s: one value, or one per segment
        starting at starts_s (s)."""
        speeds = [float(speeds_bl_s)] if isinstance(speeds_bl_s, (int, float)) else [float(v) for v in speeds_bl_s]
        self._sim.set_reference(speeds, [float(s) for s in (starts_s or [])])

    def checkpoint(self):
        """The whole state as bytes; restore() goes back to it, bit for bit."""
        return self._sim.checkpoint()

    def restore(self, state):
        self._sim.restore(bytes(state))

    def record(self, path, rate_hz=25.0):
        """From now on, writes a recording (.hxrec) the workbench opens; close_recording()
        finishes it."""
        self._sim.record(str(path), float(rate_hz))

    def close_recording(self):
        self._sim.close_recording()
