"""The [metrics] section of the configuration (re-exported by odgpf_sumo.config).

Its own module so that config.py stays under the 400 lines of tests/test_layers.py; shared by every
layer like config.py, and it imports only errors.py, bounds.py, choices.py and
tomlio.py.
"""

from __future__ import annotations

from dataclasses import dataclass

from odgpf_sumo.config.bounds import Sign, bounded, check_fields
from odgpf_sumo.config.choices import LateralAcceleration
from odgpf_sumo.config.tomlio import enum_member
from odgpf_sumo.errors import ConfigError


@dataclass(frozen=True)
class MetricsConfig:
    """How a run's measures are computed from what happened (they change no motion)."""

    ttc_threshold_s: float = bounded(1.5, Sign.POSITIVE, high=3600.0)
    """A time to collision below this is a conflict: ``ttc_below_s`` counts it, ``near_miss`` is a run whose
    minimum TTC fell below it without a collision [s]."""
    ttc_horizon_s: float = bounded(10.0, Sign.POSITIVE, high=3600.0)
    """How far ahead the time to collision looks: a contact later than this (or none) is ``ttc_s`` = inf
    [s]; at least ``ttc_threshold_s``."""
    lateral_acceleration: LateralAcceleration = LateralAcceleration.YAW
    """Which reading of Eq. 4 is the run's lateral acceleration (``lat_acc_mps2``, the summary's peak and
    ``rollover_margin``); timeseries.csv carries all four either way (docs/method.md, "Eq. 4")."""

    def __post_init__(self) -> None:
        check_fields(self, "metrics.")
        object.__setattr__(self, "lateral_acceleration",
                           enum_member("metrics.lateral_acceleration", LateralAcceleration, self.lateral_acceleration))
        if self.ttc_horizon_s < self.ttc_threshold_s:
            raise ConfigError(f"metrics.ttc_horizon_s ({self.ttc_horizon_s}) must be at least "
                              f"metrics.ttc_threshold_s ({self.ttc_threshold_s})")
