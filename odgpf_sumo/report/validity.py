"""Warnings for runs that were not the experiment they claim to be: the ego off its road, traffic that
never came near; and the collisions, with their type and initiator. The numbers are in the CSV columns; these
are the lines a user reads."""

from __future__ import annotations

from typing import Any, Iterable, Mapping

from odgpf_sumo.core.collisions import CollisionType
from odgpf_sumo.sim.metrics import Summary


def run_warnings(summary: Summary) -> list[str]:
    """One line per way in which a run left its road or missed its goal's lane (empty: a valid run)."""
    name = summary.function
    found = []
    if summary.off_road_s > 0:
        found.append(f"{name}: the ego's outline was off the drivable road for {summary.off_road_s:.2f} s "
                     f"(up to {summary.max_off_road_m:.2f} m outside it)")
    if summary.forbidden_lane_s > 0:
        found.append(f"{name}: the ego's centre was on a lane closed to passenger cars (sidewalk, bike, bus, rail) "
                     f"for {summary.forbidden_lane_s:.2f} s")
    if summary.wrong_way_s > 0:
        found.append(f"{name}: the ego drove against the traffic of its lane for {summary.wrong_way_s:.2f} s")
    if summary.collided and summary.collision_type:
        found.append(f"{name}: collided with {summary.collision_with_role} {summary.collision_with_id}: "
                     f"{_collision_text(summary)}")
    return found


def _flag(value: object) -> bool:
    """A boolean cell as the journal (JSON) or a CSV ("True") holds it, or a numpy or Python bool."""
    return str(value) == "True"


def _collision_text(summary: Summary) -> str:
    """'<type>, initiated by <initiator>' and what the other did in its last second."""
    text = f"{summary.collision_type}, initiated by {summary.collision_initiator}"
    if summary.collision_type != CollisionType.PARKED_OBSTACLE.value:
        text += "; the other " + ("changed lane" if summary.other_lane_change else "kept its lane")
        text += " and " + ("reacted (braked or steered away)" if summary.other_reacted else
                           "did not react") + " in the last second"
    return text


def collision_warnings(rows: Iterable[Mapping[str, Any]]) -> list[str]:
    """One line per function with collisions among the finished runs: how many, by type and initiator."""
    finished = [r for r in rows if r.get("status", "ok") == "ok"]
    by_function: dict[str, dict[tuple[str, str], int]] = {}
    runs: dict[str, int] = {}
    for r in finished:
        f = str(r["function"])
        runs[f] = runs.get(f, 0) + 1
        if _flag(r.get("collided")):
            key = (str(r.get("collision_type") or "unclassified"), str(r.get("collision_initiator") or "unknown"))
            counts = by_function.setdefault(f, {})
            counts[key] = counts.get(key, 0) + 1
    found = []
    for f, counts in by_function.items():
        parts = ", ".join(f"{n} {kind} by {who}" for (kind, who), n in sorted(counts.items()))
        found.append(f"{f}: {sum(counts.values())} of {runs[f]} runs collided: {parts}")
    return found


def traffic_warnings(rows: Iterable[Mapping[str, Any]]) -> list[str]:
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
