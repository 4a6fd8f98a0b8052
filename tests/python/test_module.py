"""The Python module: import, the registry, errors, runs equal to the program's, studies, and
the stepped simulation (golden hash, checkpoints, state views). Run by ctest (`python`), with
PYTHONPATH=BUILD/python and HEXAFLY_PROGRAM=BUILD/app/hexafly."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import hexafly

PROGRAM = os.environ.get("HEXAFLY_PROGRAM") or str(
    pathlib.Path(hexafly.__file__).resolve().parents[2] / "app" / "hexafly")


def cli(*args):
    r = subprocess.run([PROGRAM, "--headless", *args, "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


def test_the_registry_is_python_data():
    ps = {p["name"]: p for p in hexafly.parameters()}
    gate = ps["learning.gate"]
    assert gate["choices"] == ["paper", "strict"] and gate["option"] == "--gate"
    assert "learn" in gate["experiments"] and "walk" not in gate["experiments"]
    assert ps["controller.step_period_s"]["unit"] == "s"
    assert all(p["description"] for p in ps.values())
    assert {p["name"] for p in hexafly.parameters("walk")} < set(ps)
    d = hexafly.defaults("learn")
    assert d["learning.gate"] == "paper" and d["model"] == "hexafly"
    paper = hexafly.models()["paper"]["values"]
    assert paper["learning.phase_box"] == {"phi2": [180.0, 270.0], "phi3": [0.0, 180.0]}
    s = hexafly.settings("learn", params={"learning.gate": "strict"}, model="paper", seed=4)
    assert s["learning.gate"] == "strict", "given values lie over the model"
    assert hexafly.settings("learn", model="paper")["learning.gate"] == "paper"
    assert s["learning.steps"] == "paper" and s["seed"] == 4
    assert "landscape" in hexafly.experiments()


def test_bad_input_raises_python_errors_naming_the_field(tmp_path):
    with pytest.raises(ValueError, match="learning.gate"):
        hexafly.run("learn", params={"learning.gate": "loose"}, out=tmp_path / "a")
    with pytest.raises(ValueError, match="unknown experiment 'lern'"):
        hexafly.run("lern", out=tmp_path / "b")
    with pytest.raises(ValueError, match="controller.step_period_s"):
        hexafly.settings("walk", params={"controller.step_period_s": -1})
    with pytest.raises(ValueError, match="model"):
        hexafly.settings("learn", model="printed")
    with pytest.raises(OSError, match="nowhere.urdf"):
        hexafly.run("walk", params={"robot": str(tmp_path / "nowhere.urdf")}, out=tmp_path / "c")
    with pytest.raises(TypeError):
        hexafly.run("walk", params={"duration_s": object()}, out=tmp_path / "d")
    assert not any((tmp_path / n).exists() for n in "abcd"), "nothing half-written"


def strip(summary_file):
    d = json.loads(pathlib.Path(summary_file).read_text())
    d.pop("timing", None)
    return d


def test_a_run_from_python_writes_the_programs_files(tmp_path):
    seen = []
    r = hexafly.run("learn", seed=2, out=tmp_path / "py", params={"duration_s": 20, "arena.size_mm": 200},
                    progress=lambda label, f, v, unit: seen.append((label, f, unit)))
    cli("learn", "--duration", "20", "--seed", "2", "--arena", "200", "--out", str(tmp_path / "cli"))
    assert r.status == "ok" and r.summary["iterations"] == 4
    assert seen and seen[-1][1] == 1.0 and seen[0][2] == "s"
    py_files = {p.name for p in (tmp_path / "py").iterdir()}
    cli_files = {p.name for p in (tmp_path / "cli").iterdir() if p.suffix != ".png"}
    assert py_files == cli_files, "the same files, the figures aside"
    for name in py_files - {"summary.json", ".hexafly.lock"}:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert strip(tmp_path / "py" / "summary.json") == strip(tmp_path / "cli" / "summary.json")
    learn = r.tables["learn"]
    assert len(learn) == 4 and learn.attrs["units"]["speed_bl_s"] == "BL/s"
    with pytest.raises(FileExistsError, match="holds the results"):
        hexafly.run("learn", seed=2, out=tmp_path / "py", params={"duration_s": 20})
    again = hexafly.run("walk", out=tmp_path / "py", params={"duration_s": 1}, overwrite=True)
    assert "walk" in again.tables and "learn" not in again.tables


def test_a_study_varies_its_parameters_over_seeds(tmp_path):
    s = hexafly.study("walk", seeds=range(1, 3), vary={"controller.gait": ["G1", "G3"]},
                      params={"duration_s": 3}, out=tmp_path / "s", threads=2)
    t = s.table
    assert len(t) == 4 and set(t["controller.gait"]) == {"G1", "G3"} and set(t["seed"]) == {1, 2}
    assert len(s.runs) == 4 and all(r.summary["status"] == "ok" for r in s.runs)
    with pytest.raises(ValueError, match="controller.gait"):
        hexafly.study("walk", seeds=[1], vary={"controller.gait": ["G9"]}, out=tmp_path / "t")
    # Resuming a finished study runs nothing again and gives the same table.
    before = (tmp_path / "s" / "study.csv").read_bytes()
    again = hexafly.resume(tmp_path / "s")
    assert isinstance(again, hexafly.StudyResult) and (tmp_path / "s" / "study.csv").read_bytes() == before
    with pytest.raises(FileNotFoundError, match="nothing to resume"):
        hexafly.resume(tmp_path / "nowhere")
    assert not (tmp_path / "nowhere").exists()


# The golden walks of tests/physics/tst_determinism.cpp, stepped from Python.
@pytest.mark.parametrize("gait,golden", [("G1", "d3a99da0b77a1eea"), ("G3", "37dec84c0c3d3a17")])
def test_the_stepped_walk_has_the_golden_trajectory_hash(gait, golden):
    sim = hexafly.Simulation("walk", seed=1, params={"controller.gait": gait})
    sim.step(300)
    assert sim.time_s == pytest.approx(3.0) and sim.trajectory_hash == golden


def test_a_checkpoint_restores_the_run_bit_for_bit():
    sim = hexafly.Simulation("learn", seed=5)
    sim.step(500)
    saved = sim.checkpoint()
    sim.step(700)
    after, pose = sim.trajectory_hash, sim.state["body_position_mm"].copy()
    sim.restore(saved)
    assert sim.time_s == pytest.approx(5.0)
    sim.step(700)
    assert sim.trajectory_hash == after
    assert np.array_equal(sim.state["body_position_mm"], pose)
    with pytest.raises(ValueError, match="checkpoint"):
        sim.restore(saved[:100])


def test_the_state_is_numpy_views_of_the_simulation():
    sim = hexafly.Simulation("learn", seed=1)
    sim.step(1)
    s = sim.state
    assert s["joint_angle_deg"].shape == (18,) and s["foot_force_nN"].shape == (6, 3)
    assert s["command_cells"].shape == (9, 2) and s["foot_contact"].dtype == bool
    assert not s["joint_angle_deg"].flags.writeable
    before = s["joint_angle_deg"].copy()
    sim.step(50)
    assert not np.array_equal(s["joint_angle_deg"], before), "a view shows the latest step"
    r = s["body_rotation"]
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-9)
    sim.set_reference(0.5)
    sim.run_until(6.0)
    assert sim.state["reference_bl_s"] == 0.5 and sim.state["iterations"] >= 1
    with pytest.raises(ValueError, match="reference.speeds_bl_s"):
        sim.set_reference(-1)
    walk = hexafly.Simulation("walk", seed=1)
    with pytest.raises(RuntimeError, match="no learning session"):
        walk.set_reference(0.5)


def test_a_recording_reads_into_numpy(tmp_path):
    r = hexafly.run("learn", seed=1, out=tmp_path / "l", params={"duration_s": 10})
    rec = hexafly.read_recording(r.folder)
    assert rec.header["experiment"] == "learn" and rec.header["seed"] == 1
    assert np.allclose(np.diff(rec.time_s), 0.04) and rec.time_s[-1] == pytest.approx(10.0)
    assert rec.channels["phi2"].dtype == np.float32 and "L1.foot_x" in rec.channels
    assert len(rec.iterations()) == r.summary["iterations"] and rec.truncated == ""
    frames = rec.frames()
    assert frames.index.name == "time_s" and len(frames) == len(rec)
    # A recording made while stepping from Python opens the same way.
    sim = hexafly.Simulation("learn", seed=1)
    sim.record(tmp_path / "py.hxrec", rate_hz=10)
    sim.step(500)
    sim.close_recording()
    mine = hexafly.read_recording(tmp_path / "py.hxrec")
    assert np.allclose(np.diff(mine.time_s), 0.1) and mine.time_s[-1] == pytest.approx(5.0)
    assert mine.header["settings"]["seed"] == 1
    with pytest.raises(OSError, match="nowhere"):
        hexafly.read_recording(tmp_path / "nowhere.hxrec")


def test_simulations_step_in_python_threads_as_in_one():
    import threading

    def walk():
        sim = hexafly.Simulation("walk", seed=1, params={"controller.gait": "G1"})
        sim.step(100)
        return sim

    sims = [walk() for _ in range(2)]
    threads = [threading.Thread(target=s.step, args=(200,)) for s in sims]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [s.trajectory_hash for s in sims] == ["d3a99da0b77a1eea"] * 2, "stepped on two threads at once"


def test_every_parameter_type_goes_in_as_python_values(tmp_path):
    robot = hexafly.defaults("learn")["robot"]
    given = {"learning.gate": "paper",                      # choice
             "learning.confirm_windows": 3,                 # integer
             "controller.step_period_s": 1.25,              # real
             "robot": robot,                                # text (a file)
             "arena.walls": False,                          # bool
             "arena.obstacles": [{"x_mm": 5, "y_mm": 5, "size_x_mm": 2, "size_y_mm": 2}],  # json
             "controller.phases_deg": np.array([200.0, 100.0]),   # reals, from numpy
             "reference.speeds_bl_s": (0.5, 0.6)}           # reals, from a tuple
    s = hexafly.settings("learn", params=given, seed=np.int64(7))
    assert s["learning.gate"] == "paper" and s["learning.confirm_windows"] == 3
    assert s["controller.step_period_s"] == 1.25 and s["robot"] == robot and s["arena.walls"] is False
    assert s["arena.obstacles"][0]["size_x_mm"] == 2 and s["controller.phases_deg"] == [200.0, 100.0]
    assert s["reference.speeds_bl_s"] == [0.5, 0.6] and s["seed"] == 7
    for bad, field in [({"learning.confirm_windows": 2.5}, "learning.confirm_windows"),
                       ({"arena.walls": "maybe"}, "arena.walls"),
                       ({"controller.phases_deg": [1.0]}, "controller.phases_deg"),
                       ({"arena.obstacles": [{"x_mm": 1}]}, "arena.obstacles"),
                       ({"no.such": 1}, "no.such")]:
        with pytest.raises(ValueError, match=field.replace(".", r"\.")):
            hexafly.settings("learn", params=bad)
