"""Plugging in a learner of your own: a random search on the phases, a few lines of numpy,
drives the speed-control environment (hexafly.envs.SpeedControl) beside the Motor Map
(hexafly.MotorMap, learn's own rules) on the same seed; the speed of each trial against time.

    PYTHONPATH=build/python python3 examples/own_agent.py [OUT_DIR]

HEXAFLY_EXAMPLE_QUICK=1 shortens the episode to 60 s (what the test suite runs). The two
compared over seeds: scripts/compare_agents.py (docs/RESULTS.md, "Another learner")."""
import os
import sys

import numpy as np


class RandomSearch:
    """A (1+1) random search: try a random increment, its size scaled by the error (full at
    0.25 BL/s); keep it when the reward rose, else take it back with the next try."""

    def __init__(self, seed, sigma_deg=20.0, full_error_bl_s=0.25):
        self.rng = np.random.default_rng(seed)
        self.sigma, self.full = sigma_deg, full_error_bl_s
        self.best, self.tried = -np.inf, np.zeros(2)

    def act(self, observation, info):
        error = observation[2]
        if info.get("failed_trials"):  # the robot fell: the environment took the try back
            self.tried = np.zeros(2)
        if -error ** 2 > self.best or info.get("restarts"):
            self.best, back = -error ** 2, np.zeros(2)  # keep these phases
        else:
            back = -self.tried  # back to the best phases
        self.tried = self.rng.normal(0.0, self.sigma, 2) * min(1.0, abs(error) / self.full)
        return back + self.tried


def episode(env, agent, seed):
    """One episode of env driven by agent: the trials' times and speeds."""
    obs, info = env.reset(seed=seed)
    times, speeds = [info["t_s"]], [obs[0]]
    while True:
        obs, reward, terminated, truncated, info = env.step(agent.act(obs, info))
        if info["t_s"] is not None:
            times.append(info["t_s"])
            speeds.append(obs[0])
        if terminated or truncated:
            return np.array(times), np.array(speeds)


if __name__ == "__main__":
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import hexafly

    out = sys.argv[1] if len(sys.argv) > 1 else "results/example_own_agent"
    duration = 60 if os.environ.get("HEXAFLY_EXAMPLE_QUICK") else 1500
    os.makedirs(out, exist_ok=True)
    seed, params = 1, {"duration_s": duration}
    fig, ax = plt.subplots(figsize=(8, 4))
    for name, agent in (("Motor Map (hexafly)", hexafly.MotorMap(seed=seed, params=params)),
                        ("random search", RandomSearch(seed))):
        t, v = episode(hexafly.envs.SpeedControl(params=params), agent, seed)
        ax.plot(t, v, label=name)
        print(f"{name}: mean |error| over the last 20 trials {np.mean(np.abs(v[-20:] - 0.57)):.3f} BL/s")
    ax.axhline(0.57, color="k", linestyle="--", linewidth=1, label="reference 0.57 BL/s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (BL/s)")
    ax.set_title(f"Two learners on the speed-control task, seed {seed}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "own_agent.png"), dpi=120)
    print("figure:", os.path.join(out, "own_agent.png"))
