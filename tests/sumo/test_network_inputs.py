"""Network arguments as users have them: folders, .net.xml(.gz), .sumocfg with routes and additional
files, bundled names; route files as a demand; a begin off the warm-up step grid."""

from __future__ import annotations

import gzip
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import pytest

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.errors import ConfigError, NetworkError
from odgpf_sumo.sumo.launch import sumo_args, sumo_binary
from odgpf_sumo.sumo.network import (
    bundled_networks,
    check_sumo_loads,
    find_network,
    is_lefthand,
    read_network,
    read_road_network,
    resolve_network,
)
from odgpf_sumo.sumo.traffic import Demand, earliest_departure_s, file_demand

NODES = """<nodes>
    <node id="a" x="0" y="0"/> <node id="b" x="300" y="0"/> <node id="c" x="600" y="0"/>
</nodes>"""
EDGES = """<edges>
    <edge id="ab" from="a" to="b" numLanes="2" speed="13.89"/>
    <edge id="bc" from="b" to="c" numLanes="2" speed="13.89"/>
</edges>"""
VTYPES = """<additional>
    <vType id="slowCar" vClass="passenger" maxSpeed="8" color="0,0,255"/>
</additional>"""


def routes(depart: float, vtype: str = "slowCar", vid: str = "v0") -> str:
    return (f'<routes><vehicle id="{vid}" type="{vtype}" depart="{depart}" departLane="0">'
            f'<route edges="ab bc"/></vehicle></routes>')


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """A folder with line.net.xml: two 300 m edges of two lanes, built by netconvert from plain XML."""
    folder = tmp_path_factory.mktemp("line")
    (folder / "line.nod.xml").write_text(NODES)
    (folder / "line.edg.xml").write_text(EDGES)
    subprocess.run([sumo_binary("netconvert"), "-n", str(folder / "line.nod.xml"), "-e", str(folder / "line.edg.xml"),
                    "-o", str(folder / "line.net.xml"), "--no-turnarounds", "true"],
                   check=True, capture_output=True)
    return folder


def gzipped(built: Path, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / "line.net.xml.gz"
    with open(built / "line.net.xml", "rb") as src, gzip.open(target, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return target


def sumocfg(folder: Path, body: str, name: str = "run.sumocfg") -> Path:
    path = folder / name
    path.write_text(f"<configuration>{body}</configuration>")
    return path


# --- folders and network files ------------------------------------------------------------------
def test_a_folder_resolves_to_its_network(built):
    found = resolve_network(built)
    assert found.net_file == (built / "line.net.xml").resolve() and found.net_file.is_absolute()
    assert found.name == built.name and found.folder == built.resolve()
    assert (found.route_files, found.additional_files, found.begin_s) == ((), (), None)
    assert resolve_network(str(built)) == found


def test_a_net_file_resolves_to_itself_and_its_folder_only_with_a_scenario(built, network_dir):
    found = resolve_network(built / "line.net.xml")
    assert found.net_file == (built / "line.net.xml").resolve() and found.name == "line" and found.folder is None
    square = resolve_network(network_dir / "square_crossroad.net.xml")
    assert square.folder == network_dir.resolve() and square.name == "square_crossroad"


@pytest.mark.sumo
def test_a_gzipped_network_is_found_read_and_loaded(built, tmp_path):
    gz = gzipped(built, tmp_path / "packed")
    assert find_network(tmp_path / "packed") == gz
    found = resolve_network(gz)
    assert found.net_file == gz.resolve() and found.name == "line"
    assert resolve_network(tmp_path / "packed").net_file == gz.resolve()
    plain = read_road_network(built / "line.net.xml")
    road = read_road_network(gz)
    assert road.lanes == plain.lanes
    assert {ln.lane_id for ln in road.lanes if not ln.internal} == {"ab_0", "ab_1", "bc_0", "bc_1"}
    assert len(read_network(gz).getEdges()) == 2
    assert is_lefthand(gz) is False
    check_sumo_loads(gz)


def test_the_network_named_after_the_folder_wins_plain_or_gzipped(built, tmp_path):
    folder = tmp_path / "line"
    gz = gzipped(built, folder)
    shutil.copy(built / "line.net.xml", folder / "other.net.xml")
    assert find_network(folder) == gz
    shutil.copy(built / "line.net.xml", folder / "line.net.xml")
    with pytest.raises(NetworkError, match="several network files"):
        find_network(folder)


# --- .sumocfg -----------------------------------------------------------------------------------
def test_a_sumocfg_gives_net_routes_additional_files_and_begin(built, tmp_path):
    (tmp_path / "inputs").mkdir()
    (tmp_path / "inputs" / "types.add.xml").write_text(VTYPES)
    (tmp_path / "inputs" / "a.rou.xml").write_text(routes(57600.2))
    (tmp_path / "inputs" / "b.rou.xml").write_text(routes(57610.0, vid="v1"))
    cfg = sumocfg(tmp_path, f"""<input>
        <net-file value="{built / 'line.net.xml'}"/>
        <route-files value="inputs/a.rou.xml, inputs/b.rou.xml"/>
        <additional-files value="inputs/types.add.xml"/>
      </input><time><begin value="16:00:00"/><end value="58000"/></time>""", name="evening.sumocfg")
    found = resolve_network(cfg)
    assert found.net_file == (built / "line.net.xml").resolve()
    assert found.name == "evening" and found.folder is None
    assert found.route_files == ((tmp_path / "inputs" / "a.rou.xml").resolve(),
                                 (tmp_path / "inputs" / "b.rou.xml").resolve())
    assert found.additional_files == ((tmp_path / "inputs" / "types.add.xml").resolve(),)
    assert found.begin_s == 57600.0


def test_a_sumocfg_takes_sumo_s_short_option_names_and_a_scenario_folder(built, tmp_path):
    shutil.copy(built / "line.net.xml", tmp_path / "line.net.xml")
    (tmp_path / "scenario.toml").write_text("")
    found = resolve_network(sumocfg(tmp_path, '<n value="line.net.xml"/><b value="12.5"/>'))
    assert found.net_file == (tmp_path / "line.net.xml").resolve() and found.begin_s == 12.5
    assert found.folder == tmp_path.resolve() and found.route_files == ()


@pytest.mark.sumo
def test_the_sumocfg_s_run_loads_in_sumo_with_the_vtype_of_its_additional_file(built, tmp_path):
    from odgpf_sumo.sumo.simulation import Simulation

    (tmp_path / "types.add.xml").write_text(VTYPES)
    (tmp_path / "cars.rou.xml").write_text(routes(100.0))
    found = resolve_network(sumocfg(tmp_path, f"""<input><net-file value="{built / 'line.net.xml'}"/>
        <route-files value="cars.rou.xml"/><additional-files value="types.add.xml"/></input>
        <time><begin value="100"/></time>"""))
    # without the additional file SUMO does not know the route file's vType
    bare = subprocess.run([sumo_binary(), *sumo_args(found.net_file, 1.0, 0, route_files=found.route_files,
                                                     begin_s=100.0), "--end", "105"], capture_output=True, text=True)
    assert bare.returncode != 0 and "slowCar" in bare.stderr + bare.stdout
    sim = Simulation()
    try:
        sim.reset(sumo_args(found.net_file, 1.0, 0, route_files=found.route_files,
                            additional_files=found.additional_files, begin_s=found.begin_s))
        sim.step(103.0)
        assert sim.vehicle_ids() == ["v0"]
        assert sim._conn.vehicle.getTypeID("v0") == "slowCar"
    finally:
        sim.close()


# --- bundled networks ---------------------------------------------------------------------------
def test_the_bundled_networks_resolve_by_name():
    bundled = bundled_networks()
    assert {"square_crossroad", "cologne8"} <= set(bundled)
    square = resolve_network("square_crossroad")
    assert square.net_file.is_file() and square.net_file.name == "square_crossroad.net.xml"
    assert square.folder == bundled["square_crossroad"] and (square.folder / "scenario.toml").is_file()
    cologne = resolve_network("cologne8")
    assert cologne.net_file.name == "cologne8.net.xml" and cologne.name == "cologne8"
    assert (cologne.net_file.parent / "LICENSE-CC.pdf").is_file()
    shipped = resolve_network(cologne.net_file.parent / "cologne8.sumocfg")
    assert shipped.begin_s == 25200.0 and [p.name for p in shipped.route_files] == ["cologne8.rou.xml"]


def test_a_path_that_exists_wins_over_a_bundled_name(built, tmp_path, monkeypatch):
    shutil.copytree(built, tmp_path / "cologne8")
    monkeypatch.chdir(tmp_path)
    assert resolve_network("cologne8").net_file == (tmp_path / "cologne8" / "line.net.xml").resolve()


# --- bad inputs ---------------------------------------------------------------------------------
@pytest.mark.parametrize("body, message", [
    ('<input><route-files value="r.rou.xml"/></input>', "names no net-file"),
    ('<input><net-file value="missing.net.xml"/></input>', "does not exist: missing.net.xml"),
    ('<input><net-file value="{net}"/><route-files value="gone.rou.xml"/></input>', "does not exist: gone.rou.xml"),
    ('<input><net-file value="{net}"/><additional-files value="a.xml,gone.add.xml"/></input>', "a.xml"),
    ('<input><net-file value="{net}"/></input><time><begin value="soon"/></time>', "begin is not a time"),
    ('<input><net-file value="{net}"/>', "cannot read"),
])
def test_a_bad_sumocfg_is_one_network_error(built, tmp_path, body, message):
    (tmp_path / "r.rou.xml").write_text(routes(0.0))
    cfg = sumocfg(tmp_path, body.format(net=built / "line.net.xml"))
    with pytest.raises(NetworkError, match=message) as err:
        resolve_network(cfg)
    assert "\n" not in str(err.value)


def test_bad_network_arguments_are_one_network_error(tmp_path):
    (tmp_path / "notes.txt").write_text("hello")
    (tmp_path / "empty").mkdir()
    for spec, message in [(tmp_path / "missing.net.xml", "no such file, folder or bundled network"),
                          ("no_such_network", "bundled networks: .*square_crossroad"),
                          (tmp_path / "notes.txt", "not a network"),
                          (tmp_path / "empty", "no .net.xml or .net.xml.gz file"),
                          ("", "no network given")]:
        with pytest.raises(NetworkError, match=message) as err:
            resolve_network(spec)
        assert "\n" not in str(err.value)


# --- route files as a demand, and the warm-up's begin -------------------------------------------
def test_a_demand_of_several_route_files(built, tmp_path):
    (tmp_path / "types.rou.xml").write_text(VTYPES.replace("additional", "routes"))
    (tmp_path / "late.rou.xml").write_text(routes(500.0))
    (tmp_path / "early.rou.xml").write_text(routes(120.5, vid="v1"))
    files = [tmp_path / "types.rou.xml", tmp_path / "late.rou.xml", tmp_path / "early.rou.xml"]
    assert earliest_departure_s(*files) == 120.5
    demand = file_demand(built / "line.net.xml", files, -1)
    assert demand.begin_s == 120.5 and demand.label == "types.rou.xml,late.rou.xml,early.rou.xml"
    assert demand.route_files == tuple(p.resolve() for p in files) == demand.files_of_seed(3)
    assert demand.route_file == files[0].resolve()
    one = file_demand(built / "line.net.xml", tmp_path / "late.rou.xml", 10.0)
    assert one.route_files == ((tmp_path / "late.rou.xml").resolve(),) and one.begin_s == 10.0
    assert one.label == "late.rou.xml"
    with pytest.raises(ConfigError, match="no vehicle"):
        file_demand(built / "line.net.xml", [tmp_path / "types.rou.xml"], -1)
    with pytest.raises(ConfigError, match="no such route file"):
        file_demand(built / "line.net.xml", [tmp_path / "late.rou.xml", tmp_path / "gone.rou.xml"], -1)
    assert Demand(label="x", begin_s=0.0, net_file=built, route_files=[str(files[1])]).route_files == (files[1],)


def test_the_warm_up_begins_on_its_step_grid():
    from odgpf_sumo.sim.traffic import warmup_begin_s

    assert warmup_begin_s(57600.2, 1.0) == 57600.0
    assert warmup_begin_s(57600.0, 1.0) == 57600.0
    assert warmup_begin_s(25200.0, 1.0) == 25200.0
    assert warmup_begin_s(0.1 + 0.2, 0.1) == 0.3
    assert warmup_begin_s(10.26, 0.05) == 10.25
    assert warmup_begin_s(100.999, 0.5) == 100.5


@pytest.mark.sumo
def test_a_run_in_a_sumocfg_s_traffic_beginning_off_the_step_grid(built, tmp_path):
    """A demand whose earliest departure is 57600.2 s, 1 s warm-up steps, a vType from an additional
    file: the warm-up parks the obstacle (SUMO used to drop it) and the run loads from its state."""
    from odgpf_sumo.sim.driver import RunSetup, run_functions
    from odgpf_sumo.sim.scenario import place_scenario

    (tmp_path / "types.add.xml").write_text(VTYPES)
    (tmp_path / "cars.rou.xml").write_text(routes(57600.2))
    found = resolve_network(sumocfg(tmp_path, f"""<input><net-file value="{built / 'line.net.xml'}"/>
        <route-files value="cars.rou.xml"/><additional-files value="types.add.xml"/></input>"""))
    config = Config()
    config = replace(config, traffic=replace(config.traffic, route_files=tuple(map(str, found.route_files)),
                                             warmup_s=5.0, warmup_step_s=1.0),
                     scenario=replace(config.scenario, max_time_s=20.0))
    demand = file_demand(found.net_file, found.route_files, -1)
    assert demand.begin_s == 57600.2
    placement = place_scenario(read_road_network(found.net_file), config.scenario, config.vehicle)
    setup = RunSetup(found.net_file, placement, config, demand, additional_files=found.additional_files)
    assert (setup.begin_s, setup.warmup_end_s) == (57600.0, 57605.0)
    assert "--begin" in setup.sumo_args(0, 1.0) and "57600.0" in setup.sumo_args(0, 1.0)
    assert str(found.additional_files[0]) in setup.sumo_args(0, 0.05)
    (run,) = run_functions(setup, [AttractiveKind.LINEAR], seed=0)
    assert run.function == "linear" and run.result.timeseries.shape[0] > 0
    assert run.removed_at_start == 0 and run.result.summary.reached_goal
    # the slow car (8 m/s, from 57600.2 s, its vType from the additional file) drives through the whole run
    assert run.mean_vehicles == pytest.approx(1.0)


@pytest.mark.sumo
def test_additional_files_load_on_the_empty_road_too(built, tmp_path):
    from odgpf_sumo.sim.driver import RunSetup, run_functions
    from odgpf_sumo.sim.scenario import place_scenario

    (tmp_path / "types.add.xml").write_text(VTYPES)
    config = replace(Config(), scenario=replace(Config().scenario, max_time_s=20.0))
    net_file = (built / "line.net.xml").resolve()
    placement = place_scenario(read_road_network(net_file), config.scenario, config.vehicle)
    setup = RunSetup(net_file, placement, config, additional_files=(tmp_path / "types.add.xml",))
    args = setup.sumo_args(0, 0.05)
    assert args[args.index("-a") + 1] == str(tmp_path / "types.add.xml")
    (run,) = run_functions(setup, [AttractiveKind.LINEAR], seed=0)
    assert run.result.summary.reached_goal and run.mean_vehicles == pytest.approx(0.0)
    assert "-a" not in RunSetup(net_file, placement, config).sumo_args(0, 0.05)


def test_bundled_networks_are_the_folders_that_hold_a_network(built, tmp_path, monkeypatch):
    from odgpf_sumo.sumo import network

    (tmp_path / "__pycache__").mkdir()
    (tmp_path / "__pycache__" / "x.pyc").write_bytes(b"")
    (tmp_path / "docs").mkdir()
    gzipped(built, tmp_path / "packed")
    shutil.copytree(built, tmp_path / "line")
    monkeypatch.setattr(network, "_bundled_root", lambda: tmp_path)
    assert network.bundled_networks() == {"line": tmp_path / "line", "packed": tmp_path / "packed"}
    assert resolve_network("packed").net_file == (tmp_path / "packed" / "line.net.xml.gz").resolve()
