"""The speed-control environment, its vector, and the Motor Map as its agent: the agent's loop
writes learn's trials and map as the program does, to the last printed digit and byte; the
Gymnasium contract (reset and step signatures, spaces, seeding, truncation, references,
clipping); the vector on two threads equal to single environments; the gymnasium integration
(with a stand-in module where the package is not installed)."""
import json
import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import hexafly
from hexafly.envs import SpeedControl, SpeedControlVector

PROGRAM = os.environ.get("HEXAFLY_PROGRAM") or str(
    pathlib.Path(hexafly.__file__).resolve().parents[2] / "app" / "hexafly")


def agent_loop(env, agent, seed):
    obs, info = env.reset(seed=seed)
    action = agent.act(obs, info)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(action)
        action = agent.act(obs, info)
        steps += 1
        if terminated or truncated:
            return steps


def learn_csv_lines(df):
    """The agent's trials as learn.csv prints its first 11 columns (9 significant digits)."""
    g = lambda v: "%.9g" % v  # noqa: E731  (C++'s ostream at precision 9)
    return [",".join([str(int(r.iteration)), g(r.t), g(r.speed_bl_s), g(r.v_ref), g(r.error), g(r.reward),
                      g(r.drf), str(int(r.winner)), g(r.dphi2), g(r.dphi3), str(int(r.improved))])
            for r in df.itertuples()]


@pytest.mark.parametrize("model,seed,max_step", [("hexafly", 3, 40.0), ("paper", 8, None)])
def test_the_motor_maps_loop_is_learn(tmp_path, model, seed, max_step):
    params = {"duration_s": 120}
    env = SpeedControl(model=model, params=params, max_step_deg=max_step)
    agent = hexafly.MotorMap(model=model, seed=seed, params=params)
    agent_loop(env, agent, seed)
    out = tmp_path / "cli"
    r = subprocess.run([PROGRAM, "--headless", "learn", "--model", model, "--seed", str(seed), "--duration", "120",
                        "--quiet", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    cli = [",".join(line.split(",")[:11]) for line in (out / "learn.csv").read_text().splitlines()[1:]]
    mine = learn_csv_lines(agent.iterations)
    assert len(cli) >= 20 and mine == cli
    agent.save(tmp_path / "agent_map.json")
    assert (tmp_path / "agent_map.json").read_bytes() == (out / "learn_map.json").read_bytes()


def test_the_environments_contract():
    env = SpeedControl(params={"duration_s": 15})
    assert env.action_space.shape == (2,) and float(env.action_space.high[0]) == 40.0
    assert env.observation_space.shape == (7,)
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0, 0.0])
    obs, info = env.reset(seed=3)
    assert obs.shape == (7,) and obs.dtype == np.float64 and env.observation_space.contains(obs)
    assert obs[1] == 0.57 and obs[2] == pytest.approx(obs[0] - obs[1])
    assert info["seed"] == 3 and info["t_s"] == pytest.approx(4.5, abs=0.011)
    first = obs.copy()
    obs, reward, terminated, truncated, info = env.step(np.array([10.0, -10.0]))
    assert isinstance(reward, float) and reward == pytest.approx(-obs[2] ** 2)
    assert (terminated, truncated) == (False, False)
    assert info["applied_deg"] == (10.0, -10.0) and not info["clipped"]
    assert info["phases_deg"] == pytest.approx(((270.0 + 10.0) % 360, (180.0 - 10.0) % 360))
    obs, _, _, _, info = env.step([100.0, 0.0])
    assert info["clipped"] and info["applied_deg"][0] == 40.0, "clipped to the paper's 40 deg"
    obs, _, _, truncated, _ = env.step([0.0, 0.0])
    assert truncated, "15 s: the first trial, two more, and the remainder"
    with pytest.raises(RuntimeError, match="over"):
        env.step([0.0, 0.0])
    again, info = env.reset(seed=3)
    assert np.array_equal(again, first), "the same seed, the same episode"
    nxt, info = env.reset()
    assert info["seed"] == 4 and not np.array_equal(nxt, first)
    for bad in ([1.0], [np.nan, 0.0], "x"):
        with pytest.raises(ValueError):
            env.step(bad)


def test_references_constant_paper_and_random():
    obs, _ = SpeedControl(params={"duration_s": 30}, reference=0.3).reset(seed=2)
    assert obs[1] == 0.3
    env = SpeedControl(params={"duration_s": 30}, reference="paper")
    obs, info = env.reset(seed=2)
    refs = [obs[1]]
    truncated = False
    while not truncated:
        obs, _, _, truncated, info = env.step([0.0, 0.0])
        if info["t_s"] is not None:
            refs.append(obs[1])
    assert refs[0] == 0.71 and 0.57 in refs and refs[-1] == 0.71, "Fig. 5.8's profile over the episode"
    env = SpeedControl(params={"duration_s": 10}, reference="random", reference_range=(0.4, 0.8))
    a = [env.reset(seed=s)[0][1] for s in (1, 2, 1)]
    assert 0.4 <= a[0] <= 0.8 and a[0] == a[2] and a[0] != a[1]
    with pytest.raises(ValueError, match="reference"):
        SpeedControl(reference="fast")


def test_the_vector_on_two_threads_is_the_single_environments():
    params = {"duration_s": 20}
    vec = SpeedControlVector(3, threads=2, params=params)
    assert vec.threads == 2 and len(vec._vec) == 3
    obs, infos = vec.reset(seed=7)
    actions = np.array([[10.0, 0.0], [-10.0, 5.0], [0.0, 0.0]])
    obs2, rewards, terminated, truncated, infos2 = vec.step(actions)
    for i in range(3):
        env = SpeedControl(params=params)
        o, info = env.reset(seed=7 + i)
        assert np.array_equal(o, obs[i])
        o, r, _, _, _ = env.step(actions[i])
        assert np.array_equal(o, obs2[i]) and r == rewards[i]
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((2, 2)))
    while not truncated.all():
        _, _, _, truncated, _ = vec.step(np.zeros((3, 2)))
    _, _, _, truncated, infos = vec.step(np.zeros((3, 2)))
    assert truncated.all() and all(i["events"] == [] for i in infos), "ended episodes wait for a reset"


def test_with_gymnasium_it_is_a_registered_gymnasium_env(tmp_path):
    # Debian 12 has no gymnasium: a stand-in module with its Env, spaces.Box and register.
    stub = tmp_path / "gymnasium"
    stub.mkdir()
    (stub / "__init__.py").write_text(textwrap.dedent("""
        registry = {}
        class Env:
            pass
        def register(id, entry_point):
            registry[id] = entry_point
    """))
    (stub / "spaces.py").write_text(textwrap.dedent("""
        class Box:
            def __init__(self, low, high, shape, dtype):
                self.low, self.high, self.shape, self.dtype = low, high, shape, dtype
    """))
    code = textwrap.dedent("""
        import json, gymnasium, hexafly
        env = hexafly.envs.SpeedControl(params={"duration_s": 10})
        print(json.dumps([isinstance(env, gymnasium.Env), type(env.action_space).__module__,
                          gymnasium.registry, hexafly.envs.GYMNASIUM]))
    """)
    path = os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=path))
    assert r.returncode == 0, r.stderr
    is_env, space_module, registry, found = json.loads(r.stdout)
    assert is_env and space_module == "gymnasium.spaces" and found
    assert registry == {"hexafly/SpeedControl-v0": "hexafly.envs:SpeedControl"}
