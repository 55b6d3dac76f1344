"""The network argument (a bundled name, a .net.xml, a .sumocfg) and --additional, through the command line."""

from __future__ import annotations

import tomllib

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.cli.main import main

VTYPES = '<additional>\n    <vType id="slow" maxSpeed="5"/>\n</additional>\n'
REJECTED = '<additional>\n    <busStop id="b" lane="no_such_lane_0" startPos="1" endPos="5"/>\n</additional>\n'
ROUTES = ('<routes>\n    <vehicle id="v0" depart="5" type="slow"><route edges="n1_2_to_n2_2"/></vehicle>\n'
          '</routes>\n')
SHORT = ["--functions", "linear", "--goal-distance", "30", "--no-figures"]


def config_of(out):
    return tomllib.loads((out / "config.toml").read_text())


@pytest.mark.sumo
def test_additional_files_are_recorded_and_repeated(tmp_path, capsys):
    (tmp_path / "types.add.xml").write_text(VTYPES)
    out = tmp_path / "a"
    assert main(["square_crossroad", *SHORT, "--additional", str(tmp_path / "types.add.xml"), "--out", str(out)]) == 0
    recorded = config_of(out)["simulation"]["additional_files"]
    assert recorded == [str((tmp_path / "types.add.xml").resolve())]
    again = tmp_path / "b"
    assert main(["square_crossroad", "--config", str(out / "config.toml"), "--no-figures", "--out", str(again)]) == 0
    assert config_of(again)["simulation"]["additional_files"] == recorded
    assert config_of(again)["run"]["functions"] == ["linear"]
    assert (again / "summary.csv").read_bytes() == (out / "summary.csv").read_bytes()


@pytest.mark.parametrize("content, fragment", [(None, "--additional: no such file"),
                                               (REJECTED, "SUMO cannot load")])
def test_a_bad_additional_file_is_one_error_line(tmp_path, capsys, content, fragment):
    path = tmp_path / "x.add.xml"
    if content is not None:
        path.write_text(content)
    out = tmp_path / "out"
    assert main(["square_crossroad", *SHORT, "--additional", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and fragment in err
    assert not out.exists()


@pytest.mark.sumo
def test_a_sumocfg_brings_its_demand_begin_and_additional_files(tmp_path):
    (tmp_path / "types.add.xml").write_text(VTYPES)
    (tmp_path / "cars.rou.xml").write_text(ROUTES)
    cfg = tmp_path / "run.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NETWORK_DIR / "square_crossroad.net.xml"}"/>'
                   '<route-files value="cars.rou.xml"/><additional-files value="types.add.xml"/></input>'
                   '<time><begin value="2"/></time></configuration>')
    out = tmp_path / "out"
    assert main([str(cfg), *SHORT, "--warmup", "20", "--out", str(out)]) == 0
    config = config_of(out)
    assert config["traffic"]["route_files"] == [str((tmp_path / "cars.rou.xml").resolve())]
    assert config["traffic"]["begin_s"] == 2.0
    assert config["simulation"]["additional_files"] == [str((tmp_path / "types.add.xml").resolve())]
    # the .sumocfg's folder has no scenario.toml: the placement is automatic, and the run happened
    assert config["scenario"]["lane"]
    assert (out / "summary.csv").is_file()
