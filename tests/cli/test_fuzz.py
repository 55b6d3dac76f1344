"""The bad-input contract, fuzzed (issue 13; README, "Bad input").

Every invocation here must end with exit status 0 or 2; with 2, stderr holds exactly one line, starting
``error: ``, and the output folder gets no new file; never a traceback. Most cases are bad on purpose:
random flags and values, mutated TOML (byte flips, truncation, UTF-16, latin-1, gzip, wrong types,
unknown keys, huge values), mutated networks and route files, bad output folders. A case that turns out
valid runs fast (``--functions linear --no-figures --goal-distance 25``) and must exit 0.

The bulk runs in-process through ``odgpf_sumo.cli.main.main(argv)``; a few cases run as real
subprocesses. ``ODGPF_FUZZ_CASES=N`` runs N cases per strategy instead of the defaults.
"""

from __future__ import annotations

import contextlib
import gzip
import io
import os
import random
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from odgpf_sumo.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
NETWORK = ROOT / "networks" / "square_crossroad"
FAST = ["--functions", "linear", "--no-figures", "--goal-distance", "25"]
CASES = int(os.environ.get("ODGPF_FUZZ_CASES", "0"))


def cases(default: int) -> int:
    return CASES or default


def _files(folder: Path) -> set[Path]:
    return {p for p in folder.rglob("*")} if folder.exists() else set()


def fast(extra: list[str]) -> list[str]:
    """FAST without the flags that ``extra`` sets itself."""
    out, skip = [], False
    for i, arg in enumerate(FAST):
        if skip:
            skip = False
            continue
        if arg in extra:
            skip = arg != "--no-figures"
            continue
        out.append(arg)
    return out


def check_contract(argv: list[str], out: Path | None, watch: Path | None = None) -> tuple[int, str]:
    """Run the CLI in-process; assert the contract; (status, stderr)."""
    watch = watch if watch is not None else out
    before = _files(watch) if watch is not None else set()
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        try:
            status = main(argv)
        except SystemExit as exc:  # --help, --version
            status = exc.code if isinstance(exc.code, int) else 0
    err = stderr.getvalue()
    assert "Traceback" not in err, f"{argv}: {err}"
    assert status in (0, 2), f"{argv} -> {status}: {err}"
    if status == 2:
        lines = err.splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), f"{argv}: {err!r}"
        if watch is not None:
            assert _files(watch) == before, f"{argv} wrote {_files(watch) - before}"
    return status, err


@pytest.fixture(scope="module")
def net(tmp_path_factory) -> Path:
    """A copy of square_crossroad: its network and its scenario.toml."""
    folder = tmp_path_factory.mktemp("fuzz") / "net"
    folder.mkdir()
    for name in ("square_crossroad.net.xml", "scenario.toml"):
        shutil.copy(NETWORK / name, folder)
    return folder


@pytest.fixture(scope="module")
def work(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzzwork")


_counter = [0]


def fresh(work: Path, stem: str) -> Path:
    _counter[0] += 1
    return work / f"{stem}{_counter[0]}"


# --- random flags and values ------------------------------------------------------------------------
NUMBERS = st.one_of(
    st.sampled_from(["0", "-1", "1e308", "-1e308", "nan", "inf", "-inf", "1e-300", "9" * 400, "2e9", "0x10",
                     "", " ", "1_000", "3.5", "1e20", "4294967296", "abc", "\x00", "1\n2"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(2**70), max_value=2**70).map(str),
)
VALUED = ["--obstacle-distance", "--obstacle-offset", "--goal-distance", "--speed", "--seed", "--traffic",
          "--warmup", "--lateral-resolution", "--batch", "--workers", "--task-timeout", "--gui-delay",
          "--gui-window", "--gui-screenshot-every"]
WORDS = st.one_of(st.sampled_from(["", "all", "linear,", ",", "nosuch", "os:path", "linear,linear", "mymod:f",
                                   "global", "nearest_local", "x" * 300, "a\nb", "tls://127.0.0.1:1",
                                   "ucx://127.0.0.1:1", "tcp://127.0.0.1:1", "127.0.0.1:99999", "scenario.toml"]),
                  st.text(max_size=12))
TEXT_FLAGS = ["--functions", "--minimum-rule", "--scenario", "--additional", "--traffic-file", "--scheduler",
              "--config", "--network-x"]
SWITCHES = ["--road-boundaries", "--require-fit", "--no-figures", "--retry-failed", "--gui", "--traci",
            "--fcd", "--overwrite", "--keep-trajectories", "--unknown-flag", "-x"]


@st.composite
def bad_args(draw):
    argv = []
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.integers(0, 2))
        if kind == 0:
            argv += [draw(st.sampled_from(VALUED)), draw(NUMBERS)]
        elif kind == 1:
            argv += [draw(st.sampled_from(TEXT_FLAGS)), draw(WORDS)]
        else:
            argv.append(draw(st.sampled_from(SWITCHES)))
    return argv


@settings(max_examples=cases(150), deadline=None, suppress_health_check=list(HealthCheck), database=None)
@given(extra=bad_args())
def test_random_flags_keep_the_contract(net, work, extra):
    out = fresh(work, "flags")
    # the bad flag goes first, so that the valid ones cannot mask it; the run is short when it turns out valid
    argv = [str(net), *extra, "--out", str(out), *fast(extra)]
    status, _ = check_contract(argv, out)
    if status == 0:
        assert (out / "summary.csv").is_file()


# --- mutated configuration files --------------------------------------------------------------------
SCHEMA_KEYS = {
    "scenario": ["lane", "ego_start_m", "goal_distance_m", "speed_mps", "max_time_s", "goal_tolerance_m",
                 "obstacle_distance_m", "obstacle_offset_m", "require_fit"],
    "vehicle": ["wheelbase_m", "length_m", "width_m", "max_steer_deg", "cog_height_m"],
    "lidar": ["resolution_deg", "range_m", "fov_deg", "cluster_gap_m"],
    "field": ["resolution_deg", "window_deg", "gamma_exponential", "minimum_rule", "width_margin"],
    "controller": ["heading_time_constant_s", "lookahead_m"],
    "simulation": ["step_length_s", "seed", "additional_files", "lateral_resolution_m"],
    "traffic": ["vehicles", "route_files", "route_file", "warmup_s", "warmup_step_s", "begin_s", "warmup_max_s"],
    "run": ["functions"],
    "nosuchsection": ["x"],
}
TOML_VALUES = st.sampled_from([
    "1e308", "-1e308", "1e-7", "1e-300", "0", "-1", "inf", "nan", "4611686018427387904", "9" * 30, '"text"', '""',
    '"a\\nb_0"', '"ab\\u0000c"', '"nolane"', "true", "[1, 2]", "[]", '["linear"]', "{x = 1}", '"sw_0"',
    '"n1_2_to_n2_2_3"', '":n2_2_0_0"', "1e20", "1e6", "2.5",
])


@st.composite
def toml_edits(draw):
    lines = []
    for _ in range(draw(st.integers(1, 3))):
        section = draw(st.sampled_from(sorted(SCHEMA_KEYS)))
        key = draw(st.one_of(st.sampled_from(SCHEMA_KEYS[section]), st.just("unknown_key"), st.just("a\nb")))
        lines.append((section, key, draw(TOML_VALUES)))
    return lines


def _toml(edits) -> str:
    by_section: dict[str, list[str]] = {}
    for section, key, value in edits:
        by_section.setdefault(section, []).append(f'"{key}" = {value}' if "\n" in key else f"{key} = {value}")
    return "".join(f"[{s}]\n" + "\n".join(dict.fromkeys(v)) + "\n" for s, v in by_section.items())


@settings(max_examples=cases(120), deadline=None, suppress_health_check=list(HealthCheck), database=None)
@given(edits=toml_edits())
def test_wrong_types_unknown_keys_and_huge_values_keep_the_contract(net, work, edits):
    config = fresh(work, "edit") .with_suffix(".toml")
    config.write_text(_toml(edits))
    out = fresh(work, "edits")
    check_contract([str(net), "--config", str(config), *FAST, "--out", str(out)], out)


def _mutations(data: bytes, rng: random.Random) -> bytes:
    """One of: byte flips, a truncation, a foreign encoding, gzip, a deleted or duplicated slice."""
    how = rng.randrange(7)
    if how == 0:
        b = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if how == 1:
        return data[:rng.randrange(len(data))]
    if how == 2:
        return data.decode().encode(rng.choice(["utf-16", "utf-16-be", "utf-32"]))
    if how == 3:
        return data.decode().replace("#", "# é ü ", 1).encode("latin-1")
    if how == 4:
        return gzip.compress(data)
    i, j = sorted(rng.randrange(len(data)) for _ in range(2))
    return data[:i] + data[j:] if how == 5 else data[:j] + data[i:j] + data[j:]


@settings(max_examples=cases(80), deadline=None, suppress_health_check=list(HealthCheck), database=None)
@given(seed=st.integers(0, 2**32 - 1), which=st.sampled_from(["scenario.toml", "config"]))
def test_mutated_toml_files_keep_the_contract(net, work, seed, which):
    rng = random.Random(seed)
    data = _mutations((NETWORK / "scenario.toml").read_bytes(), rng)
    out = fresh(work, "mut")
    if which == "config":
        config = fresh(work, "mut").with_suffix(".toml")
        config.write_bytes(data)
        argv = [str(net), "--config", str(config), *FAST, "--out", str(out)]
    else:
        folder = fresh(work, "netmut")
        folder.mkdir()
        os.symlink(net / "square_crossroad.net.xml", folder / "square_crossroad.net.xml")
        (folder / "scenario.toml").write_bytes(data)
        argv = [str(folder), *FAST, "--out", str(out)]
    check_contract(argv, out)


# --- output folders ---------------------------------------------------------------------------------
def test_bad_output_folders_keep_the_contract(net, work):
    a_file = work / "a_file"
    a_file.write_text("x")
    results = work / "results_of_a_run"
    (results).mkdir()
    (results / "summary.csv").write_text("function\n")
    batch = work / "results_of_a_batch"
    (batch / "journal").mkdir(parents=True)
    for out in [a_file, a_file / "below", work / ("x" * 300), work / "ok" / ("y" * 256) / "z", Path("/proc/nope"),
                Path("/dev/null/x"), results, batch]:
        status, err = check_contract([str(net), *FAST, "--out", str(out)], None, watch=work)
        assert status == 2, (out, err)
    # a batch into a single run's folder, and --overwrite on a batch
    for extra in (["--out", str(results)], ["--out", str(batch), "--overwrite"]):
        status, err = check_contract([str(net), "--traffic", "5", "--batch", "1", *FAST, *extra], None, watch=work)
        assert status == 2, err


# --- networks, route files, SUMO's own refusals (each case loads a network: the slower part) ---------
ROUTES = [
    '<routes><vehicle id="v" depart="0" route="nosuch"/></routes>',
    '<routes><vehicle id="v" depart="-5"><route edges="n1_2_to_n2_2"/></vehicle></routes>',
    '<routes><vehicle id="v" depart="1e30"><route edges="n1_2_to_n2_2"/></vehicle></routes>',
    '<routes><vehicle id="v" depart="0" type="nosuch"><route edges="n1_2_to_n2_2"/></vehicle></routes>',
    '<routes><vehicle id="v" depart="0"><route edges="no_such_edge"/></vehicle></routes>',
    '<routes><vehicle id="v" depart="0"><route edges="n1_2_to_n2_2"/></vehicle',
    "not xml at all",
    "",
]


@pytest.mark.slow
@pytest.mark.parametrize("routes", ROUTES)
def test_bad_route_files_keep_the_contract(net, work, routes):
    route_file = fresh(work, "routes").with_suffix(".rou.xml")
    route_file.write_text(routes)
    out = fresh(work, "routesout")
    status, err = check_contract([str(net), "--traffic-file", str(route_file), *FAST, "--out", str(out)], out)
    assert status == 2


@pytest.mark.slow
@settings(max_examples=cases(25), deadline=None, suppress_health_check=list(HealthCheck), database=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_mutated_networks_keep_the_contract(work, seed):
    rng = random.Random(seed)
    folder = fresh(work, "badnet")
    folder.mkdir()
    data = (NETWORK / "square_crossroad.net.xml").read_bytes()
    (folder / "m.net.xml").write_bytes(_mutations(data, rng) if rng.random() < 0.7 else data)
    (folder / "scenario.toml").write_bytes(_mutations((NETWORK / "scenario.toml").read_bytes(), rng)
                                           if rng.random() < 0.3 else (NETWORK / "scenario.toml").read_bytes())
    out = fresh(work, "badnetout")
    check_contract([str(folder), *FAST, "--out", str(out)], out)


@pytest.mark.slow
@pytest.mark.parametrize("lane", ["abc", "a\nb_0", "n1_2_to_n2_2_3\x00", ":n2_2_0_0", "n1_2_to_n2_2_9", "_", "x_0"])
def test_odd_lane_ids_keep_the_contract(net, work, lane):
    config = fresh(work, "lane").with_suffix(".toml")
    config.write_text(f'[scenario]\nlane = "{lane.encode("unicode_escape").decode()}"\n')
    out = fresh(work, "laneout")
    status, _ = check_contract([str(net), "--config", str(config), *FAST, "--out", str(out)], out)
    assert status == 2


# --- a few real processes: the streams and status as a shell sees them -------------------------------
SUBPROCESS_CASES = [
    ["--speed", "1e308"],
    ["--config", ""],
    ["--scheduler", "tls://127.0.0.1:1", "--traffic", "5", "--batch", "1"],
    ["--scheduler", "tcp://127.0.0.1:1", "--traffic", "5", "--batch", "1"],
    ["--task-timeout", "1e12", "--traffic", "5", "--batch", "1"],
    ["--traffic", "9" * 400],
    ["--functions", "a\nb"],
]


@pytest.mark.slow
@pytest.mark.parametrize("extra", SUBPROCESS_CASES, ids=range(len(SUBPROCESS_CASES)))
def test_real_processes_keep_the_contract(net, work, extra):
    out = fresh(work, "proc")
    proc = subprocess.run([sys.executable, "-m", "odgpf_sumo", str(net), *extra, *fast(extra), "--out", str(out)],
                          capture_output=True, text=True, timeout=60, cwd=work)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert not out.exists()


# --- results files (issue 13, item 3) and provenance (item 4) ---------------------------------------
@pytest.mark.sumo
def test_results_files_respect_the_umask_overwrite_and_provenance(net, work):
    from odgpf_sumo.config import load_config

    out = fresh(work, "files")
    assert main([str(net), *FAST, "--out", str(out)]) == 0
    for path in out.iterdir():
        assert path.stat().st_mode & 0o777 == 0o666 & ~_umask(), path
    (out / "fig07_total_field.png").write_bytes(b"an older run's figure")
    status, err = check_contract([str(net), *FAST, "--out", str(out)], out)
    assert status == 2 and "--overwrite" in err
    assert main([str(net), *FAST, "--out", str(out), "--overwrite"]) == 0
    assert not (out / "fig07_total_field.png").exists()  # --no-figures: the old figure went
    text = (out / "config.toml").read_text()
    assert "[provenance]" in text and "network_sha256 = " in text and "numpy = " in text
    # the command is main()'s own argv, not the host's (here pytest's) command line
    from odgpf_sumo.config.tomlio import read_toml

    command = read_toml(out / "config.toml")["provenance"]["command"]
    import shlex

    from odgpf_sumo.cli.parser import invocation, program_name

    assert command == f"{invocation(program_name())} {shlex.join([str(net), *FAST, '--out', str(out), '--overwrite'])}"
    config = load_config(out / "config.toml")  # read past the table: it repeats the run
    assert config.scenario.goal_distance_m == 25


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask
