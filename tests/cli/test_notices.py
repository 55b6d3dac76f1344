"""A bad input prints its one error line alone: what the command would say before its run (the placement's
line and warnings, a configuration's provenance warning) is held until the inputs are checked (issue 22)."""

import re
import warnings

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.cli.main import Notices, main
from odgpf_sumo.version import ProvenanceWarning


def test_notices_are_held_in_order_until_released_then_said_at_once(capsys):
    notices = Notices()
    notices.say("placed on lane a")
    notices.warn("lane a is short")
    with notices.capture():
        warnings.warn("written by other code", ProvenanceWarning)
    assert capsys.readouterr() == ("", "")  # nothing yet: the inputs are not checked
    notices.release()
    assert capsys.readouterr() == ("placed on lane a\n", "warning: lane a is short\nwarning: written by other code\n")
    notices.warn("after the start")
    assert capsys.readouterr().err == "warning: after the start\n"


def test_dropped_notices_are_never_said(capsys):
    notices = Notices()
    notices.warn("the placement's warning")
    del notices
    assert capsys.readouterr() == ("", "")


def _zero_speed_network(tmp_path):
    """square_crossroad with every lane's speed 0: SUMO loads it, but duarouter routes no trip on it."""
    folder = tmp_path / "zero"
    folder.mkdir()
    text = (NETWORK_DIR / "square_crossroad.net.xml").read_text()
    zero, n = re.subn(r'speed="[0-9.]+"', 'speed="0.00"', text)
    assert n > 100
    (folder / "zero.net.xml").write_text(zero)
    (folder / "scenario.toml").write_text((NETWORK_DIR / "scenario.toml").read_text())
    return folder


@pytest.mark.sumo
@pytest.mark.parametrize("batch", [(), ("--batch", "2")], ids=["single", "batch"])
def test_a_zero_speed_network_in_traffic_prints_one_error_line_and_no_warning(tmp_path, capsys, batch):
    # slow_lead does not fit the folder's lane: the placement has a line and a warning to say, and would say
    # them before the demand's calibration found that no trip can be routed
    out = tmp_path / "out"
    code = main([str(_zero_speed_network(tmp_path)), "--scenario", "slow_lead", "--traffic", "5", *batch,
                 "--out", str(out)])
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out == ""
    assert captured.err.count("\n") == 1 and captured.err.startswith("error: randomTrips failed")
    assert "duarouter wrote no sample.rou.xml" in captured.err and "warning" not in captured.err
    assert not out.exists()


@pytest.mark.sumo
def test_a_run_that_proceeds_says_the_placement_first(tmp_path, capsys):
    out = tmp_path / "out"
    assert main([str(NETWORK_DIR), "--scenario", "slow_lead", "--functions", "linear", "--no-figures",
                 "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert captured.out.startswith("the folder's lane does not hold it (see the warning): the scenario goes on")
    assert captured.out.index("the scenario goes on") < captured.out.index("linear: reached_goal=")
    assert captured.err.startswith("warning: lane n1_2_to_n2_2_3 cannot hold this scenario's manoeuvre")
