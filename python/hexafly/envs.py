"""The paper's speed-control task as an environment with the Gymnasium API.

    env = hexafly.envs.SpeedControl(model="hexafly")
    agent = hexafly.MotorMap(model="hexafly", seed=3)
    obs, info = env.reset(seed=3)
    action = agent.act(obs, info)
    while True:
        obs, reward, terminated, truncated, info = env.step(action)
        action = agent.act(obs, info)
        if terminated or truncated:
            break

One step is one trial of `learn`'s protocol: the action (dphi2, dphi3 in deg) is added to the
phases (reflected into the phase box where the model sets one), the robot settles one stepping
cycle and is measured over the next two. The observation is [speed, reference, error (BL/s),
cos phi2, sin phi2, cos phi3, sin phi3]; the reward is -e^2 of the trial the action led to.
The avoidance reflex, righting a fallen robot and a fall failing the trial (where the model
says so) are `learn`'s: windows the reflex interrupts are measured again, a fall counts the
trial at 0 BL/s and undoes its increment, and info says what happened. An episode lasts the
learn experiment's duration_s (1500 s: a few hundred trials, fewer where the reflex
interrupts windows) and is then truncated.

Where the `gymnasium` package is installed, SpeedControl is a gymnasium.Env with
gymnasium.spaces.Box spaces, registered as "hexafly/SpeedControl-v0"; where it is not (Debian
12 has no package of it), the same class with hexafly.envs.Box, a small description of the
same spaces (low, high, shape, dtype, sample, contains).
"""
import json

import numpy as np

from . import _hexafly

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:
    _gym = None
    _spaces = None

__all__ = ["SpeedControl", "SpeedControlVector", "Box", "observation_of", "GYMNASIUM"]

GYMNASIUM = _gym is not None
OBSERVATION = ("speed_bl_s", "reference_bl_s", "error_bl_s", "cos_phi2", "sin_phi2", "cos_phi3", "sin_phi3")
#: The largest increment of one step by default, deg: the paper's exploration bound (Table 5.2).
MAX_STEP_DEG = 40.0


class Box:
    """A box of float64 values (gymnasium.spaces.Box's fields, without gymnasium)."""

    def __init__(self, low, high, shape=None):
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=np.float64), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=np.float64), shape).copy()
        self.shape = shape
        self.dtype = np.dtype(np.float64)

    def sample(self, rng=None):
        rng = rng if rng is not None else np.random.default_rng()
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return rng.uniform(lo, hi)

    def contains(self, x):
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, float64)"


def _box(low, high, shape):
    if _spaces is not None:  # pragma: no cover
        return _spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)
    return Box(low, high, shape)


def observation_of(trial):
    """The observation vector of a trial event (hexafly's EnvEvent)."""
    a2, a3 = np.radians(trial.phases_deg)
    return np.array([trial.speed_bl_s, trial.reference_bl_s, trial.error_bl_s,
                     np.cos(a2), np.sin(a2), np.cos(a3), np.sin(a3)])


def _events(step):
    return [{"kind": e.kind, "t_s": e.t_s, "speed_bl_s": e.speed_bl_s, "reference_bl_s": e.reference_bl_s,
             "reward": e.reward, "phases_deg": e.phases_deg, "increment_deg": e.increment_deg}
            for e in step.events]


def _info(step, clipped=False):
    kinds = [e.kind for e in step.events]
    trial = step.last_trial
    return {
        "step": step,  # (the C++ step: hexafly.MotorMap reads its events)
        "events": _events(step),
        "t_s": trial.t_s if trial is not None else None,
        "phases_deg": trial.phases_deg if trial is not None else None,
        "applied_deg": next((e.increment_deg for e in step.events if e.kind == "applied"), None),
        "clipped": bool(clipped),
        "failed_trials": kinds.count("failed_trial"),
        "stalls": kinds.count("stall"),
        "restarts": kinds.count("restart"),
        "falls": step.falls,
        "discarded_windows": step.discarded_windows,
        "avoidance_events": step.avoidance_events,
        "recoveries": step.recoveries,
    }


def _reward(step):
    """-e^2 of the first trial after the action (a failed one counts at 0 BL/s)."""
    for e in step.events:
        if e.kind in ("trial", "stall", "failed_trial"):
            return float(e.reward)
    return 0.0


def _values(model, params):
    from . import _values as values
    return values(params, model)


class _Reference:
    """An episode's reference: the spec's (None), a constant, "paper" (Fig. 5.8's profile,
    0.71, 0.57, 0.71 BL/s in equal segments), or "random" (a constant drawn per episode from
    `reference_range` with the episode's seed)."""

    def __init__(self, reference, reference_range, duration_s):
        if not (reference is None or reference in ("paper", "random") or isinstance(reference, (int, float))):
            raise ValueError(f"reference: None, a speed in BL/s, 'paper' or 'random', not {reference!r}")
        lo, hi = reference_range
        if not 0 < lo <= hi:
            raise ValueError(f"reference_range: 0 < low <= high (BL/s), not {reference_range!r}")
        self.reference, self.range, self.duration_s = reference, (float(lo), float(hi)), float(duration_s)

    def profile(self, seed):
        r = self.reference
        if r is None:
            return [], []
        if r == "paper":
            speeds = [0.71, 0.57, 0.71]
            return speeds, [k * self.duration_s / len(speeds) for k in range(len(speeds))]
        if r == "random":
            rng = np.random.default_rng([int(seed), 0x5EED])
            return [float(rng.uniform(*self.range))], [0.0]
        return [float(r)], [0.0]


_Base = _gym.Env if _gym is not None else object


class SpeedControl(_Base):
    """The speed-control task: a learn run's robot, arena, reflex and protocol (its model and
    registry params), the decisions left to the agent. reference: None (the params'
    reference.*), a speed in BL/s, "paper" or "random" (see the module's help). max_step_deg:
    each component of an action is clipped to +-this (deg; None: as given, learn's own
    behaviour, which never clips: the printed rule can propose up to 10 + 0.8 * 40 = 42 deg)."""

    metadata = {"render_modes": []}

    def __init__(self, model="hexafly", params=None, reference=None, reference_range=(0.4, 0.8),
                 max_step_deg=MAX_STEP_DEG):
        self._env = _hexafly.SpeedControlEnv(_values(model, params))
        self.settings = json.loads(self._env.settings_json)
        self._reference = _Reference(reference, reference_range, self._env.duration_s)
        self.max_step_deg = None if max_step_deg is None else float(max_step_deg)
        bound = self.max_step_deg if self.max_step_deg is not None else 180.0
        self.action_space = _box(-bound, bound, (2,))
        low = np.array([0.0, 0.0, -np.inf, -1, -1, -1, -1])
        high = np.array([np.inf, np.inf, np.inf, 1, 1, 1, 1])
        self.observation_space = _box(low, high, (7,))
        self._next_seed = 1
        self._obs = None

    def reset(self, seed=None, options=None):
        """A new episode from the seed (None: the last seed + 1, starting at 1): the robot
        built from it, walking to the end of its first trial. Deterministic."""
        if seed is None:
            seed = self._next_seed
        self._next_seed = int(seed) + 1
        speeds, starts = self._reference.profile(seed)
        step = self._env.reset(int(seed), speeds, starts)
        info = _info(step)
        info["seed"] = int(seed)
        self._obs = self._observe(step)
        return self._obs.copy(), info

    def step(self, action):
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action: two finite phase increments (dphi2, dphi3) in deg, not {action!r}")
        clipped = False
        if self.max_step_deg is not None:
            c = np.clip(a, -self.max_step_deg, self.max_step_deg)
            clipped, a = bool(np.any(c != a)), c
        step = self._env.step(float(a[0]), float(a[1]))
        obs = self._observe(step)
        return obs.copy(), _reward(step), bool(step.terminated), bool(step.truncated), _info(step, clipped)

    def _observe(self, step):
        trial = step.last_trial
        if trial is None:  # (the episode ended without a trial: the last observation stands)
            return self._obs if self._obs is not None else np.zeros(7)
        return observation_of(trial)

    @property
    def time_s(self):
        return self._env.time_s

    @property
    def phases_deg(self):
        return self._env.phases_deg

    def close(self):
        pass


class SpeedControlVector:
    """n environments stepped together on `threads` C++ threads (the GIL released): reset()
    gives obs of shape (n, 7), step(actions of shape (n, 2)) gives obs, rewards, terminated,
    truncated (arrays of n) and a list of n infos. An environment whose episode is over waits,
    truncated, until the next reset() (no auto-reset)."""

    def __init__(self, n, threads=2, model="hexafly", params=None, reference=None, reference_range=(0.4, 0.8),
                 max_step_deg=MAX_STEP_DEG):
        self._vec = _hexafly.SpeedControlVector(_values(model, params), int(n), int(threads))
        self.n = int(n)
        one = SpeedControl(model, params, reference, reference_range, max_step_deg)
        self._reference, self.max_step_deg = one._reference, one.max_step_deg
        self.action_space, self.observation_space = one.action_space, one.observation_space
        self._obs = np.zeros((self.n, 7))

    @property
    def threads(self):
        return self._vec.threads

    def reset(self, seed=None):
        """seed: one int (environment i gets seed + i; default 1) or n seeds."""
        if seed is None or np.isscalar(seed):
            seeds = [int(seed if seed is not None else 1) + i for i in range(self.n)]
        else:
            seeds = [int(s) for s in seed]
        if len(seeds) != self.n:
            raise ValueError(f"reset: {self.n} seeds, not {len(seeds)}")
        profiles = [self._reference.profile(s) for s in seeds]
        steps = self._vec.reset(seeds, [p[0] for p in profiles], [p[1] for p in profiles])
        infos = [_info(s) for s in steps]
        self._obs = np.stack([self._observe_one(i, s) for i, s in enumerate(steps)])
        return self._obs.copy(), infos

    def step(self, actions):
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.n, 2) or not np.all(np.isfinite(a)):
            raise ValueError(f"actions: shape ({self.n}, 2), finite, in deg")
        clipped = np.zeros(self.n, dtype=bool)
        if self.max_step_deg is not None:
            c = np.clip(a, -self.max_step_deg, self.max_step_deg)
            clipped, a = np.any(c != a, axis=1), c
        steps = self._vec.step(a)
        self._obs = np.stack([self._observe_one(i, s) for i, s in enumerate(steps)])
        rewards = np.array([_reward(s) for s in steps])
        return (self._obs.copy(), rewards, np.array([s.terminated for s in steps]),
                np.array([s.truncated for s in steps]), [_info(s, c) for s, c in zip(steps, clipped)])

    def _observe_one(self, i, step):
        trial = step.last_trial
        return observation_of(trial) if trial is not None else self._obs[i]


if _gym is not None:  # pragma: no cover
    try:
        _gym.register(id="hexafly/SpeedControl-v0", entry_point="hexafly.envs:SpeedControl")
    except Exception:  # (registered already, e.g. on a reload)
        pass
