"""A batch's input error that would fail every run ends it before the first run: one error line, exit 2,
nothing written (issue 13)."""

from __future__ import annotations

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.cli.main import main

pytestmark = pytest.mark.sumo

VEHICLE = '<vehicle id="{id}" depart="0"{type}><route edges="n0_0_to_n0_1"/></vehicle>'


def _batch(out, *extra):
    return main([str(NETWORK_DIR), *extra, "--batch", "3", "--functions", "linear", "--no-figures", "--warmup", "20",
                 "--out", str(out)])


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and "Traceback" not in err, err
    return err


def test_a_route_file_naming_an_unknown_vtype_ends_the_batch_before_its_first_run(tmp_path, capsys):
    bad = tmp_path / "bad.rou.xml"
    vehicle = VEHICLE.format(id="v0", type=' type="nosuchtype"')
    bad.write_text(f"<routes>{vehicle}</routes>\n")
    out = tmp_path / "out"
    assert _batch(out, "--traffic-file", str(bad)) == 2
    err = _one_error_line(capsys)
    assert "bad.rou.xml" in err and "'nosuchtype'" in err and "not known" in err
    assert not out.exists()


def test_random_traffic_that_sumo_refuses_with_an_additional_file_is_found_up_front(tmp_path, capsys):
    # the random trips are t0, t1, ...: an additional file's vehicle t0 makes SUMO refuse every warm-up, which
    # only the first seed's start (check_first_start) shows before the runs
    clash = tmp_path / "clash.add.xml"
    clash.write_text(f"<additional>{VEHICLE.format(id='t0', type='')}</additional>\n")
    out = tmp_path / "out"
    assert _batch(out, "--traffic", "30", "--additional", str(clash)) == 2
    err = _one_error_line(capsys)
    assert "seed 0's random trips, clash.add.xml (the warm-up)" in err and "'t0' already exists" in err
    assert not out.exists()


def test_a_network_without_random_trips_gives_one_error_line_with_randomtrips_reason(tmp_path, capsys):
    # a 300 m road, and 4 km away a 20 m rail edge: the network's diagonal (4 km) asks for trips whose ends are
    # 1 km apart, which the road cannot give, even with one-edge trips (randomTrips' --allow-fringe, which
    # the demand tries when randomTrips finds no edge to start on)
    import subprocess

    from odgpf_sumo.sumo.launch import sumo_binary

    folder = tmp_path / "net"
    folder.mkdir()
    (folder / "r.nod.xml").write_text('<nodes><node id="w" x="0" y="0"/><node id="e" x="300" y="0"/>'
                                      '<node id="r0" x="0" y="4000"/><node id="r1" x="20" y="4000"/></nodes>')
    (folder / "r.edg.xml").write_text('<edges><edge id="ab" from="w" to="e" numLanes="2" speed="13.9"/>'
                                      '<edge id="ba" from="e" to="w" numLanes="1" speed="13.9"/>'
                                      '<edge id="rail" from="r0" to="r1" speed="30" allow="rail"/></edges>')
    subprocess.run([sumo_binary("netconvert"), "-n", "r.nod.xml", "-e", "r.edg.xml", "-o", "r.net.xml",
                    "--no-turnarounds"], cwd=folder, check=True, capture_output=True)
    out = tmp_path / "out"
    assert main([str(folder), "--traffic", "30", "--batch", "2", "--functions", "linear", "--no-figures",
                 "--goal-distance", "50", "--out", str(out)]) == 2
    lines = capsys.readouterr().err.splitlines()
    assert [ln for ln in lines if not ln.startswith("warning: ")] == [lines[-1]]
    assert lines[-1].startswith("error: randomTrips found no routable trips in ")
    assert "at least 1003 m apart, 0.25 of the network's diagonal, one-edge trips allowed" in lines[-1]
    assert not out.exists()
