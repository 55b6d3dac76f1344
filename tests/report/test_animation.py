"""odgpf-sumo animate: a GIF of a finished run, one frame per step (or per --fps), frames that move."""

from __future__ import annotations

import gzip
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from odgpf_sumo.report.trajectories import TRAJECTORY_COLUMNS, TRAJECTORY_FILE

ROOT = Path(__file__).resolve().parents[2]
NETWORK = ROOT / "networks" / "square_crossroad"

pytestmark = pytest.mark.sumo


def run_cli(*args, timeout=300):
    return subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


def write_trajectories(out: Path) -> pd.DataFrame:
    """trajectories.csv to its spec, where the run did not write one: the ego from timeseries.csv, the other
    vehicles from SUMO's fcd output (front bumper and navigation angle -> box centre, heading to the path)."""
    if (out / TRAJECTORY_FILE).is_file():
        return pd.read_csv(out / TRAJECTORY_FILE)
    ts = pd.read_csv(out / "timeseries.csv")
    rows = []
    for function, own in ts.groupby("function", sort=False):
        first, far = own.iloc[0], own.iloc[int(np.argmax(own["path_s_m"].to_numpy()))]
        path_heading = math.atan2(far["y_m"] - first["y_m"], far["x_m"] - first["x_m"]) - math.atan2(
            far["path_offset_m"] - first["path_offset_m"], far["path_s_m"] - first["path_s_m"])
        for r in own.itertuples():
            rows.append((function, r.t_s, "ego", "ego", r.x_m, r.y_m, r.heading_deg, r.speed_mps, 4.79, 2.16))
        with gzip.open(out / f"fcd-{function}.xml.gz") as f:
            root = ET.parse(f).getroot()
        t0 = min(float(s.get("time")) for s in root.iter("timestep") if any(
            v.get("id") == "ego" for v in s.iter("vehicle")))
        times = set(own["t_s"].round(9))
        for step in root.iter("timestep"):
            t = round(float(step.get("time")) - t0 - 0.05, 9)  # the ego's first recorded step: SUMO's second
            if t not in times:
                continue
            for v in step.iter("vehicle"):
                if v.get("id") == "ego":
                    continue
                yaw = math.radians(90.0 - float(v.get("angle")))
                x = float(v.get("x")) - 0.5 * 4.79 * math.cos(yaw)
                y = float(v.get("y")) - 0.5 * 4.79 * math.sin(yaw)
                rows.append((function, t, v.get("id"), "obstacle", x, y, math.degrees(yaw - path_heading),
                             float(v.get("speed")), 4.79, 2.16))
    frame = pd.DataFrame(rows, columns=list(TRAJECTORY_COLUMNS)).sort_values(["function", "t_s"], kind="stable")
    frame.to_csv(out / TRAJECTORY_FILE, index=False)
    return frame


@pytest.fixture(scope="module")
def short_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("short") / "run"
    done = run_cli(NETWORK, "--functions", "modified", "--goal-distance", "25", "--no-figures", "--fcd", "--out", out)
    assert done.returncode == 0, done.stderr
    write_trajectories(out)
    return out


def gif_frames(path: Path) -> list[np.ndarray]:
    from PIL import Image, ImageSequence

    with Image.open(path) as im:
        return [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(im)]


def test_animate_one_frame_per_step(short_run, tmp_path):
    out = tmp_path / "a.gif"
    done = run_cli("animate", short_run, "--out", out)
    assert done.returncode == 0, done.stderr
    steps = pd.read_csv(short_run / "timeseries.csv").shape[0]
    frames = gif_frames(out)
    assert len(frames) == steps
    assert frames[0].shape[0] >= 100 and frames[0].shape[1] >= 400
    assert not all(np.array_equal(frames[0], f) for f in frames[1:])
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).sum() > 0


def test_animate_fps_and_function(short_run, tmp_path):
    out = tmp_path / "b.gif"
    done = run_cli("animate", short_run, "--function", "modified", "--fps", "5", "--out", out)
    assert done.returncode == 0, done.stderr
    t_end = pd.read_csv(short_run / "timeseries.csv")["t_s"].max()
    frames = gif_frames(out)
    assert len(frames) == math.floor(t_end * 5 + 1e-9) + 1
    assert len({f.tobytes() for f in frames}) > 1


def test_animate_default_file_and_errors(short_run, tmp_path):
    done = run_cli("animate", short_run, "--fps", "4")
    assert done.returncode == 0, done.stderr
    assert (short_run / "animation.gif").is_file()
    for args in (["animate", tmp_path / "nothing"], ["animate", short_run, "--function", "linear"],
                 ["animate", short_run, "--out", tmp_path / "x.avi"], ["animate", short_run, "--fps", "0"]):
        bad = run_cli(*args)
        assert bad.returncode == 2, args
        assert bad.stderr.startswith("error: ") and len(bad.stderr.strip().splitlines()) == 1, bad.stderr


def test_animate_after_a_run(tmp_path):
    out = tmp_path / "run"
    done = run_cli(NETWORK, "--functions", "modified", "--goal-distance", "25", "--no-figures", "--fcd",
                   "--out", out, "--animate", tmp_path / "after.gif")
    if not (out / TRAJECTORY_FILE).is_file():  # the run writes trajectories.csv once the scenario issue lands
        assert done.returncode != 0 or "trajectories" in done.stderr
        pytest.skip("this version's runs write no trajectories.csv yet")
    assert done.returncode == 0, done.stderr
    assert len(gif_frames(tmp_path / "after.gif")) == pd.read_csv(out / "timeseries.csv").shape[0]


def test_animate_mp4(short_run, tmp_path):
    ffmpeg = pytest.importorskip("imageio_ffmpeg", reason="MP4 needs the [video] extra (imageio-ffmpeg)")
    out = tmp_path / "a.mp4"
    done = run_cli("animate", short_run, "--fps", "10", "--out", out)
    assert done.returncode == 0, done.stderr
    reader = ffmpeg.read_frames(str(out))
    meta = next(reader)
    t_end = pd.read_csv(short_run / "timeseries.csv")["t_s"].max()
    assert meta["fps"] == 10 and sum(1 for _ in reader) == math.floor(t_end * 10 + 1e-9) + 1


def test_animate_a_user_controllers_run(tmp_path):
    """docs/api.md's pure pursuit beside linear, --animate: the controller's row has the boxes, the lidar's
    returns and its own heading, and no field (it was not ODG-PF's: its inset says so)."""
    from odgpf_sumo.config import load_config
    from odgpf_sumo.report.animation import is_controller_run

    out = tmp_path / "run"
    env = {**__import__("os").environ, "PYTHONPATH": f"{ROOT}:{ROOT / 'tests' / 'fixtures'}"}
    done = subprocess.run([sys.executable, str(ROOT / "run_scenario.py"), str(NETWORK), "--functions", "linear",
                           "--controller", "pursuit_brake:PurePursuit", "--goal-distance", "25", "--no-figures",
                           "--out", str(out), "--animate", str(tmp_path / "c.gif")], cwd=ROOT, capture_output=True,
                          text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stderr
    config = load_config(out / "config.toml")
    assert is_controller_run("pursuit", config) and not is_controller_run("linear", config)
    frames = gif_frames(tmp_path / "c.gif")
    assert len(frames) == pd.read_csv(out / "timeseries.csv").groupby("function").size().max()
    lower = [f[f.shape[0] // 2:, : int(f.shape[1] * 0.78)] for f in (frames[0], frames[len(frames) // 2])]
    assert np.abs(lower[0].astype(int) - lower[1].astype(int)).sum() > 0  # the controller's ego moves
