"""sumo-gui's view of a run: its command line, the ego tracked, the chosen heading and the lidar's returns
drawn, screenshots.

The episode does not know about the GUI: a ``Simulation`` started with the GUI
backend hands out a ``GuiView`` as ``sim.view`` (None otherwise), and the
episode calls its ``begin`` once per run, ``show`` once per step and ``end``
once at the end. With libsumo or headless TraCI nothing of this runs.

The ego and the obstacle have their roles' colours through their vehicle types
(``simulation.EGO_COLOR``, ``OBSTACLE_COLOR``); traffic keeps SUMO's colours.
The heading the field chose is drawn from the lidar's mount point as a line
(a polygon that ``show`` moves every step), and the lidar's returns (where a beam hit a vehicle) as
small points of interest: a pool of them, added as they are first needed, moved every step, the unused
ones parked out of sight (``RETURN_PARK_XY``). ``gui.screenshot`` is written by
SUMO at the next simulation step, so ``end`` steps once more if the run's last
step asked for one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

VIEW_ID = "View #0"
HEADING_POLYGON = "odgpf_chosen_heading"
HEADING_COLOR = (255, 200, 0, 255)
HEADING_LENGTH_M = 12.0
HEADING_LINE_WIDTH_M = 0.25
MIN_WINDOW = (800, 600)
RETURN_POI = "odgpf_lidar_return_"
RETURN_COLOR = (255, 176, 0, 255)
RETURN_SIZE_M = 0.35
RETURN_PARK_XY = (-1.0e6, -1.0e6)
"""Where an unused return point waits, far outside any network [m]."""


@dataclass(frozen=True)
class GuiOptions:
    """How sumo-gui shows a run."""

    window: tuple[int, int] = (1280, 800)
    """sumo-gui's window size [px] (``--window-size``); at least 800 x 600."""
    delay_ms: float = 50.0
    """sumo-gui's delay between steps [ms] (``--delay``): 50 ms is real time for 0.05 s steps."""
    zoom: float = 2500.0
    """The view's zoom [%] while it tracks the ego."""
    scheme: str = "real world"
    """sumo-gui's view scheme: "real world" draws the vehicles' shapes on grey roads (SUMO's default: "standard")."""
    screenshots_dir: Path | None = None
    """Where screenshots go (``<function>-<step>.png``); None: none."""
    screenshot_every: int = 20
    """A screenshot every this many steps [-], the first at step 0."""

    def __post_init__(self) -> None:
        if self.window[0] < MIN_WINDOW[0] or self.window[1] < MIN_WINDOW[1]:
            raise ValueError(f"the window must be at least {MIN_WINDOW[0]}x{MIN_WINDOW[1]}, got {self.window}")
        if self.screenshot_every < 1:
            raise ValueError("screenshot_every must be at least 1")
        if not self.delay_ms >= 0:
            raise ValueError("delay_ms must not be negative")

    def args(self) -> list[str]:
        """sumo-gui's own options, on every start and load: it runs at once and closes when the run ends."""
        return ["--window-size", f"{self.window[0]},{self.window[1]}", "--start", "true", "--quit-on-end", "true",
                "--delay", repr(float(self.delay_ms))]


class GuiView:
    """Draws one run after another in sumo-gui's main view; created by ``Simulation`` for the GUI backend."""

    def __init__(self, conn: Any, options: GuiOptions, ego_id: str) -> None:
        self._conn = conn  # the TraCI connection (no type information)
        self.options = options
        self._ego_id = ego_id
        self._function = ""
        self._step = 0
        self._pending = False
        self._returns_shown = 0
        self._returns_made = 0
        self.screenshots: list[Path] = []
        """Every screenshot asked for, in order."""

    def begin(self, function: str) -> None:
        """A run of ``function`` starts (its ego is in the network): track it, add the heading line."""
        gui = self._conn.gui
        self._function, self._step, self._pending = function, 0, False
        gui.setSchema(VIEW_ID, self.options.scheme)
        gui.setZoom(VIEW_ID, self.options.zoom)
        gui.trackVehicle(VIEW_ID, self._ego_id)
        gui.setZoom(VIEW_ID, self.options.zoom)
        polygon = self._conn.polygon
        if HEADING_POLYGON in polygon.getIDList():
            polygon.remove(HEADING_POLYGON)
        polygon.add(HEADING_POLYGON, [(0.0, 0.0), (0.0, 0.1)], HEADING_COLOR, fill=False, layer=100,
                    lineWidth=HEADING_LINE_WIDTH_M)
        # each run is a new (or reloaded) simulation: the return points that survived it go out of sight
        mine = [i for i in self._conn.poi.getIDList() if i.startswith(RETURN_POI)]
        self._returns_made = self._returns_shown = len(mine)
        self._draw_returns(())
        if self.options.screenshots_dir is not None:
            Path(self.options.screenshots_dir).mkdir(parents=True, exist_ok=True)

    def show(self, origin_xy: tuple[float, float], heading_rad: float,
             returns_xy: Iterable[tuple[float, float]] = ()) -> None:
        """This step's chosen heading (absolute, SUMO's x/y frame, counter-clockwise from +x) from ``origin_xy``,
        and the lidar's returns ``returns_xy`` (points in SUMO's x/y frame [m])."""
        x0, y0 = float(origin_xy[0]), float(origin_xy[1])
        tip = (x0 + HEADING_LENGTH_M * math.cos(heading_rad), y0 + HEADING_LENGTH_M * math.sin(heading_rad))
        self._conn.polygon.setShape(HEADING_POLYGON, [(x0, y0), tip])
        self._draw_returns(returns_xy)
        if self.options.screenshots_dir is not None and self._step % self.options.screenshot_every == 0:
            self._screenshot(self._step)
        else:
            self._pending = False
        self._step += 1

    def _draw_returns(self, returns_xy: Iterable[tuple[float, float]]) -> None:
        """Move the first len(returns_xy) return points there (adding points the pool lacks) and park the ones
        shown last step that are not needed now."""
        poi = self._conn.poi
        points = [(float(x), float(y)) for x, y in returns_xy]
        for i, (x, y) in enumerate(points):
            if i < self._returns_made:
                poi.setPosition(f"{RETURN_POI}{i}", x, y)
            else:
                poi.add(f"{RETURN_POI}{i}", x, y, RETURN_COLOR, layer=101, width=RETURN_SIZE_M, height=RETURN_SIZE_M)
                self._returns_made += 1
        for i in range(len(points), self._returns_shown):
            poi.setPosition(f"{RETURN_POI}{i}", *RETURN_PARK_XY)
        self._returns_shown = len(points)

    def _screenshot(self, step: int) -> None:
        assert self.options.screenshots_dir is not None  # show() asks only then
        path = Path(self.options.screenshots_dir) / f"{self._function}-{step:05d}.png"
        w, h = self.options.window
        self._conn.gui.screenshot(VIEW_ID, str(path.resolve()), w, h)
        self.screenshots.append(path)
        self._pending = True

    def end(self) -> None:
        """The run ended: a screenshot of its last step too, and SUMO writes the one asked for at the last
        step only at the next step, so it steps once more (after everything was recorded)."""
        if self.options.screenshots_dir is not None and self._step > 0 and not self._pending:
            self._screenshot(self._step - 1)
        if self._pending:
            self._conn.simulationStep()
            self._pending = False
