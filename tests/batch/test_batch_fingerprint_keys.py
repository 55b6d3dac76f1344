"""The speed laws' and the stopped end's keys leave a batch's fingerprint alone at their defaults (an unfinished
batch from before them resumes) and change it otherwise; a user controller's reference and source are in it."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import odgpf_sumo.batch.orchestrate as orchestrate
from odgpf_sumo.config import Config, SpeedLaw
from odgpf_sumo.core.control import UserController
from odgpf_sumo.sumo.traffic import Demand

NET = Path(__file__).resolve().parents[2] / "networks" / "square_crossroad" / "square_crossroad.net.xml"
NEW_KEYS = ("stopped_end_s", "speed_law", "brake_decel_mps2", "free_margin_m", "max_jerk_mps3", "idm_time_gap_s",
            "idm_min_gap_m", "idm_max_accel_mps2", "idm_comfort_decel_mps2", "idm_exponent")


def _fingerprint(config: Config, functions=()) -> str:
    demand = Demand("100", 0.0, NET, vehicles=100, period_s=1.0, end_s=100.0)
    setup = SimpleNamespace(config=config, net_file=NET, demand=demand, additional_files=())
    return orchestrate.fingerprint(SimpleNamespace(spec=SimpleNamespace(setup=setup, functions=functions)))


def test_the_new_keys_at_their_defaults_are_not_hashed(monkeypatch):
    hashed = []
    real = orchestrate.dict_to_toml
    monkeypatch.setattr(orchestrate, "dict_to_toml", lambda sections, *a: hashed.append(sections) or real(sections, *a))
    _fingerprint(Config())
    (sections,) = hashed
    assert not any(key in sections[s] for s in ("scenario", "controller") for key in NEW_KEYS)
    assert "speed_gain_per_s" in sections["controller"] and "max_time_s" in sections["scenario"]


def test_the_new_keys_off_their_defaults_make_another_batch():
    base = Config()
    default = _fingerprint(base)
    for changed in (replace(base, controller=replace(base.controller, speed_law=SpeedLaw.FOLLOW)),
                    replace(base, controller=replace(base.controller, idm_time_gap_s=1.0)),
                    replace(base, scenario=replace(base.scenario, stopped_end_s=3.0))):
        assert _fingerprint(changed) != default


def test_a_user_controllers_reference_and_source_are_hashed():
    one = UserController("mpc", "mymod:Mpc", "a" * 64)
    assert _fingerprint(Config(), (one,)) != _fingerprint(Config())
    assert _fingerprint(Config(), (one,)) != _fingerprint(Config(), (replace(one, source_sha256="b" * 64),))


def test_predict_s_is_hashed_only_off_its_default(monkeypatch):
    hashed = []
    real = orchestrate.dict_to_toml
    monkeypatch.setattr(orchestrate, "dict_to_toml", lambda sections, *a: hashed.append(sections) or real(sections, *a))
    base = Config()
    default = _fingerprint(base)
    assert "predict_s" not in hashed[0]["field"] and "gamma_linear" in hashed[0]["field"]
    assert _fingerprint(replace(base, field=replace(base.field, predict_s=1.0))) != default
