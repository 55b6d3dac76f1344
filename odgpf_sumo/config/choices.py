"""The configuration's choices, as enums (TOML takes their values): the attractive function, the minimum rule,
the side a tie goes to, Eq. 10's margin and the reading of Eq. 4. ``odgpf_sumo.config`` re-exports them."""

from __future__ import annotations

import enum


class AttractiveKind(enum.Enum):
    """The paper's four attractive functions, Eqs. (6)-(9)."""

    LINEAR = "linear"
    PARABOLA = "parabola"
    EXPONENTIAL = "exponential"
    MODIFIED = "modified"


class MinimumRule(enum.Enum):
    """How the steering target is picked from the total field.

    GLOBAL: the global minimum over the candidate headings.
    NEAREST_LOCAL: descend from the current heading to the nearest local minimum.
    """

    GLOBAL = "global"
    NEAREST_LOCAL = "nearest_local"


class TieSide(enum.Enum):
    """Where the field's minimum ties between two headings equally close to the target (a mirror-symmetric
    scene: an obstacle dead ahead), the side taken.

    OVERTAKING: the network's overtaking side, the left in right-hand traffic and the right in left-hand
    traffic (SUMO's ``lefthand``); a run records the side it resolved to. LEFT, RIGHT: that side.
    """

    OVERTAKING = "overtaking"
    LEFT = "left"
    RIGHT = "right"


class WidthMargin(enum.Enum):
    """What Eq. 10 adds to an obstacle's half extent.

    FULL_TRACK: the track width T (reproduces Table I).
    HALF_TRACK: T/2 (Fig. 3's words).
    """

    FULL_TRACK = "full_track"
    HALF_TRACK = "half_track"


class LateralAcceleration(enum.Enum):
    """Which reading of the paper's Eq. 4, a_c = ẋ²/R + β̇, the lateral acceleration is (docs/method.md, "Eq. 4").

    YAW: v·ψ̇, the centripetal v²/R of the kinematic bicycle's yaw (dimensionally sound, drops β̇).
    CG: v·(ψ̇ + β̇), the path-normal acceleration of the centre of gravity, whose velocity points at ψ + β.
    EQ4_SLIP: v·ψ̇ + β̇ with β̇ the rate of Eq. 2's β in rad/s, added as Eq. 4 literally reads.
    EQ4_YAW: v·ψ̇ + ψ̇, Eq. 4's β̇ read as the text names it, "the yaw rate" (rad/s).
    """

    YAW = "yaw"
    CG = "cg"
    EQ4_SLIP = "eq4_slip"
    EQ4_YAW = "eq4_yaw"


class SpeedLaw(enum.Enum):
    """How the ego's speed is set (``[controller] speed_law``; docs/method.md, "Speed laws").

    CONSTANT: the paper's: the scenario's speed, held; no limits (today's runs, untouched).
    FREE_DISTANCE: at most sqrt(2 a_brake d_free), d_free the lidar's free distance along the chosen heading.
    FOLLOW: the Intelligent Driver Model toward the nearest vehicle in the ego's corridor.
    """

    CONSTANT = "constant"
    FREE_DISTANCE = "free_distance"
    FOLLOW = "follow"
