"""The examples (examples/*.py) run as scripts, shortened (HEXAFLY_EXAMPLE_QUICK=1), each
into its own folder, and draw their figure."""
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("script", sorted(p.name for p in EXAMPLES.glob("*.py")))
def test_an_example_runs_and_draws_its_figure(script, tmp_path):
    env = dict(os.environ, HEXAFLY_EXAMPLE_QUICK="1", MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(EXAMPLES / script), str(tmp_path / "out")], env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    figures = [line.split(":", 1)[1].strip() for line in r.stdout.splitlines() if line.startswith("figure:")]
    assert figures and all(os.path.getsize(f) > 10000 for f in figures), r.stdout
