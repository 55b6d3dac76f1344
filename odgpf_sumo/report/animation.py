"""An animation of a finished run: a top-down view per function and the field over the candidate headings.

``render(results_dir, out)`` reads the run's trajectories.csv, timeseries.csv and
config.toml and its network (lanes and junctions through ``sumo.network``'s road
model), and draws, step by step: the road, the ego, the obstacles and traffic as
their boxes, the ego's path so far, the lidar's returns, and an inset of the
total field with the chosen heading marked. The lidar's returns and the field are
recomputed by the core (``Perception``) from the stored poses, not stored.
Several functions are drawn side by side (one row each) in one frame.

The static parts are drawn once; each frame restores them and draws the moving
artists only (blitting). GIF through Pillow, MP4 through imageio-ffmpeg (the
``[video]`` extra).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from odgpf_sumo.config import Config, load_config
from odgpf_sumo.core.bicycle import BicycleState
from odgpf_sumo.core.controller import target_bearing_deg
from odgpf_sumo.core.encounters import Role
from odgpf_sumo.core.functions import BUILTIN_FUNCTIONS, resolve_functions
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.errors import UserError
from odgpf_sumo.report.figures import palette
from odgpf_sumo.report.trajectories import Track, frame_times, tracks
from odgpf_sumo.sumo.network import read_road_network
from odgpf_sumo.version import recorded_provenance, sha256_of

if TYPE_CHECKING:  # matplotlib's types, for the annotations only: matplotlib loads when drawing
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon
    from matplotlib.text import Text

VIEW_MARGIN_M = 8.0
ROW_HEIGHT_IN = 2.0
WIDTH_IN = 10.0
DPI = 80
ROLE_COLORS = {Role.EGO.value: "#2878dc", Role.OBSTACLE.value: "#a01818", Role.TRAFFIC.value: "#9a9a9a"}


@dataclass
class _Panel:
    """One function's row: its axes, moving artists and per-frame data."""

    track: Track
    road_ax: Axes
    field_ax: Axes
    artists: list[Artist]
    boxes: list[tuple[Polygon | None, str | None]]
    path_line: Line2D
    returns: Line2D
    heading: Line2D
    field_line: Line2D
    chosen: Line2D
    label: Text
    polygon_factory: Callable[[str], Polygon] | None = None


def _corners(x, y, yaw, length, width) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    local = np.array([(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)])
    return np.column_stack((x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1]))


def _lane_polygon(shape, width_m: float) -> np.ndarray:
    """A lane's outline: its centre line offset by half its width to both sides (per-vertex normals)."""
    pts = np.asarray(shape, dtype=float)
    d = np.gradient(pts, axis=0) if len(pts) > 2 else np.repeat(pts[1:] - pts[:1], len(pts), axis=0)
    n = np.column_stack((-d[:, 1], d[:, 0]))
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
    left, right = pts + 0.5 * width_m * n, pts - 0.5 * width_m * n
    return np.vstack((left, right[::-1]))


def _view(track: Track) -> tuple[float, float, float, float]:
    p = track.path
    corners = [p.point_at(s, e) for s in (-VIEW_MARGIN_M, p.length_m + VIEW_MARGIN_M)
               for e in (-VIEW_MARGIN_M, VIEW_MARGIN_M)]
    xs, ys = zip(*corners)
    return min(xs), max(xs), min(ys), max(ys)


def _equal_limits(fig, ax, bounds) -> None:
    """Limits that hold ``bounds`` at one scale on both axes, filling the axes' box (no aspect adjustment)."""
    box = ax.get_position()
    ratio = (box.height * fig.get_figheight()) / (box.width * fig.get_figwidth())
    x0, x1, y0, y1 = bounds
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    half_w = max(0.5 * (x1 - x0), 0.5 * (y1 - y0) / ratio)
    ax.set_xlim(cx - half_w, cx + half_w)
    ax.set_ylim(cy - half_w * ratio, cy + half_w * ratio)


def _draw_road(ax, road, bounds) -> None:
    from matplotlib.collections import PolyCollection  # noqa: PLC0415  (matplotlib: loaded when drawing)

    x0, x1, y0, y1 = bounds
    polys = []
    for lane in road.lanes:
        pts = np.asarray(lane.shape)
        if pts[:, 0].max() < x0 - 20 or pts[:, 0].min() > x1 + 20 or pts[:, 1].max() < y0 - 20 \
                or pts[:, 1].min() > y1 + 20:
            continue
        polys.append(_lane_polygon(lane.shape, lane.width_m))
        if not lane.internal:
            ax.plot(pts[:, 0], pts[:, 1], color="white", lw=0.4, ls=(0, (4, 6)), zorder=1)
    polys += [np.asarray(j) for j in road.junction_shapes if len(j) >= 3]
    ax.add_collection(PolyCollection(polys, facecolor="#3a3a3a", edgecolor="#3a3a3a", lw=0.5, zorder=0))


def _panels(fig, tracks_: list[Track], road, config: Config) -> list[_Panel]:
    from matplotlib.patches import Polygon  # noqa: PLC0415  (matplotlib: loaded when drawing)

    colors = palette(t.function for t in tracks_)
    grid = fig.add_gridspec(len(tracks_), 2, width_ratios=(4.2, 1.0), left=0.01, right=0.99,
                            bottom=0.12 / len(tracks_), top=0.99, wspace=0.05, hspace=0.3)
    panels = []
    for i, track in enumerate(tracks_):
        ax, fax = fig.add_subplot(grid[i, 0]), fig.add_subplot(grid[i, 1])
        bounds = _view(track)
        _draw_road(ax, road, bounds)
        p = track.path
        gx, gy = p.goal_xy
        ax.plot([p.x0_m, gx], [p.y0_m, gy], color="#f0d000", lw=0.6, ls="--", zorder=2)
        _equal_limits(fig, ax, bounds)
        ax.set_facecolor("#e8efe0")
        ax.set_xticks([])
        ax.set_yticks([])
        color = colors[track.function]
        path_line, = ax.plot([], [], color=color, lw=1.4, zorder=4, animated=True)
        returns, = ax.plot([], [], ".", color="#ffb000", ms=2.0, zorder=5, animated=True)
        heading, = ax.plot([], [], color="#ffe000", lw=1.2, zorder=6, animated=True)
        label = ax.text(0.01, 0.95, "", transform=ax.transAxes, va="top", ha="left", fontsize=8, color="black",
                        animated=True, bbox=dict(facecolor="white", alpha=0.8, lw=0, pad=1.5))
        limit = config.field.window_deg
        fax.set_xlim(-limit, limit)
        fax.set_ylim(-0.05, 1.1)
        fax.set_yticks([])
        fax.tick_params(labelsize=6, pad=1)
        fax.text(0.5, 0.98, "field (scaled) over heading [deg]", transform=fax.transAxes, ha="center", va="top",
                 fontsize=6)
        field_line, = fax.plot([], [], color="black", lw=1.0, animated=True)
        chosen = fax.axvline(0.0, color=color, lw=1.2, animated=True)
        panels.append(_Panel(track, ax, fax, [path_line, returns, heading, field_line, chosen, label], [],
                             path_line, returns, heading, field_line, chosen, label))
        panels[-1].polygon_factory = lambda role, ax=ax: ax.add_patch(Polygon(
            np.zeros((4, 2)), closed=True, facecolor=ROLE_COLORS[role], edgecolor="black", lw=0.4, zorder=3,
            animated=True))
    return panels


def is_controller_run(label: str, config: Config) -> bool:
    """Whether the run labelled ``label`` is a user controller's (``[run] controllers``), which has no field:
    not a built-in function's name, nor the label of an entry of ``[run] functions`` (its reference, or the
    ``name=`` before it), in a run that had controllers."""
    functions = {entry.partition("=")[0] if "=" in entry else entry for entry in config.run.functions}
    return bool(config.run.controllers) and label not in BUILTIN_FUNCTIONS and label not in functions


class _Sensing:
    """The core's perception for one function, re-run on a stored pose; for a user controller's run the lidar
    only (``field`` False: it saw the same lidar, but ODG-PF's field did not steer it)."""

    def __init__(self, function: str, config: Config, field: bool = True) -> None:
        # the lidar is the same for every function: a controller's run reuses linear's perception for it
        self.perception = Perception.of(resolve_functions(["linear" if not field else function])[0],
                                        CoreSections.of(config))
        self.config = config
        self.field = field

    def at(self, x, y, yaw, speed, others: Boxes, path):
        """(the field or None, the lidar's origin, its returns' x and y)."""
        field = None
        if self.field:
            state = BicycleState(x, y, yaw, speed)
            target = target_bearing_deg(state, path, self.config.controller.lookahead_m)
            _, _, field = self.perception.detailed(x, y, yaw, others, target)
        lidar = self.perception.lidar
        ranges = lidar.ranges(x, y, yaw, others)
        hit = ranges < lidar.range_m
        ox, oy = lidar.origin(x, y, yaw)
        angles = yaw + lidar.beams.angles_rad[hit]
        return field, (ox, oy), ox + ranges[hit] * np.cos(angles), oy + ranges[hit] * np.sin(angles)


def _update(panel: _Panel, sensing: _Sensing, i: int, history: list) -> None:
    rows = panel.track.rows[i]
    path = panel.track.path
    yaw = path.heading_rad + np.radians(rows["heading_deg"].to_numpy(float))
    x, y = rows["x_m"].to_numpy(float), rows["y_m"].to_numpy(float)
    length, width = rows["length_m"].to_numpy(float), rows["width_m"].to_numpy(float)
    roles = rows["role"].tolist()
    while len(panel.boxes) < len(roles):
        panel.boxes.append((None, None))
    for k, role in enumerate(roles):
        patch, patch_role = panel.boxes[k]
        if patch is None or patch_role != role:
            if patch is not None:
                patch.remove()
            assert panel.polygon_factory is not None  # set by _panels, with the panel
            patch = panel.polygon_factory(role)
            panel.boxes[k] = (patch, role)
        patch.set_xy(_corners(x[k], y[k], yaw[k], length[k], width[k]))
        patch.set_visible(True)
    for patch, _ in panel.boxes[len(roles):]:
        if patch is not None:
            patch.set_visible(False)
    ego = [k for k, r in enumerate(roles) if r == Role.EGO.value]
    if not ego:
        return
    e = ego[0]
    others = [k for k in range(len(roles)) if k != e]
    boxes = Boxes.of(x[others], y[others], yaw[others], length[others], width[others]) if others else Boxes.empty()
    field, origin, rx, ry = sensing.at(float(x[e]), float(y[e]), float(yaw[e]),
                                       float(rows["speed_mps"].iloc[e]), boxes, path)
    history.append((x[e], y[e]))
    hx, hy = zip(*history)
    panel.path_line.set_data(hx, hy)
    panel.returns.set_data(rx, ry)
    chosen_deg = field.chosen_deg if field is not None else 0.0  # a controller's run: its own heading
    h = float(yaw[e]) + math.radians(chosen_deg)
    panel.heading.set_data([origin[0], origin[0] + 8.0 * math.cos(h)], [origin[1], origin[1] + 8.0 * math.sin(h)])
    if field is not None:
        total = field.total
        lo, hi = float(np.min(total)), float(np.max(total))
        panel.field_line.set_data(field.theta_deg, (total - lo) / (hi - lo) if hi > lo else np.zeros_like(total))
        panel.chosen.set_xdata([field.chosen_deg, field.chosen_deg])
    t = panel.track.times_s[i]
    panel.label.set_text(f"{panel.track.function}  t = {t:5.2f} s  speed {rows['speed_mps'].iloc[e]:.1f} m/s")


def frames(results_dir: Path, function: str | None = None, fps: float | None = None, width_in: float = WIDTH_IN,
           dpi: int = DPI):
    """(frame times [s], a generator of RGB frames as uint8 arrays (h, w, 3))."""
    import matplotlib  # noqa: PLC0415  (matplotlib: loaded when drawing)

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt  # noqa: PLC0415  (after choosing the Agg backend)

    results_dir = Path(results_dir)
    if not (results_dir / "config.toml").is_file():
        raise UserError(f"{results_dir} holds no config.toml: not a run's results folder")
    config = load_config(results_dir / "config.toml")
    net_file = network_of(results_dir)
    road = read_road_network(net_file)
    found = tracks(results_dir, config.scenario.goal_distance_m, None if function is None else [function])
    times = frame_times(found, fps)
    fig = plt.figure(figsize=(width_in, ROW_HEIGHT_IN * len(found)), dpi=dpi)
    panels = _panels(fig, found, road, config)
    sensing = [_Sensing(p.track.function, config, not is_controller_run(p.track.function, config)) for p in panels]
    for p, sense in zip(panels, sensing):
        if not sense.field:  # no field to draw: say so in its inset, and draw no chosen heading there
            p.field_ax.texts[0].set_text("no field: a user controller")
            p.chosen.set_visible(False)
            p.field_ax.set_xticks([])

    def generate():
        try:
            fig.canvas.draw()
            background = fig.canvas.copy_from_bbox(fig.bbox)
            histories = [[] for _ in panels]
            shown = [-1] * len(panels)
            for t in times:
                fig.canvas.restore_region(background)
                for j, panel in enumerate(panels):
                    i = panel.track.index_at(t)
                    if i != shown[j]:
                        for k in range(shown[j] + 1, i):  # the ego's path through skipped steps
                            rows = panel.track.rows[k]
                            ego = rows[rows["role"] == Role.EGO.value]
                            if len(ego):
                                histories[j].append((float(ego["x_m"].iloc[0]), float(ego["y_m"].iloc[0])))
                        _update(panel, sensing[j], i, histories[j])
                        shown[j] = i
                    for artist in [*[b for b, _ in panel.boxes if b is not None], *panel.artists]:
                        artist.axes.draw_artist(artist)
                fig.canvas.blit(fig.bbox)
                yield np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()
        finally:
            plt.close(fig)

    return times, generate()


def network_of(results_dir: Path) -> Path:
    """The run's network: config.toml's ``[provenance] network``; in a folder written before ``[provenance]``
    existed, the path its header comment names (``# network: ...``). A warning where the file's SHA-256 is not
    the one recorded (the network changed since the run: the road drawn is not the run's)."""
    config_toml = results_dir / "config.toml"
    table = recorded_provenance(config_toml)
    if table.get("network"):
        path = Path(str(table["network"]))
    else:
        lines = config_toml.read_text().splitlines()
        named = next((Path(ln[len("# network: "):].strip()) for ln in lines if ln.startswith("# network: ")), None)
        if named is None:
            raise UserError(f"{config_toml} does not name its network ([provenance] network)")
        path = named
    if not path.is_file():
        raise UserError(f"the run's network {path} is not there any more")
    if table.get("network_sha256") and sha256_of(path) != table["network_sha256"]:
        print(f"warning: the run's network {path} has changed since the run (its SHA-256 is not the one "
              f"{config_toml} records): the road drawn is today's", file=sys.stderr)
    return path


def render(results_dir: Path, out: Path | None = None, function: str | None = None, fps: float | None = None,
           width_in: float = WIDTH_IN, dpi: int = DPI) -> Path:
    """Write the animation of the run in ``results_dir`` to ``out`` (.gif or .mp4; default animation.gif
    there, or animation-<function>.gif); returns the path. One frame per step, or ``fps`` per simulated second."""
    results_dir = Path(results_dir)
    if out is None:
        out = results_dir / ("animation.gif" if function is None else f"animation-{function}.gif")
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise UserError(f"{out}: the animation's file must end in .gif or .mp4")
    if suffix == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401, PLC0415  (the optional [video] extra: checked before drawing)
        except ImportError:
            raise UserError("MP4 needs imageio-ffmpeg: pip install 'odgpf-sumo[video]' (or write a .gif)") from None
    times, generated = frames(results_dir, function, fps, width_in, dpi)
    step = float(np.median(np.diff(times))) if len(times) > 1 else 0.05
    rate = fps if fps is not None else 1.0 / step
    out.parent.mkdir(parents=True, exist_ok=True)
    (_write_mp4 if suffix == ".mp4" else _write_gif)(out, generated, rate)
    return out


def _write_gif(out: Path, generated, fps: float) -> None:
    from PIL import Image  # noqa: PLC0415  (Pillow, matplotlib's dependency: loaded when writing a GIF)

    images, palette_image = [], None
    for rgb in generated:
        image = Image.fromarray(rgb)
        if palette_image is None:
            palette_image = image.quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
            images.append(palette_image)
        else:
            images.append(image.quantize(palette=palette_image, dither=Image.Dither.NONE))
    duration = max(20, int(round(1000.0 / fps / 10.0)) * 10)
    tmp = out.with_name(out.name + ".part")
    images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:], duration=duration, loop=0,
                   disposal=1)
    tmp.replace(out)


def _write_mp4(out: Path, generated, fps: float) -> None:
    import imageio_ffmpeg  # noqa: PLC0415  (the optional [video] extra)

    writer = None
    tmp = out.with_name(out.stem + ".part.mp4")
    try:
        for rgb in generated:
            h, w = rgb.shape[0] // 2 * 2, rgb.shape[1] // 2 * 2
            if writer is None:
                writer = imageio_ffmpeg.write_frames(str(tmp), (w, h), fps=fps, quality=7, macro_block_size=2)
                writer.send(None)
            writer.send(np.ascontiguousarray(rgb[:h, :w]).tobytes())
    finally:
        if writer is not None:
            writer.close()
    tmp.replace(out)


__all__ = ["frames", "render"]
