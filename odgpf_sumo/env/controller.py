"""A policy of the environment as a user controller (core.control), for single runs, paired batches and Dask.

A policy trained through ``AvoidanceEnv`` maps the environment's observation (``env.spaces.observe``) to an
action in [-1, 1]^2. ``policy_controller(policy)`` wraps it as a controller class that the seam drives: each
step it builds the same observation from the seam's ``Observation`` and maps the action to the same
``Command`` (``env.spaces.to_command``). So in a module of yours::

    def act(observation: dict) -> numpy.ndarray: ...          # the trained policy, saved as a callable
    Trained = policy_controller(act, name="trained")

and ``--controller mymodule:Trained`` (or ``controllers=["mymodule:Trained"]``) runs it beside the ODG-PF
functions, paired with linear seed by seed, as any user controller (docs/api.md, "Your own controller").
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from odgpf_sumo.core.bicycle import Command
from odgpf_sumo.core.control import ControlContext, Observation
from odgpf_sumo.env.spaces import ActionLimits, observe, to_command

Policy = Callable[[dict[str, np.ndarray]], np.ndarray]
"""The environment's observation (a dict of arrays) -> an action (steering, acceleration) in [-1, 1]."""


class PolicyController:
    """The seam's controller of ``policy`` (a class attribute: ``policy_controller`` sets it)."""

    policy: Policy
    """The policy (``policy_controller`` sets it on the class it makes)."""
    name = "policy"

    def reset(self, context: ControlContext) -> None:
        self.goal_line_m = context.goal_line_m
        self.limits = ActionLimits.of(context.config.vehicle)

    def step(self, observation: Observation) -> Command:
        return to_command(self.policy(observe(observation, self.goal_line_m)), self.limits)


def policy_controller(policy: Policy, name: str = "policy") -> type[PolicyController]:
    """A controller class for ``policy``, labelled ``name`` in the CSV files; name it by reference
    (``module:attr``) where it is assigned to a module attribute."""
    if not callable(policy):
        raise TypeError(f"policy must be callable (observation dict -> action), got {type(policy).__name__}")
    return type(f"{name}_controller", (PolicyController,), {"policy": staticmethod(policy), "name": name})


__all__ = ["Policy", "PolicyController", "policy_controller"]
