"""Warnings for runs that were not the experiment they claim to be: the ego off its road, traffic that
never came near. The numbers are in the CSV columns; these are the lines a user reads."""

from __future__ import annotations

from typing import Iterable, Mapping


def run_warnings(summary: Mapping[str, object]) -> list[str]:
    """One line per way in which a run left its road or missed its goal's lane (empty: a valid run)."""
    name = summary["function"]
    found = []
    if float(summary.get("off_road_s") or 0) > 0:
        found.append(f"{name}: the ego's outline was off the drivable road for {float(summary['off_road_s']):.2f} s "
                     f"(up to {float(summary['max_off_road_m']):.2f} m outside it)")
    if float(summary.get("forbidden_lane_s") or 0) > 0:
        found.append(f"{name}: the ego's centre was on a lane closed to passenger cars (sidewalk, bike, bus, rail) "
                     f"for {float(summary['forbidden_lane_s']):.2f} s")
    if float(summary.get("wrong_way_s") or 0) > 0:
        found.append(f"{name}: the ego drove against the traffic of its lane for {float(summary['wrong_way_s']):.2f} s")
    return found


def traffic_warnings(rows: Iterable[Mapping[str, object]]) -> list[str]:
    """A warning when no finished run in traffic ever had a traffic vehicle within lidar range, and one when
    traffic stood between the ego and the scenario's obstacle as it appeared (``ahead_at_start``)."""
    finished = [r for r in rows if r.get("status", "ok") == "ok"]
    found = []
    if finished and all(float(r.get("traffic_in_range_s") or 0) == 0 for r in finished):
        found.append(f"traffic never came within lidar range of the ego in any of the {len(finished)} runs: they "
                     f"compare the empty-road run with itself (more vehicles, a longer warm-up or another placement?)")
    blocked = [r for r in finished if int(r.get("ahead_at_start") or 0) > 0]
    if blocked:
        found.append(f"in {len(blocked)} of {len(finished)} runs traffic stood in the ego's lane between it and the "
                     f"scenario's obstacle as it appeared (ahead_at_start): the ego met that first")
    return found
