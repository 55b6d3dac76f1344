"""Watching a run: --traci gives libsumo's numbers, --gui runs sumo-gui under Xvfb and ends by itself, --fcd."""

from __future__ import annotations

import gzip
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from odgpf_sumo.sumo.simulation import EGO_COLOR

ROOT = Path(__file__).resolve().parents[2]
NETWORK = ROOT / "networks" / "square_crossroad"
SHORT = ["--functions", "linear,modified", "--no-figures"]

pytestmark = pytest.mark.sumo


def run_cli(*args, env=None, timeout=300):
    return subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout, env=env)


def assert_same_tables(a: Path, b: Path, tol: float = 1e-9) -> None:
    """summary.csv and timeseries.csv of two runs agree in every value (numbers to ``tol``)."""
    for name in ("summary.csv", "timeseries.csv"):
        x, y = pd.read_csv(a / name), pd.read_csv(b / name)
        assert list(x.columns) == list(y.columns) and x.shape == y.shape, name
        for col in x.columns:
            if pd.api.types.is_numeric_dtype(x[col]) and not pd.api.types.is_bool_dtype(x[col]):
                np.testing.assert_allclose(y[col].to_numpy(float), x[col].to_numpy(float), rtol=0, atol=tol,
                                           equal_nan=True, err_msg=f"{name}:{col}")
            else:
                assert x[col].tolist() == y[col].tolist(), f"{name}:{col}"


@pytest.fixture(scope="module")
def libsumo_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("libsumo") / "run"
    done = run_cli(NETWORK, *SHORT, "--out", out)
    assert done.returncode == 0, done.stderr
    return out


def test_traci_equals_libsumo_all_functions(tmp_path):
    """The paper run (all four functions) over TraCI: every value of both tables within 1e-9 of libsumo's."""
    lib, tra = tmp_path / "lib", tmp_path / "traci"
    a = run_cli(NETWORK, "--no-figures", "--out", lib)
    b = run_cli(NETWORK, "--no-figures", "--traci", "--out", tra)
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    assert "Retrying" not in b.stdout + b.stderr
    assert_same_tables(lib, tra)


@pytest.mark.slow
def test_traci_equals_libsumo_in_traffic(tmp_path):
    """In random traffic (a warm-up, a saved state, removals at the start) TraCI still gives libsumo's numbers."""
    args = ["--traffic", "60", "--seed", "3", "--warmup", "20", "--functions", "linear,modified", "--no-figures"]
    a = run_cli(NETWORK, *args, "--out", tmp_path / "lib")
    b = run_cli(NETWORK, *args, "--traci", "--out", tmp_path / "traci")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    assert_same_tables(tmp_path / "lib", tmp_path / "traci")


def test_fcd_per_function_gzipped(tmp_path):
    out = tmp_path / "run"
    done = run_cli(NETWORK, *SHORT, "--fcd", "--out", out)
    assert done.returncode == 0, done.stderr
    steps = pd.read_csv(out / "timeseries.csv").groupby("function").size()
    for function in ("linear", "modified"):
        path = out / f"fcd-{function}.xml.gz"
        with gzip.open(path) as f:  # SUMO gzipped it itself
            root = ET.parse(f).getroot()
        assert root.tag == "fcd-export"
        times = [float(t.get("time")) for t in root.iter("timestep")]
        assert times[0] == 0.0 and len(times) >= steps[function]
        ids = {v.get("id") for v in root.iter("vehicle")}
        assert ids == {"ego", "obstacle"}


def test_fcd_in_traffic_leaves_out_the_warm_up(tmp_path):
    out = tmp_path / "run"
    done = run_cli(NETWORK, "--traffic", "40", "--warmup", "30", "--functions", "linear", "--no-figures", "--fcd",
                   "--out", out)
    assert done.returncode == 0, done.stderr
    with gzip.open(out / "fcd-linear.xml.gz") as f:
        times = [float(t.get("time")) for t in ET.parse(f).getroot().iter("timestep")]
    assert times[0] >= 30.0  # the run starts where the warm-up's saved state ends
    assert len(times) >= len(pd.read_csv(out / "timeseries.csv"))


@pytest.mark.parametrize("flag", ["--fcd", "--traci", "--gui", "--animate"])
def test_batch_refuses_watching(tmp_path, flag):
    done = run_cli(NETWORK, "--traffic", "10", "--batch", "2", flag, "--out", tmp_path / "b")
    assert done.returncode == 2
    assert done.stderr.startswith("error: ") and len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "b").exists()


def test_gui_without_display_fails_before_writing(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = run_cli(NETWORK, *SHORT, "--gui", "--out", tmp_path / "g", env=env)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "display" in lines[0]
    assert not (tmp_path / "g").exists()


def test_gui_options_need_gui(tmp_path):
    done = run_cli(NETWORK, *SHORT, "--gui-screenshots", tmp_path / "s", "--out", tmp_path / "g")
    assert done.returncode == 2 and "needs --gui" in done.stderr


@pytest.fixture(scope="module")
def display():
    """An X display for sumo-gui: the session's, else an Xvfb of our own (skipped only where none is installed)."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb libgl1 libglx-mesa0; .ci/run does)")
    proc = subprocess.Popen([xvfb, "-displayfd", "1", "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    number = proc.stdout.readline().strip()
    if not number:
        proc.kill()
        pytest.skip("Xvfb did not start")
    yield f":{number}"
    proc.terminate()
    proc.wait(timeout=10)


@pytest.mark.slow
def test_gui_run_ends_by_itself_with_screenshots(tmp_path, display, libsumo_run):
    from PIL import Image

    shots, out = tmp_path / "shots", tmp_path / "gui"
    env = {**os.environ, "DISPLAY": display}
    start = time.monotonic()
    done = run_cli(NETWORK, *SHORT, "--gui", "--gui-delay", "0", "--gui-screenshots", shots,
                   "--gui-screenshot-every", "40", "--out", out, env=env, timeout=240)
    assert done.returncode == 0, done.stderr
    assert time.monotonic() - start < 240  # sumo-gui closed by itself
    assert "Retrying" not in done.stdout + done.stderr
    assert_same_tables(libsumo_run, out)
    steps = pd.read_csv(out / "timeseries.csv").groupby("function").size()
    for function in ("linear", "modified"):
        names = sorted(p.name for p in shots.glob(f"{function}-*.png"))
        expected = [f"{function}-{k:05d}.png" for k in range(0, steps[function], 40)]
        if (steps[function] - 1) % 40:
            expected.append(f"{function}-{steps[function] - 1:05d}.png")  # the last step too
        assert names == expected
        for name in names:
            image = np.asarray(Image.open(shots / name).convert("RGB")).astype(int)
            h, w, _ = image.shape
            assert w >= 800 and h >= 600
            centre = image[h // 2 - h // 8:h // 2 + h // 8, w // 2 - w // 8:w // 2 + w // 8]
            near_ego = np.abs(centre - np.array(EGO_COLOR[:3])).sum(axis=2) < 60
            assert near_ego.sum() > 50, f"{name}: the ego's colour is not near the centre"


class _Recorder:
    """Stands in for a TraCI connection's ``poi`` domain: records where each point of interest is."""

    def __init__(self):
        self.where = {}

    def add(self, poi_id, x, y, color, layer=0, width=1.0, height=1.0):
        assert poi_id not in self.where
        self.where[poi_id] = (x, y)

    def setPosition(self, poi_id, x, y):  # TraCI's name
        assert poi_id in self.where
        self.where[poi_id] = (x, y)


def test_the_gui_draws_each_steps_lidar_returns_and_parks_the_rest():
    from types import SimpleNamespace

    from odgpf_sumo.sumo.gui import RETURN_PARK_XY, RETURN_POI, GuiOptions, GuiView

    poi = _Recorder()
    conn = SimpleNamespace(poi=poi, polygon=SimpleNamespace(setShape=lambda *a: None))
    view = GuiView(conn, GuiOptions(), "ego")
    view._draw_returns([(1.0, 2.0), (3.0, 4.0), (5.0, 6.0)])
    assert poi.where == {f"{RETURN_POI}0": (1.0, 2.0), f"{RETURN_POI}1": (3.0, 4.0), f"{RETURN_POI}2": (5.0, 6.0)}
    view.show((0.0, 0.0), 0.0, [(7.0, 8.0)])  # fewer returns: the pool is kept, the unused points parked
    assert poi.where == {f"{RETURN_POI}0": (7.0, 8.0), f"{RETURN_POI}1": RETURN_PARK_XY,
                         f"{RETURN_POI}2": RETURN_PARK_XY}
    view.show((0.0, 0.0), 0.0, [(1.0, 1.0), (2.0, 2.0), (3.0, 3.0), (4.0, 4.0)])  # more: one point added
    assert len(poi.where) == 4 and poi.where[f"{RETURN_POI}3"] == (4.0, 4.0)
