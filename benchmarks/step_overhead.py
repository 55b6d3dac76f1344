"""Per-step cost of the co-simulation against bare SUMO, measured in one invocation.

For each traffic level (the paper's scenario alone, then about 20, 200 and 500
surrounding vehicles on networks/square_crossroad, from the package's random
demand with a fixed seed, focused on the ego's stretch: ``traffic.Focus``) the
same warmed-up traffic is run in turn, per repeat:

* bare: SUMO steps only (no ego, no obstacle, no subscription);
* cosim: the paper's scenario placed in that traffic and ``run_episode`` for
  each attractive function: context subscription, lidar, clustering, field,
  minimum, steering, bicycle, moveToXY and recording, every step.

Both runs step SUMO the same number of times from the same saved state.
``ratio`` = cosim / bare; ``controller_us_per_step`` = cosim - bare (everything the
co-simulation adds, SUMO's share for the ego and the subscription included);
``python_us_per_step`` is the part spent outside ``simulationStep``. A third run,
replay, drives the ego along the cosim run's recorded poses with only the
subscription read-out, ``Simulation.move`` and SUMO's step: ``replay_us_per_step`` is what
any externally moved ego costs in SUMO and libsumo, and ``own_controller_us_per_step``
= cosim - replay is what our sensing, planning and recording add on top. Medians over
the repeats; min and max are given too. Then a pass with per-stage timers, a
tracemalloc pass, a run-length memory check and the lidar/field scaling tables.

stdout: one JSON line per measurement (``"kind"`` tells which); stderr: tables.

    python benchmarks/step_overhead.py [--levels paper,20,200,500] [--repeats 3] [--figure F.png]
    python benchmarks/step_overhead.py --smoke     # seconds: the paper level once, every pass at toy sizes

``--smoke`` checks that the benchmark still runs (CI: tests/test_benchmarks_smoke.py), not what it measures:
the paper level, the linear function, one repeat, one stage pass, short memory runs, tiny scaling tables
and their figure in a temporary folder, no wait for a quiet machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
for p in (str(ROOT), str(Path(__file__).resolve().parent)):
    if p not in sys.path:
        sys.path.insert(0, p)

from memory_checks import memory_growth, memory_peak  # noqa: E402  (after the sys.path insert)
from stage_timing import STAGES, TimedSimulation, stage_timers  # noqa: E402  (after the sys.path insert)

from odgpf_sumo.config import AttractiveKind, load_config  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.core.lidar import BeamTable, beam_angles_deg, cast_rays_table  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.episode import place_vehicles, run_episode  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.metrics import TIMESERIES_COLUMNS  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.scenario import place_scenario  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sim.traffic import DEMAND_MARGIN_S  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.launch import sumo_args  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.network import find_network, read_road_network  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.simulation import EGO_ID, Simulation  # noqa: E402  (after the sys.path insert)
from odgpf_sumo.sumo.traffic import Focus, random_demand, random_trips  # noqa: E402  (after the sys.path insert)

NETWORK_DIR = ROOT / "networks" / "square_crossroad"
WARMUP_S = 300.0
"""Simulated time before measuring: the random demand fills the network in about two mean trip times
(traffic.warmup_s's default, docs/batch.md)."""
FOCUS_SCALE_M = 250.0
"""The demand's trips begin and end preferably within about this distance of the ego's stretch [m],
so that many vehicles come within lidar range."""
LEVELS = {"paper": 0, "20": 20, "200": 200, "500": 500}


def log(text: str = "") -> None:
    print(text, file=sys.stderr, flush=True)


class Bench:
    """The network, scenario and one SUMO simulation shared by every measurement."""

    def __init__(self, seed: int, tmp: Path, warmup_s: float = WARMUP_S) -> None:
        self.net_file = find_network(NETWORK_DIR)
        config = load_config(NETWORK_DIR / "scenario.toml")
        self.config = replace(config, simulation=replace(config.simulation, seed=seed))
        self.placement = place_scenario(read_road_network(self.net_file), self.config.scenario, self.config.vehicle)
        self.seed = seed
        self.tmp = tmp
        self.warmup_s = warmup_s
        self.sim = Simulation()
        self.dt = self.config.simulation.step_length_s

    def level_args(self, n_vehicles: int) -> tuple[list[str], int]:
        """SUMO arguments that start at the warmed-up state of this traffic level; its vehicle count."""
        if n_vehicles == 0:
            return sumo_args(self.net_file, self.dt, self.seed), 0
        path = self.placement.path
        centre = path.point_at(0.5 * path.length_m)
        end_s = self.warmup_s + self.config.scenario.max_time_s + DEMAND_MARGIN_S
        demand = random_demand(self.net_file, n_vehicles, 0.0, end_s, self.tmp / "cache",
                               focus=Focus(centre[0], centre[1], scale_m=FOCUS_SCALE_M))
        trips = random_trips(demand, self.seed)
        sim = self.sim.reset(sumo_args(self.net_file, self.dt, self.seed, route_files=[trips]))
        for _ in range(int(round(self.warmup_s / self.dt))):
            sim.step()
        # a saturated network (500 on square_crossroad) keeps a backlog of departures that could not be
        # inserted; dropped, so that it cannot fill the scenario's edge in the step after it is cleared
        for vid in sim.raw.simulation.getPendingVehicles():
            sim.raw.vehicle.remove(vid)
        state = self.tmp / f"state_{n_vehicles}.xml"
        sim.save_state(state)
        count = sim.vehicle_count()
        return sumo_args(self.net_file, self.dt, self.seed, begin_s=self.warmup_s, state_file=state), count

    def fresh(self, args: list[str]) -> Simulation:
        """The warmed-up traffic with the scenario's edge cleared (same in bare and cosim runs)."""
        sim = self.sim.reset(args)
        vehicle = sim.raw.vehicle
        for vid in vehicle.getIDList():
            if vehicle.getRoadID(vid) == self.placement.edge_id:
                vehicle.remove(vid)
        return sim

    def bare(self, args: list[str], sumo_steps: int) -> float:
        """Mean time of one bare SUMO step [us], after the same two untimed steps place_vehicles takes."""
        sumo_step = self.fresh(args).raw.simulationStep
        sumo_step()
        sumo_step()
        t = time.perf_counter_ns()
        for _ in range(sumo_steps):
            sumo_step()
        return (time.perf_counter_ns() - t) / sumo_steps / 1e3

    def replay(self, args: list[str], result) -> float:
        """Mean time of one SUMO step [us] with the ego driven along ``result``'s recorded poses and
        nothing else: the subscription read-out, ``Simulation.move`` and SUMO's step, as ``run_episode``
        calls them, but no lidar, field, bicycle or recording. What any external ego costs."""
        sim = self.fresh(args)
        place_vehicles(sim, self.placement, self.config)
        ts = result.timeseries
        cols = TIMESERIES_COLUMNS
        x, y, heading = (ts[1:, cols.index(c)] for c in ("x_m", "y_m", "heading_deg"))
        base = self.placement.path.heading_rad
        poses = [(float(a), float(b), base + math.radians(float(h))) for a, b, h in zip(x, y, heading)]
        length = self.config.vehicle.length_m
        read = getattr(sim, "surroundings", sim.read_surroundings)  # the read-out run_episode calls
        t = time.perf_counter_ns()
        for px, py, yaw in poses:
            read(EGO_ID)
            sim.move(EGO_ID, px, py, yaw, length)
            sim.step()
        return (time.perf_counter_ns() - t) / max(len(poses), 1) / 1e3

    def cosim(self, args: list[str], kind: AttractiveKind, config=None, on_step=None):
        """One episode: (mean time per SUMO step [us], time in simulationStep per step [us], steps, result)."""
        config = config or self.config
        sim = self.fresh(args)
        state = place_vehicles(sim, self.placement, config)
        timed = TimedSimulation(sim, on_step)
        t = time.perf_counter_ns()
        result = run_episode(timed, self.placement, kind, config, state)
        total = time.perf_counter_ns() - t
        steps = max(timed.steps, 1)
        return total / steps / 1e3, timed.step_ns / steps / 1e3, timed.steps, result


def measure_level(bench: Bench, name: str, args: list[str], vehicles: int, repeats: int,
                  kinds: tuple[AttractiveKind, ...] = tuple(AttractiveKind)) -> dict:
    """Interleaved bare/cosim repeats over the four functions; medians per SUMO step."""
    per_rep = []
    n_obstacles, outcomes = [], []
    bench.cosim(args, AttractiveKind.MODIFIED)  # untimed: loads (or compiles) the numba kernels
    for _ in range(repeats):
        bare_total = cosim_total = sumo_total = replay_total = 0.0
        steps_total = 0
        for kind in kinds:
            c_us, s_us, steps, result = bench.cosim(args, kind)
            if steps == 0:
                continue
            b_us = bench.bare(args, steps)
            replay_total += bench.replay(args, result) * steps
            bare_total += b_us * steps
            cosim_total += c_us * steps
            sumo_total += s_us * steps
            steps_total += steps
            n_obstacles.append(result.timeseries[:, TIMESERIES_COLUMNS.index("n_obstacles")].mean())
            outcomes.append((kind.value, result.summary.reached_goal, result.summary.collided))
        per_rep.append((bare_total / steps_total, cosim_total / steps_total, sumo_total / steps_total, steps_total,
                        replay_total / steps_total))
    bare = [r[0] for r in per_rep]
    cosim = [r[1] for r in per_rep]
    ctrl = [r[1] - r[0] for r in per_rep]
    python = [r[1] - r[2] for r in per_rep]
    med_bare, med_cosim = statistics.median(bare), statistics.median(cosim)
    replay = [r[4] for r in per_rep]
    return {
        "kind": "step_overhead", "level": name, "vehicles": vehicles,
        "bare_us_per_step": round(med_bare, 1), "cosim_us_per_step": round(med_cosim, 1),
        "ratio": round(med_cosim / med_bare, 3), "controller_us_per_step": round(statistics.median(ctrl), 1),
        "python_us_per_step": round(statistics.median(python), 1),
        "sumo_in_cosim_us_per_step": round(statistics.median([r[2] for r in per_rep]), 1),
        "replay_us_per_step": round(statistics.median(replay), 1),
        "replay_ratio": round(statistics.median(replay) / med_bare, 3),
        "own_controller_us_per_step": round(statistics.median([r[1] - r[4] for r in per_rep]), 1),
        "controller_min_max_us": [round(min(ctrl), 1), round(max(ctrl), 1)],
        "bare_min_max_us": [round(min(bare), 1), round(max(bare), 1)],
        "sumo_steps_per_repeat": per_rep[0][3], "repeats": repeats,
        "clusters_per_step_mean": round(float(np.mean(n_obstacles)), 2),
        "episodes_reached_goal": sum(bool(o[1]) for o in outcomes),
        "episodes_collided": sum(bool(o[2]) for o in outcomes),
        "episodes": len(outcomes),
    }


def _boxes_seen(scans: list[tuple], range_m: float, angles: np.ndarray) -> tuple[float, float]:
    """Mean number of boxes within range and of boxes that are the nearest return of some beam."""
    in_range, seen = [], []
    beams = BeamTable.of(angles)  # beam_angles_deg: sorted, within [-180, 180)
    for origin, heading, boxes, ranges in scans:
        if len(boxes) == 0:
            in_range.append(0)
            seen.append(0)
            continue
        dist = np.hypot(boxes.x_m - origin[0], boxes.y_m - origin[1]) - 0.5 * np.hypot(boxes.length_m, boxes.width_m)
        idx = np.flatnonzero(dist <= range_m)
        in_range.append(idx.size)
        count = 0
        for i in idx:
            own = cast_rays_table(origin, heading, beams, boxes.select(np.arange(len(boxes)) == i), range_m)
            count += bool(np.any((own < range_m) & (own <= ranges)))
        seen.append(count)
    return float(np.mean(in_range)), float(np.mean(seen))


def stage_breakdown(bench: Bench, name: str, args: list[str], passes: int = 2,
                    kinds: tuple[AttractiveKind, ...] = tuple(AttractiveKind)) -> dict:
    """Passes over the four functions with per-stage timers [us per SUMO step], the smallest of the passes
    for each stage (a single pass is easily disturbed); boxes counted outside the timers, in the first pass."""
    scans = []
    subscribed = []

    def on_step(call_args, result):
        perception, x, y, yaw, boxes = call_args[:5]  # (self, x, y, yaw, others, target, ...)
        lidar = perception.lidar
        scans.append((lidar.origin(x, y, yaw), yaw, boxes, lidar.ranges(x, y, yaw, boxes)))

    def on_read(call_args, result):
        subscribed.append(len(result[0]))

    best: dict[str, float] = {}
    for p in range(passes):
        observe = {"sense_and_plan": on_step, "read_surroundings": on_read} if p == 0 else {}
        total_ns = sumo_ns = steps = 0
        with stage_timers(observe) as totals:
            for kind in kinds:
                sim = bench.fresh(args)
                state = place_vehicles(sim, bench.placement, bench.config)
                timed = TimedSimulation(sim)
                t = time.perf_counter_ns()
                run_episode(timed, bench.placement, kind, bench.config, state)
                total_ns += time.perf_counter_ns() - t
                sumo_ns += timed.step_ns
                steps += timed.steps
        stages = {stage: totals[stage] / steps / 1e3 for stage, _, _ in STAGES}
        stages["simulationStep"] = sumo_ns / steps / 1e3
        stages["loop_rest"] = (total_ns - sumo_ns - sum(totals.values())) / steps / 1e3
        stages["total"] = total_ns / steps / 1e3
        best = stages if not best else {k: min(v, stages[k]) for k, v in best.items()}
    total = best.pop("total")
    lidar_cfg = bench.config.lidar
    in_range, seen = _boxes_seen(scans, lidar_cfg.range_m, beam_angles_deg(lidar_cfg.fov_deg, lidar_cfg.resolution_deg))
    return {"kind": "stages", "level": name, "us_per_step": {k: round(v, 2) for k, v in best.items()},
            "total_us_per_step": round(total, 1), "passes": passes,
            "subscribed_vehicles_mean": round(float(np.mean(subscribed)), 2),
            "boxes_in_lidar_range_mean": round(in_range, 2), "boxes_seen_by_lidar_mean": round(seen, 2)}


def busy_cores(window_s: float = 2.0) -> float:
    """CPU cores kept busy by the whole machine over ``window_s`` while this process sleeps (/proc/stat)."""
    def read():
        with open("/proc/stat") as f:
            fields = [int(v) for v in f.readline().split()[1:]]
        idle = fields[3] + fields[4]
        return sum(fields) - idle, sum(fields)

    busy0, total0 = read()
    time.sleep(window_s)
    busy1, total1 = read()
    return (busy1 - busy0) / max(total1 - total0, 1) * (os.cpu_count() or 1)


def wait_until_quiet(limit_cores: float, timeout_s: float) -> float:
    """Wait (at most ``timeout_s``) until other work uses less than ``limit_cores``; return the last reading."""
    deadline = time.monotonic() + timeout_s
    busy = busy_cores()
    while busy > limit_cores and time.monotonic() < deadline:
        log(f"  machine busy ({busy:.2f} cores in use by others), waiting ...")
        time.sleep(5.0)
        busy = busy_cores()
    return busy


def print_tables(results: list[dict]) -> None:
    log("\nstep overhead (us per SUMO step, medians)")
    log(f"{'level':>6} {'vehicles':>8} {'bare':>8} {'replay':>8} {'cosim':>8} {'ratio':>6} {'controller':>10} "
        f"{'own':>6} {'python':>7} {'clusters':>8}")
    for r in (r for r in results if r["kind"] == "step_overhead"):
        log(f"{r['level']:>6} {r['vehicles']:>8} {r['bare_us_per_step']:>8.1f} {r['replay_us_per_step']:>8.1f} "
            f"{r['cosim_us_per_step']:>8.1f} {r['ratio']:>6.3f} {r['controller_us_per_step']:>10.1f} "
            f"{r['own_controller_us_per_step']:>6.1f} {r['python_us_per_step']:>7.1f} "
            f"{r['clusters_per_step_mean']:>8.2f}")
    stages = [r for r in results if r["kind"] == "stages"]
    if stages:
        log("\nper-stage time (us per SUMO step, with timers)")
        names = list(stages[0]["us_per_step"])
        log(f"{'stage':>20} " + " ".join(f"{r['level']:>8}" for r in stages))
        for n in names:
            log(f"{n:>20} " + " ".join(f"{r['us_per_step'][n]:>8.1f}" for r in stages))
        for key in ("subscribed_vehicles_mean", "boxes_in_lidar_range_mean", "boxes_seen_by_lidar_mean"):
            log(f"{key[:20]:>20} " + " ".join(f"{r[key]:>8.1f}" for r in stages))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description="Per-step cost of the co-simulation against bare SUMO.")
    p.add_argument("--levels", default="paper,20,200,500", help="comma list of " + ", ".join(LEVELS))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--figure", type=Path, help="write the lidar scaling figure (PNG) here")
    p.add_argument("--no-scaling", action="store_true", help="skip the lidar/field scaling tables")
    p.add_argument("--no-memory", action="store_true", help="skip the memory passes")
    p.add_argument("--quiet-cores", type=float, default=0.15,
                   help="before each level, wait until other processes use fewer cores than this (default 0.15)")
    p.add_argument("--quiet-timeout-s", type=float, default=600.0, help="give up waiting after this long")
    p.add_argument("--smoke", action="store_true",
                   help="a run of seconds that checks the benchmark still works (measures nothing worth keeping)")
    args = p.parse_args(argv)
    if args.smoke:
        args.levels, args.repeats, args.quiet_timeout_s = "paper", 1, 0.0
    names = [n.strip() for n in args.levels.split(",") if n.strip()]
    unknown = [n for n in names if n not in LEVELS]
    if unknown or args.repeats < 1:
        print(f"error: unknown level {unknown[0]!r}" if unknown else "error: --repeats must be at least 1",
              file=sys.stderr)
        return 2
    results = []

    def emit(row: dict) -> None:
        row["loadavg_1min"] = round(os.getloadavg()[0], 2)  # other work on the machine skews every timing
        results.append(row)
        # numpy scalars as their Python values
        print(json.dumps(row, default=lambda v: v.item() if hasattr(v, "item") else str(v)), flush=True)

    with tempfile.TemporaryDirectory(prefix="odgpf-bench-") as tmp:
        bench = Bench(args.seed, Path(tmp))
        try:
            for name in names:
                level_args, count = bench.level_args(LEVELS[name])
                log(f"level {name}: {count} vehicles after {bench.warmup_s:.0f} s warm-up")
                busy = 0.0 if args.smoke else wait_until_quiet(args.quiet_cores, args.quiet_timeout_s)
                kinds = (AttractiveKind.LINEAR,) if args.smoke else tuple(AttractiveKind)
                row = measure_level(bench, name, level_args, count, args.repeats, kinds)
                row["other_busy_cores_before"] = round(busy, 2)
                emit(row)
                emit(stage_breakdown(bench, name, level_args, passes=1 if args.smoke else 2, kinds=kinds))
                if not args.no_memory:
                    emit(memory_peak(bench, name, level_args))
            if not args.no_memory:
                emit(memory_growth(bench, sumo_args(bench.net_file, bench.dt, bench.seed),
                                   run_lengths_s=(3.0, 6.0) if args.smoke else (30.0, 120.0)))
        finally:
            bench.sim.close()
    print_tables(results)
    if not args.no_scaling:
        # here, so the traffic measurement runs on code without the reference module
        import lidar_scaling  # noqa: PLC0415  (see above)

        rows = lidar_scaling.all_rows(passes=1, smoke=True) if args.smoke else lidar_scaling.all_rows()
        for row in rows:
            emit(row)
        if args.smoke:
            with tempfile.TemporaryDirectory(prefix="odgpf-smoke-") as tmp:
                log(f"figure: {lidar_scaling.write_figure(rows, Path(tmp) / 'scaling.png')} (smoke, removed)")
        elif args.figure:
            log(f"figure: {lidar_scaling.write_figure(rows, args.figure)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
