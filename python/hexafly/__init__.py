"""hexafly from Python: the same engine and lab as the program, without its GUI.

    import hexafly
    r = hexafly.run("learn", seed=3, out="results/learn3", params={"reference.speeds_bl_s": [0.5]})
    r.summary["mean_abs_error_last_20"]; r.tables["learn"]  # pandas DataFrames of its CSVs
    s = hexafly.study("learn", seeds=range(1, 11), vary={"learning.gate": ["strict", "paper"]})
    sim = hexafly.Simulation("walk", seed=1, params={"controller.gait": "G1"})
    sim.step(300); sim.state["body_position_mm"]
    env = hexafly.envs.SpeedControl(model="paper")  # the speed-control task, one trial a step
    agent = hexafly.MotorMap(model="paper", seed=3)  # learn's Motor Map as its agent

Parameters are the registry's, by dotted name (hexafly.parameters() lists them with their
units, ranges and descriptions; `hexafly --help` prints the same). A model (hexafly.models())
lies under them: model < params. A run writes the files `hexafly --headless` writes, figures
aside (they are drawn by the program's Qt plots). Bad values raise ValueError with the
registry's message; files that cannot be read or written raise OSError.
"""
import json as _json
import os as _os


def _resources():
    """The resource folder: $HEXAFLY_RESOURCES, else the package's own (installed), else the
    build tree's (BUILD/share/hexafly/resources, the package being BUILD/python/hexafly)."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    for d in (_os.path.join(here, "resources"),
              _os.path.join(here, "..", "..", "share", "hexafly", "resources")):
        if _os.path.isdir(_os.path.join(d, "robots")):
            return _os.path.realpath(d)
    return None


if not _os.environ.get("HEXAFLY_RESOURCES"):
    _found = _resources()
    if _found:
        _os.environ["HEXAFLY_RESOURCES"] = _found

from . import _hexafly  # noqa: E402
from .recording import Recording, read_recording  # noqa: E402
from .results import Result, StudyResult  # noqa: E402
from .simulation import Simulation  # noqa: E402
from .agents import MotorMap  # noqa: E402
from . import envs  # noqa: E402

__all__ = ["run", "study", "resume", "Simulation", "MotorMap", "envs", "Result", "StudyResult", "Recording", "read_recording",
           "parameters", "models", "defaults", "settings", "experiments"]


def _values(params, model=None, seed=None, **more):
    """The registry values of a call as JSON text: params, then a model and a seed."""
    values = dict(params or {})
    for k, v in more.items():
        if v is not None:
            values[k] = v
    if model is not None:
        values["model"] = model
    if seed is not None:
        values["seed"] = int(seed)
    return _json.dumps(values, default=_jsonable)


def _jsonable(v):
    """numpy scalars and arrays, ranges and tuples as JSON values."""
    if hasattr(v, "tolist"):
        return v.tolist()
    if isinstance(v, (range, tuple, set)):
        return list(v)
    raise TypeError(f"{type(v).__name__} is not a parameter value")


def _progress(callback):
    if callback is None:
        return None
    if not callable(callback):
        raise TypeError("progress must be callable as progress(label, fraction, value, unit)")
    return callback


def run(experiment, seed=None, out=None, params=None, model=None, overwrite=False, threads=1, progress=None):
    """Runs one experiment (cpg, gaits, walk, learn, track, generalize, landscape) as
    `hexafly --headless EXPERIMENT` does, into `out` (default results/EXPERIMENT-TIME), and
    returns its Result. A folder holding another run's results is refused (FileExistsError)
    unless overwrite=True. progress(label, fraction, value, unit) is called as it goes."""
    r = _hexafly.run(experiment, _values(params, model, seed), str(out or ""), bool(overwrite), int(threads),
                     _progress(progress))
    return Result(r["folder"], r["status"], r["message"])


def resume(folder, threads=1, progress=None):
    """Continues a killed run or study in its folder, as `hexafly --headless --resume`."""
    r = _hexafly.resume(str(folder), int(threads), _progress(progress))
    if _os.path.exists(_os.path.join(r["folder"], "study.csv")):
        return StudyResult(r["folder"])
    return Result(r["folder"], r["status"], r["message"])


def study(experiment, seeds, params=None, vary=None, model=None, out=None, overwrite=False, threads=None,
          progress=None):
    """Runs `experiment` for every seed and every combination of the values in
    vary = {dotted name: [values]}, as `hexafly --headless study`; returns a StudyResult
    (.table: study.csv as a DataFrame). threads: default every core."""
    factors = [(name, [_json.dumps(v, default=_jsonable) for v in vals]) for name, vals in (vary or {}).items()]
    seeds = [int(s) for s in seeds]
    r = _hexafly.study(experiment, _values(params, model), seeds, factors, str(out or ""), bool(overwrite),
                       int(threads or _os.cpu_count() or 1), _progress(progress))
    return StudyResult(r["folder"])


def parameters(experiment=None):
    """The registry: a list of dicts (name, option, unit, type, range, choices, description,
    experiments), every parameter or those of one experiment."""
    ps = _hexafly.parameters()
    return [p for p in ps if experiment is None or experiment in p["experiments"]]


def models():
    """{name: {"description": ..., "values": {dotted name: value}}} of the named models."""
    return {m["name"]: {"description": m["description"],
                        "values": {k: _json.loads(v) for k, v in m["values"].items()}} for m in _hexafly.models()}


def defaults(experiment):
    """{dotted name: value}: an experiment's default settings."""
    return _json.loads(_hexafly.defaults(experiment))


def settings(experiment, params=None, model=None, seed=None):
    """{dotted name: value}: the settings a run with these values would have (checked)."""
    return _json.loads(_hexafly.settings(experiment, _values(params, model, seed)))


def experiments():
    return list(_hexafly.experiments())
