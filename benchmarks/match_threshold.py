"""Does a small moveToXY matchThreshold change anything SUMO does with the ego? Measured by replay.

The ego is moved with ``moveToXY(keepRoute=2)``, whose ``matchThreshold``
(SUMO's default 100 m) is the radius in which SUMO collects candidate lanes
before scoring them. A smaller radius is cheaper, but the score normalises
distances by the farthest candidate (up to one lane width), so it can change
the lane SUMO picks. This script replays ego trajectories with every
threshold and compares everything SUMO reports with the 100 m replay, exactly:

* the real controller's runs, every attractive function: (a) the paper's
  scenario on networks/square_crossroad, (b) in random traffic (100 and 200
  vehicles, a few seeds, the package's own warm-up and start), (c) on
  networks/cologne8 with its own demand after a 1500 s warm-up (traffic
  reaches the ego's stretch; docs/batch.md). Each run's moveToXY arguments are
  captured as the run issues them (``RecordingConnection``), and SUMO's state
  after every step with them, which the 100 m replay must reproduce;
* adversarial trajectories on square_crossroad (no controller), at 5 m/s:
  across all four lanes to 8 m beyond either road edge and back (body along
  the motion, and crabbing with the body kept along the road), and a right and
  a left turn through the junction n2_2 off the ego's straight-on route, each
  on the empty road and in 200 vehicles; and on cologne8, 600 m over
  single-lane streets and three junctions, weaving 2.5 m either side of the
  lane centre lines, on the empty network and in its demand.

Every run is replayed once per threshold, the default first and once more at
the end (a determinism check), plus 2 m, which is known to change lanes (a
check that the comparison sees a difference). After every step: the ego's lane,
lane position, lateral lane position, position, angle, speed and route index;
every other vehicle's id, lane, position and speed; SUMO's collisions.
moveToXY alone is timed (perf_counter_ns around just that call; median per run).

stdout: one JSON line per (scenario, threshold); stderr: a table.

    python benchmarks/match_threshold.py [--seeds 0,1,2] [--cologne-seeds 0,1]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for p in (str(ROOT), str(Path(__file__).resolve().parent)):
    if p not in sys.path:
        sys.path.insert(0, p)

from match_replay import (  # noqa: E402
    SUMO_DEFAULT_THRESHOLD_M, RecordingConnection, first_difference, lane_follow, lateral_sweep,
    moves_from_poses, replay, turn_lanes, wander_lanes,
)

from odgpf_sumo import frames  # noqa: E402
from odgpf_sumo.cli.batch import traffic_setup  # noqa: E402
from odgpf_sumo.config import AttractiveKind, Config, load_config  # noqa: E402
from odgpf_sumo.sim.episode import CONTEXT_MARGIN_M, place_ego, place_vehicles, run_episode  # noqa: E402
from odgpf_sumo.core.geometry import Boxes  # noqa: E402
from odgpf_sumo.sim.traffic import start_zone, warm_up  # noqa: E402
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS  # noqa: E402
from odgpf_sumo.sumo import vehicles  # noqa: E402
from odgpf_sumo.sumo.launch import SumoSession, sumo_args  # noqa: E402
from odgpf_sumo.sumo.network import find_network, place_scenario, read_network  # noqa: E402

NETWORK_DIR = ROOT / "networks" / "square_crossroad"
COLOGNE_DIR = ROOT / "networks" / "cologne8"
THRESHOLDS_M = (20.0, 10.0, 6.4, 5.0)
"""The candidates, each compared with SUMO_DEFAULT_THRESHOLD_M."""
CONTROL_THRESHOLD_M = 2.0
"""Known to change the ego's lane: shows that the comparison catches a difference."""
COLOGNE_WARMUP_S = 1500.0
"""cologne8's 07:00 demand reaches the ego's stretch only after a long warm-up (docs/batch.md)."""
ADVERSARIAL_TRAFFIC = (200, 0)
"""(vehicles, seed) of the traffic the adversarial trajectories also run in."""
SWEEP_SLOPE = 0.4
"""Sideways metres per metre ahead in the lateral sweeps (21.8 deg)."""
OFF_ROAD_M = 8.0
"""How far beyond either road edge the sweeps go (ego centre) [m]."""
WANDER_LENGTH_M = 600.0
WANDER_AMPLITUDE_M = 2.5
WANDER_PERIOD_M = 40.0
"""cologne8's weaving trajectory: its length, lateral amplitude and period along the lanes [m]."""


def log(text: str = "") -> None:
    print(text, file=sys.stderr, flush=True)


@dataclass
class Run:
    """One trajectory in one simulation state, with its replays."""

    scenario: str
    name: str
    moves: list
    setup: object
    radius_m: float
    original: list | None = None
    """SUMO's state after every step of the controller's own run (None for adversarial trajectories)."""
    notes: dict = field(default_factory=dict)


@dataclass
class Outcome:
    scenario: str
    threshold_m: float
    runs: int = 0
    steps: int = 0
    differing: list = field(default_factory=list)
    move_us: list = field(default_factory=list)


class Sims:
    """The networks, configurations and the one SUMO session every run shares."""

    def __init__(self, tmp: Path) -> None:
        self.tmp = tmp
        self.session = SumoSession()
        self.net_file = find_network(NETWORK_DIR)
        self.net = read_network(self.net_file)
        self.config = load_config(NETWORK_DIR / "scenario.toml")
        self.placement = place_scenario(self.net, self.config.scenario, self.config.vehicle)
        self.radius_m = self.config.lidar.range_m + CONTEXT_MARGIN_M

    # --- simulation states: each a function that returns a connection with the ego added, not moved
    def empty_state(self, placement, config, net_file: Path | None = None):
        args = sumo_args(net_file or self.net_file, config.simulation.step_length_s, config.simulation.seed)

        def setup(recording: bool = False):
            conn = self.session.reset(args)
            if recording:
                return conn
            vehicles.add_obstacle(conn, placement, config.vehicle)
            vehicles.add_ego(conn, placement, config.vehicle)
            return conn
        return setup

    def traffic_state(self, setup_t, seed: int, state_file: Path, zone: Boxes):
        args = setup_t.sumo_args(seed, setup_t.config.simulation.step_length_s, state_file)

        def setup(recording: bool = False):
            conn = self.session.reset(args)
            if recording:
                return conn
            vehicles.remove_overlapping(conn, zone, (vehicles.OBSTACLE_ID,))
            vehicles.add_ego(conn, setup_t.placement, setup_t.config.vehicle)
            return conn
        return setup


def controller_run(scenario: str, kind: AttractiveKind, setup, placement, config, in_traffic: bool, zone=None) -> Run:
    """The package's own run of ``kind``, its moveToXY arguments and SUMO's state after every step captured."""
    conn = RecordingConnection(setup(recording=True))
    if in_traffic:
        removed = vehicles.remove_overlapping(conn, zone, (vehicles.OBSTACLE_ID,))
        state = place_ego(conn, placement, config)
    else:
        removed = ()
        state = place_vehicles(conn, placement, config)
    result = run_episode(conn, placement, kind, config, state)
    ts = result.timeseries
    col = TIMESERIES_COLUMNS.index
    # the timeseries' way back to the moveToXY arguments (heading is relative to the path)
    yaw = placement.path.heading_rad + np.radians(ts[:, col("heading_deg")])
    rebuilt = moves_from_poses(ts[:, col("x_m")], ts[:, col("y_m")], yaw, config.vehicle.length_m)
    captured = np.array(conn.moves)
    # moves: the start pose twice (place_ego), then rows 1.. of the timeseries
    ref = np.array([rebuilt[0], *rebuilt])
    n = min(len(ref), len(captured))
    diff = np.abs(ref[:n] - captured[:n])
    diff[:, 2] = np.minimum(diff[:, 2], 360.0 - diff[:, 2])
    notes = {"reached_goal": bool(result.summary["reached_goal"]), "collided": bool(result.summary["collided"]),
             "removed_at_start": len(removed), "mean_vehicles": round(result.mean_vehicles_in_network, 1),
             "timeseries_vs_captured_max_abs": [float(v) for v in diff.max(axis=0)] if n == len(captured) else None,
             "ego_off_lane_steps": sum(1 for o in conn.observations if o.ego[0] == "")}
    return Run(scenario, kind.value, conn.moves, setup, radius_m_of(config), conn.observations, notes)


def radius_m_of(config: Config) -> float:
    return config.lidar.range_m + CONTEXT_MARGIN_M


def adversarial_trajectories(sims: Sims) -> dict[str, list]:
    """Centre-pose trajectories on square_crossroad's edge n1_2_to_n2_2 and its junction n2_2, 5 m/s."""
    import sumolib

    net = sumolib.net.readNet(str(sims.net_file), withInternal=True)
    config = sims.config
    step_m = config.scenario.speed_mps * config.simulation.step_length_s
    edge = net.getEdge(sims.placement.edge_id)
    lanes = edge.getLanes()
    width = lanes[0].getWidth()
    (x0, y0), (x1, y1) = lanes[0].getShape()[0], lanes[0].getShape()[-1]
    heading = math.atan2(y1 - y0, x1 - x0)
    start = (x0 + 5.0 * math.cos(heading), y0 + 5.0 * math.sin(heading))
    # offsets left of lane 0's centre line: the road (both directions) is 4 lanes wide
    right_edge, left_edge = -0.5 * width, 3.5 * width
    offsets = [0.0, right_edge - OFF_ROAD_M, left_edge + OFF_ROAD_M, 0.0]
    out = {}
    for crab in (False, True):
        x, y, yaw = lateral_sweep(start, heading, offsets, SWEEP_SLOPE, step_m, crab)
        out["lateral_crab" if crab else "lateral_sweep"] = moves_from_poses(x, y, yaw, config.vehicle.length_m)
    for name, lane_idx, direction in (("turn_right", 0, "r"), ("turn_left", 1, "l")):
        ids = turn_lanes(net, lanes[lane_idx].getID(), direction)
        x, y, yaw = lane_follow(net, ids, edge.getLength() - 60.0, 120.0, step_m)
        out[name] = moves_from_poses(x, y, yaw, config.vehicle.length_m)
    return out


def cologne_wander(net_file: Path, placement, config: Config) -> list:
    """A trajectory over cologne8's single-lane streets and junctions, weaving 2.5 m either side of the lane
    centre lines (a 2.16 m wide car is still on its lane up to 0.5 (3.2 + 2.16) = 2.68 m), 5 m/s."""
    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=True)
    step_m = config.scenario.speed_mps * config.simulation.step_length_s
    ids = wander_lanes(net, placement.lane_id, WANDER_LENGTH_M)
    x, y, yaw = lane_follow(net, ids, placement.ego_start_lane_pos_m, WANDER_LENGTH_M, step_m)
    off = WANDER_AMPLITUDE_M * np.sin(2.0 * math.pi * np.arange(len(x)) * step_m / WANDER_PERIOD_M)
    return moves_from_poses(x - np.sin(yaw) * off, y + np.cos(yaw) * off, yaw, config.vehicle.length_m)


def start_box(moves, config: Config) -> Boxes:
    """The ego's first box lengthened as in_traffic.start_zone does (traffic there is removed)."""
    x, y, angle = moves[0]
    cx, cy, yaw = frames.sumo_to_pose(x, y, angle, config.vehicle.length_m)
    tr, veh = config.traffic, config.vehicle
    shift = 0.5 * (tr.clear_ahead_m - tr.clear_behind_m)
    return Boxes.of(float(cx) + shift * math.cos(yaw), float(cy) + shift * math.sin(yaw), float(yaw),
                    veh.length_m + tr.clear_ahead_m + tr.clear_behind_m, veh.width_m)


def seeded_runs(sims: Sims, scenario: str, setup, seeds: list[int], placement, cfg, state_prefix: str, notes=None):
    """The controller's four runs on each seed's warmed-up traffic (a generator)."""
    zone = start_zone(placement, cfg)
    for seed in seeds:
        state_file = sims.tmp / f"{state_prefix}_{seed}.xml"
        warm_up(sims.session, setup, seed, state_file)
        st = sims.traffic_state(setup, seed, state_file, zone)
        for kind in AttractiveKind:
            run = controller_run(scenario, kind, st, placement, cfg, in_traffic=True, zone=zone)
            run.name = f"s{seed}-{kind.value}"
            run.notes.update(notes or {})
            yield run


def all_runs(sims: Sims, seeds: list[int], cologne_seeds: list[int], levels: list[int]):
    """Every run, one at a time (a generator: the state files live in the temporary folder)."""
    cfg, pl = sims.config, sims.placement
    setup = sims.empty_state(pl, cfg)
    for kind in AttractiveKind:
        yield controller_run("paper", kind, setup, pl, cfg, in_traffic=False)
    for n in levels:
        cfg_n = replace(cfg, traffic=replace(cfg.traffic, vehicles=n))
        setup_t = traffic_setup(sims.net_file, sims.net, pl, cfg_n, sims.tmp / f"traffic{n}")
        yield from seeded_runs(sims, f"traffic{n}", setup_t, seeds, pl, cfg_n, f"warmup{n}")
    if cologne_seeds:
        from odgpf_sumo.config import TrafficConfig

        net_file = find_network(COLOGNE_DIR)
        net = read_network(net_file)
        base = Config()
        placement = place_scenario(net, base.scenario, base.vehicle)
        cfg_c = replace(base, traffic=TrafficConfig(route_file=str((COLOGNE_DIR / "cologne8.rou.xml").resolve()),
                                                     warmup_s=COLOGNE_WARMUP_S))
        setup_c = traffic_setup(net_file, net, placement, cfg_c, sims.tmp / "cologne")
        yield from seeded_runs(sims, "cologne8", setup_c, cologne_seeds, placement, cfg_c, "cologne",
                               notes={"lane": placement.lane_id})
        wander = cologne_wander(net_file, placement, cfg_c)
        yield Run("adv_cologne_wander", "empty", wander, sims.empty_state(placement, cfg_c, net_file), sims.radius_m)
        seed = cologne_seeds[0]
        st = sims.traffic_state(setup_c, seed, sims.tmp / f"cologne_{seed}.xml", start_box(wander, cfg_c))
        yield Run("adv_cologne_wander+traffic", f"s{seed}", wander, st, sims.radius_m)
    trajectories = adversarial_trajectories(sims)
    n, seed = ADVERSARIAL_TRAFFIC
    cfg_n = replace(cfg, traffic=replace(cfg.traffic, vehicles=n))
    setup_t = traffic_setup(sims.net_file, sims.net, pl, cfg_n, sims.tmp / f"traffic{n}")
    state_file = sims.tmp / f"adversarial_warmup{n}_{seed}.xml"
    warm_up(sims.session, setup_t, seed, state_file)
    for name, moves in trajectories.items():
        yield Run(f"adv_{name}", "empty", moves, sims.empty_state(pl, cfg), sims.radius_m)
        st = sims.traffic_state(setup_t, seed, state_file, start_box(moves, cfg_n))
        yield Run(f"adv_{name}+traffic{n}", f"s{seed}", moves, st, sims.radius_m)


def measure(run: Run, outcomes: dict) -> None:
    """Replay ``run`` at every threshold; add its comparisons and timings to ``outcomes``."""
    base = replay(run.setup, run.moves, SUMO_DEFAULT_THRESHOLD_M, run.radius_m)
    checks = [(t, replay(run.setup, run.moves, t, run.radius_m)) for t in (*THRESHOLDS_M, CONTROL_THRESHOLD_M)]
    again = replay(run.setup, run.moves, SUMO_DEFAULT_THRESHOLD_M, run.radius_m)
    if run.original is not None:
        diff = first_difference(run.original, base.observations)
        run.notes["replay_reproduces_run"] = diff is None
        if diff is not None:
            run.notes["replay_vs_run"] = diff
    run.notes["default_replayed_twice_identical"] = first_difference(base.observations, again.observations) is None
    run.notes["ego_off_lane_steps_replay"] = sum(1 for o in base.observations if o.ego[0] == "")
    rows = [(SUMO_DEFAULT_THRESHOLD_M, base, None), *[(t, r, first_difference(base.observations, r.observations))
                                                      for t, r in checks]]
    for t, r, diff in rows:
        o = outcomes.setdefault((run.scenario, t), Outcome(run.scenario, t))
        o.runs += 1
        o.steps += len(r.observations)
        o.move_us.append(r.move_median_us)
        if diff is not None:
            o.differing.append({"run": run.name, **diff})
    o = outcomes[(run.scenario, SUMO_DEFAULT_THRESHOLD_M)]
    o.move_us[-1] = statistics.median([base.move_median_us, again.move_median_us])


def _plain(value):
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    return value


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1,2", help="random-traffic seeds (comma list)")
    ap.add_argument("--levels", default="100,200", help="random-traffic vehicle counts (comma list)")
    ap.add_argument("--cologne-seeds", default="0,1", help="cologne8 seeds (comma list; empty: skip)")
    a = ap.parse_args(argv)
    ints = lambda s: [int(v) for v in s.split(",") if v.strip()]  # noqa: E731
    outcomes: dict = {}
    run_notes: dict = {}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="odgpf-match-") as tmp:
        sims = Sims(Path(tmp))
        try:
            for run in all_runs(sims, ints(a.seeds), ints(a.cologne_seeds), ints(a.levels)):
                measure(run, outcomes)
                run_notes.setdefault(run.scenario, []).append({"run": run.name, "steps": len(run.moves), **run.notes})
                log(f"{run.scenario:>20} {run.name:<24} {len(run.moves):5d} steps  {time.perf_counter() - t0:6.0f} s")
        finally:
            sims.session.close()
    for (scenario, t), o in outcomes.items():
        notes = run_notes[scenario]
        line = {
            "kind": "match_threshold", "scenario": scenario, "threshold_m": t,
            "compared_with_m": SUMO_DEFAULT_THRESHOLD_M, "runs": o.runs, "steps_compared": o.steps,
            "identical": not o.differing, "runs_differing": len(o.differing),
            "first_difference": {k: _plain(v) for k, v in o.differing[0].items()} if o.differing else None,
            "move_to_xy_median_us": round(statistics.median(o.move_us), 2),
            "move_to_xy_run_medians_min_max_us": [round(min(o.move_us), 2), round(max(o.move_us), 2)],
        }
        if t == SUMO_DEFAULT_THRESHOLD_M:
            line["default_replayed_twice_identical"] = all(n["default_replayed_twice_identical"] for n in notes)
            if any("replay_reproduces_run" in n for n in notes):
                line["replay_reproduces_controller_run"] = all(n.get("replay_reproduces_run") for n in notes)
            line["ego_off_lane_steps"] = sum(n["ego_off_lane_steps_replay"] for n in notes)
            line["runs_detail"] = notes
        print(json.dumps(line, default=_plain), flush=True)
    table(outcomes)
    log(f"total {time.perf_counter() - t0:.0f} s")
    return 0


def table(outcomes: dict) -> None:
    scenarios = list(dict.fromkeys(s for s, _ in outcomes))
    thresholds = (SUMO_DEFAULT_THRESHOLD_M, *THRESHOLDS_M, CONTROL_THRESHOLD_M)
    log()
    log("identical to 100 m (runs differing / runs) and moveToXY median [us]")
    log(f"{'scenario':>20} {'steps':>7} " + " ".join(f"{t:>14g}" for t in thresholds))
    for s in scenarios:
        steps = outcomes[(s, SUMO_DEFAULT_THRESHOLD_M)].steps
        cells = []
        for t in thresholds:
            o = outcomes[(s, t)]
            mark = "same" if not o.differing else f"{len(o.differing)}/{o.runs} diff"
            cells.append(f"{mark:>8} {statistics.median(o.move_us):5.1f}")
        log(f"{s:>20} {steps:>7} " + " ".join(f"{c:>14}" for c in cells))
    for s in scenarios:
        for t in (*THRESHOLDS_M, CONTROL_THRESHOLD_M):
            o = outcomes[(s, t)]
            if o.differing:
                d = o.differing[0]
                log(f"  first difference {s} @ {t:g} m: run {d['run']} step {d['step']}: {d['what']} "
                    f"{d['base']!r} -> {d['value']!r}")


if __name__ == "__main__":
    sys.exit(main())
