"""The calibration's objective (studies/timing_objective.py) on hand-made time series, and the search's short
mode (studies/calibrate.py): budget, seed, the log and --resume."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from odgpf_sumo.studies.calibrate import Optimiser, read_log, search
from odgpf_sumo.studies.calibration_report import conflicts, pareto_front
from odgpf_sumo.studies.timing_objective import FEATURES, MISSING_TERM, constraints, evaluate

T = np.round(np.arange(0.0, 10.0, 0.05), 9)
FUNCTIONS = ("linear", "parabola", "exponential", "modified")


def _exponential_heading(peak=-35.0, at=3.25, avoid=(0.5, 5.0), counter=(5.5, 7.0), counter_peak=10.0):
    h = np.zeros_like(T)
    inside = (T >= avoid[0] - 1e-9) & (T <= avoid[1] + 1e-9)
    tri = np.where(T <= at, (T - avoid[0]) / (at - avoid[0]), (avoid[1] - T) / (avoid[1] - at))
    h[inside] = -2.0 + (peak + 2.0) * tri[inside]  # below -1 over the whole window, the peak at `at`
    if counter is not None:
        back = (T > avoid[1] + 1e-9) & (T < counter[1] + 0.45)
        h[back] = 0.4 * counter_peak
        h[(T >= counter[0] - 1e-9) & (T <= counter[1] + 1e-9)] = counter_peak
    return h


def _series(exp_heading=None, exp_peak=3.70, exp_peak_t=3.20, linear_peak=3.70 / 1.3214, parabola_ratio=0.8571):
    frames = []
    for name in FUNCTIONS:
        h = exp_heading if name == "exponential" else -0.5 * _exponential_heading()
        if name == "exponential" and exp_heading is None:
            h = _exponential_heading()
        a = np.zeros_like(T)
        peak = {"linear": linear_peak, "parabola": parabola_ratio * linear_peak, "exponential": exp_peak,
                "modified": 0.9 * linear_peak}[name]
        a[np.argmin(np.abs(T - (exp_peak_t if name == "exponential" else 1.0)))] = -peak
        frames.append(pd.DataFrame({"function": name, "t_s": T, "heading_deg": h, "lat_acc_mps2": a}))
    return pd.concat(frames, ignore_index=True)


def _summary(**changes):
    rows = pd.DataFrame({
        "function": FUNCTIONS, "initial_min_angle_deg": [-19.9, -21.6, -25.5, -22.4],
        "max_abs_lat_acc_mps2": [2.8, 2.4, 3.7, 2.5], "min_gap_m": [1.2, 3.2, 4.5, 3.1],
        "max_lateral_deviation_m": [4.0, 5.0, 6.6, 5.5], "rollover_margin": [5.0, 6.0, 4.2, 6.0],
        "collided": [False] * 4, "reached_goal": [True] * 4, "left_road": [False] * 4})
    for column, (function, value) in changes.items():
        rows.loc[rows["function"] == function, column] = value
    return rows


def test_the_papers_profile_meets_every_feature():
    ev = evaluate(_series(), _summary())
    values = ev.values
    assert values["exp_peak_heading"] == pytest.approx(35.0) and values["exp_peak_heading_time"] == 3.25
    assert (values["exp_avoid_from"], values["exp_avoid_to"]) == (0.5, 5.0)
    assert (values["exp_counter_from"], values["exp_counter_to"]) == (5.5, 7.0)
    assert values["exp_lat_acc_percent"] == pytest.approx(132.14)
    assert values["parabola_lat_acc_percent"] == pytest.approx(85.71)
    assert all(abs(z) < 1e-3 for z in ev.terms.values()), ev.terms
    assert ev.feasible and ev.meets and ev.score < 1e-5


@pytest.mark.parametrize("series,feature,term", [
    (dict(exp_heading=_exponential_heading(peak=-38.5)), "exp_peak_heading", 1.0),
    (dict(exp_heading=_exponential_heading(at=2.8)), "exp_peak_heading_time", -0.45 / 0.35),
    (dict(exp_peak=3.70 * 1.2), "exp_peak_lat_acc", 2.0),
    (dict(exp_peak_t=3.90), "exp_peak_lat_acc_time", 2.0),
    (dict(parabola_ratio=0.8571 + 0.18), "parabola_lat_acc_percent", 2.0),
    (dict(exp_heading=_exponential_heading(avoid=(0.5, 6.0), counter=(6.5, 7.5))), "exp_avoid_to", 2.0),
    (dict(exp_heading=_exponential_heading(counter=(6.0, 7.0))), "exp_counter_from", 1.0),
    (dict(exp_heading=_exponential_heading(counter=None)), "exp_counter_from", MISSING_TERM),
])
def test_each_term_is_its_miss_over_its_tolerance(series, feature, term):
    ev = evaluate(_series(**series), _summary())
    assert ev.terms[feature] == pytest.approx(term, abs=2e-3)
    assert ev.meets is (abs(term) <= 1.0 + 1e-9)


def test_the_ratio_term_scales_with_linears_peak():
    ev = evaluate(_series(linear_peak=3.70 / 1.3214 * 132.14 / (132.14 + 26.0)), _summary())
    assert ev.terms["exp_lat_acc_percent"] == pytest.approx(2.0, abs=1e-3)


@pytest.mark.parametrize("column,function,value,broken", [
    ("initial_min_angle_deg", "parabola", -22.2, "table_i"),
    ("max_abs_lat_acc_mps2", "linear", 3.8, "exp_highest_lat_acc"),
    ("min_gap_m", "modified", 1.0, "linear_smallest_gap"),
    ("max_lateral_deviation_m", "modified", 7.0, "exp_most_deviation_modified_less"),
    ("rollover_margin", "exponential", 0.9, "no_rollover"),
    ("collided", "parabola", True, "no_collision"),
    ("reached_goal", "linear", False, "reached_goal"),
    ("left_road", "exponential", True, "on_road"),
])
def test_hard_constraints(column, function, value, broken):
    from odgpf_sumo.studies.timing_objective import reference
    kept = constraints(_summary(), reference()[0])
    assert all(kept.values())
    c = constraints(_summary(**{column: (function, value)}), reference()[0])
    assert not c[broken]
    ev = evaluate(_series(), _summary(**{column: (function, value)}))
    assert not ev.feasible and not ev.meets and ev.score >= 1000


def test_pareto_front_and_conflicts():
    def rec(i, heading, windows, feasible=True):
        terms = {f.name: 0.0 for f in FEATURES}
        terms["exp_peak_heading"], terms["exp_avoid_to"] = heading, windows
        return {"i": i, "terms": terms, "feasible": feasible, "score": heading ** 2 + windows ** 2}
    records = [rec(0, 0.5, 3.0), rec(1, 3.0, 0.5), rec(2, 2.0, 2.0), rec(3, 3.0, 3.0), rec(4, 0.1, 0.1, False)]
    assert [r["i"] for r in pareto_front(records)] == [2, 0, 1]
    assert conflicts(records) == [("heading peak", "windows", 2.0)]


def test_the_short_search_is_reproducible_and_resumes(network_dir, tmp_path):
    ours = dict(workers=1, quiet=True, optimiser=Optimiser.DE_COMPASS)  # the search that made docs/timing/
    first, _ = search(network_dir, 24, 5, tmp_path / "a.jsonl", **ours)
    again, _ = search(network_dir, 24, 5, tmp_path / "b.jsonl", **ours)
    def key(rs):
        return [(r["params"], r["score"]) for r in rs]
    assert len(first) == 24 and key(first) == key(again)
    lines = (tmp_path / "a.jsonl").read_text().splitlines()
    assert json.loads(lines[0])["header"] and len(lines) == 26  # the header, 24 evaluations, the footer
    assert json.loads(lines[-1])["footer"] and json.loads(lines[-1])["evaluations"] == 24
    (tmp_path / "a.jsonl").write_text("\n".join(lines[:11]) + "\n" + lines[11][:20])  # 10 kept, a torn line
    resumed, _ = search(network_dir, 24, 5, tmp_path / "a.jsonl", resume=True, **ours)
    assert key(resumed) == key(first)
    assert [r["seconds"] for r in resumed[:10]] == [r["seconds"] for r in first[:10]]  # replayed, not rerun
    assert len(read_log(tmp_path / "a.jsonl")[1]) == 24


def test_the_search_under_another_reading(network_dir, tmp_path):
    import gzip

    from odgpf_sumo.config import LateralAcceleration
    from odgpf_sumo.studies.timing_readings import block, load

    yaw, _ = search(network_dir, 8, 5, tmp_path / "yaw.jsonl", workers=1, quiet=True)
    cg, _ = search(network_dir, 8, 5, tmp_path / "cg.jsonl", workers=1, quiet=True, reading=LateralAcceleration.CG)
    assert json.loads((tmp_path / "cg.jsonl").read_text().splitlines()[0])["lateral_acceleration"] == "cg"
    # the same points (the same seed), scored on another a_c: v (psi_dot + beta_dot) peaks above v psi_dot
    assert [r["params"] for r in cg] == [r["params"] for r in yaw]
    finite = [(c, y) for c, y in zip(cg, yaw) if np.isfinite(c["values"]["exp_peak_lat_acc"])]
    assert finite and all(c["values"]["exp_peak_lat_acc"] > y["values"]["exp_peak_lat_acc"] for c, y in finite)
    # the heading features do not depend on the reading
    assert [r["values"]["exp_peak_heading"] for r in cg] == [r["values"]["exp_peak_heading"] for r in yaw]
    with pytest.raises(SystemExit, match="lateral acceleration"):
        search(network_dir, 8, 5, tmp_path / "cg.jsonl", resume=True, workers=1, quiet=True)
    (tmp_path / "cg.jsonl.gz").write_bytes(gzip.compress((tmp_path / "cg.jsonl").read_bytes()))
    searches = load([tmp_path / "cg.jsonl.gz", tmp_path / "yaw.jsonl"])
    assert [s.reading for s in searches] == [LateralAcceleration.YAW, LateralAcceleration.CG]
    assert [len(s.records) for s in searches] == [8, 8] and all(s.seconds > 0 for s in searches)
    text = block(searches, None)
    assert "| evaluated | 8 | 8 |" in text and "#### Under v·(ψ̇+β̇) (`cg`)" in text


def test_scipy_s_search_keeps_the_budget_the_log_and_resume(network_dir, tmp_path):
    pytest.importorskip("scipy", reason="the [studies] extra")
    kw = dict(workers=1, quiet=True, optimiser=Optimiser.SCIPY)
    first, _ = search(network_dir, 12, 5, tmp_path / "a.jsonl", **kw)  # a part of its first generation (27)
    again, _ = search(network_dir, 12, 5, tmp_path / "b.jsonl", **kw)
    def key(rs):
        return [(r["params"], r["score"]) for r in rs]
    assert len(first) == 12 and key(first) == key(again) and [r["i"] for r in first] == list(range(12))
    ours, _ = search(network_dir, 12, 5, tmp_path / "ours.jsonl", workers=1, quiet=True,
                     optimiser=Optimiser.DE_COMPASS)
    assert key(ours) != key(first)  # another start (scipy's own Latin hypercube)
    lines = (tmp_path / "a.jsonl").read_text().splitlines()
    assert json.loads(lines[0])["optimiser"] == "scipy" and len(lines) == 14
    (tmp_path / "a.jsonl").write_text("\n".join(lines[:6]) + "\n")  # 5 kept
    resumed, _ = search(network_dir, 12, 5, tmp_path / "a.jsonl", resume=True, **kw)
    assert key(resumed) == key(first)
    assert [r["seconds"] for r in resumed[:5]] == [r["seconds"] for r in first[:5]]  # replayed, not rerun
    with pytest.raises(SystemExit, match="optimiser"):
        search(network_dir, 12, 5, tmp_path / "a.jsonl", resume=True, workers=1, quiet=True,
               optimiser=Optimiser.DE_COMPASS)
