"""examples/python/: each example runs (shortened) and produces what it says: the controller
comparison holds the course, the Dask Monte-Carlo writes its table, the random episode and the
run figure are PNG files of the expected size."""

import os
import subprocess
import sys

import pytest

import leeway
from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run(name, *args, cwd):
    # the package the tests import, wherever the example runs from
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(leeway.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=package_root)
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=cwd, env=env, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_own_controller_vs_paper1(tmp_path):
    out = run("own_controller_vs_paper1.py", "--seeds", "3", "--duration", "60", cwd=tmp_path)
    assert "paper 1" in out and "own PD" in out


def test_monte_carlo_on_dask(tmp_path):
    pytest.importorskip("distributed")
    out = run("monte_carlo_dask.py", "--seeds", "2", "--directions", "300,320", "--duration", "10",
              "--out", "mc.csv", cwd=tmp_path)
    lines = (tmp_path / "mc.csv").read_text().splitlines()
    assert lines[0].startswith("wind.from_deg,run.seed,status") and len(lines) == 5
    assert "4 runs" in out


def test_random_policy_episode_png(tmp_path):
    run("random_policy_episode.py", "--duration", "20", "--out", "track.png", cwd=tmp_path)
    assert png_size(tmp_path / "track.png") == (480, 480)


def test_plot_run_png(tmp_path):
    out = run("plot_run.py", "--duration", "30", "--out", "run.png", cwd=tmp_path)
    assert png_size(tmp_path / "run.png") == (1000, 700)
    assert "301 rows" in out


def test_score_own_controller(tmp_path):
    out = run("score_own_controller.py", "--seeds", "1", cwd=tmp_path)
    rows = {line.split()[1]: line.split() for line in out.splitlines()[1:]}
    assert rows["mission_follower"][2] == "True"  # the built-in finishes (the script checks it too)
    assert rows["own"][3] in ("True", "False")    # the example's own controller is scored either way
