"""SUMO's command line: the sublane model only when asked for, so that today's command lines stay the same."""

from pathlib import Path

import pytest

from odgpf_sumo.sumo.launch import sumo_args
from odgpf_sumo.sumo.simulation import Simulation

NET = Path("square_crossroad.net.xml")


def test_the_sublane_model_is_off_unless_a_lateral_resolution_is_given():
    assert sumo_args(NET, 0.05, 0) == sumo_args(NET, 0.05, 0, lateral_resolution_m=0.0)
    assert "--lateral-resolution" not in sumo_args(NET, 0.05, 0)
    args = sumo_args(NET, 0.05, 0, lateral_resolution_m=0.8)
    assert args[args.index("--lateral-resolution") + 1] == "0.8"


@pytest.mark.sumo
def test_sumo_runs_the_sublane_model_and_a_load_without_it_ends_it(network_dir):
    net = network_dir / "square_crossroad.net.xml"
    sim = Simulation()
    try:
        conn = sim.reset(sumo_args(net, 0.05, 0, lateral_resolution_m=0.8)).raw
        assert float(conn.simulation.getOption("lateral-resolution")) == 0.8
        sim.reset(sumo_args(net, 0.05, 0))
        assert float(conn.simulation.getOption("lateral-resolution")) < 0  # SUMO's default: off
    finally:
        sim.close()
