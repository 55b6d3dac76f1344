"""Batches end to end: outputs, determinism, pairing with single runs, faults, interruption and resume."""

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import BATCH_ARGS, NETWORK_DIR, ROOT

from odgpf_sumo.batch.io import RUN_COLUMNS
from odgpf_sumo.cli.main import main
from odgpf_sumo.config import load_config

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _cli(out: Path, *extra: str, fault: str = "") -> subprocess.Popen:
    """The command line's batch in a subprocess; ``fault`` MODE:SEED:FUNCTION runs it by tests/fault_hook.py."""
    entry = [str(ROOT / "tests" / "fault_hook.py"), fault] if fault else [str(ROOT / "run_scenario.py")]
    cmd = [sys.executable, *entry, str(NETWORK_DIR), *BATCH_ARGS, "--out", str(out), *extra]
    return subprocess.Popen(cmd, cwd=ROOT, env=dict(os.environ), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def _wait_for_rows(out: Path, n: int, process: subprocess.Popen, timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if len(list((out / "journal").glob("s*.json"))) >= n:
            return
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    raise AssertionError(f"no {n} finished runs within {timeout_s} s")


def test_batch_writes_runs_comparison_and_config(reference_batch):
    rows = _rows(reference_batch / "runs.csv")
    assert list(rows[0]) == list(RUN_COLUMNS)
    assert [r["run_id"] for r in rows] == ["s0-linear", "s0-parabola", "s1-linear", "s1-parabola",
                                           "s2-linear", "s2-parabola"]
    assert {r["status"] for r in rows} == {"ok"} and {r["traffic"] for r in rows} == {"100"}
    assert all(50 < float(r["mean_vehicles"]) < 150 for r in rows)
    # seeds 0 and 1 have traffic near the ego at 300 s, seed 2 (under the 2 s lane change) only at 317 s: the
    # warm-up waits that long and no longer, and its run goes on the whole demand (RunSetup.short_demand)
    assert [r["warmup_s"] for r in rows] == ["300.0", "300.0", "300.0", "300.0", "317.0", "317.0"]
    comparison = _rows(reference_batch / "comparison.csv")
    assert [c["function"] for c in comparison] == ["linear", "parabola"]
    assert [c["runs"] for c in comparison] == ["3", "3"] and comparison[1]["min_gap_m_pairs_vs_linear"] == "3"
    config = load_config(reference_batch / "config.toml")
    assert config.traffic.vehicles == 100 and config.simulation.seed == 0


def test_same_batch_on_one_worker_gives_identical_files(reference_batch, tmp_path):
    out = tmp_path / "again"
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--workers", "1", "--out", str(out)]) == 0
    for name in ("runs.csv", "comparison.csv"):
        assert (out / name).read_bytes() == (reference_batch / name).read_bytes(), name
    # config.toml too, but for [provenance]'s command, which is this call's (--workers 1, another --out)
    first, again = ((folder / "config.toml").read_text().split("\ncommand = ") for folder in (reference_batch, out))
    assert again[0] == first[0] and again[1].split("\n", 1)[1] == first[1].split("\n", 1)[1]
    assert "--workers 1" in again[1].split("\n", 1)[0]


def test_a_batch_row_is_the_single_run_of_its_seed(reference_batch, tmp_path):
    out = tmp_path / "single"
    assert main([str(NETWORK_DIR), "--traffic", "100", "--seed", "1", "--functions", "linear,parabola",
                 "--no-figures", "--out", str(out)]) == 0
    batch = {r["function"]: r for r in _rows(reference_batch / "runs.csv") if r["seed"] == "1"}
    for single in _rows(out / "summary.csv"):
        row = batch[single["function"]]
        assert {k: row[k] for k in single if k != "function"} == {k: v for k, v in single.items() if k != "function"}


def test_a_batch_keeps_trajectories_only_when_asked(reference_batch, tmp_path):
    assert not (reference_batch / "trajectories").exists()
    out, single = tmp_path / "kept", tmp_path / "single"
    assert main([str(NETWORK_DIR), "--traffic", "100", "--seed", "1", "--batch", "1", "--functions",
                 "linear,parabola", "--no-figures", "--keep-trajectories", "--workers", "1", "--out", str(out)]) == 0
    assert sorted(p.name for p in (out / "trajectories").iterdir()) == ["s1-linear.csv", "s1-parabola.csv"]
    assert (out / "runs.csv").read_bytes() == b"".join(  # the same rows as without the flag
        line for line in (reference_batch / "runs.csv").read_bytes().splitlines(keepends=True)
        if line.startswith((b"run_id", b"s1-")))
    # each file holds the rows the single run of that seed writes for that function into trajectories.csv
    assert main([str(NETWORK_DIR), "--traffic", "100", "--seed", "1", "--functions", "linear,parabola",
                 "--no-figures", "--out", str(single)]) == 0
    header, *lines = (single / "trajectories.csv").read_text().splitlines(keepends=True)
    for function in ("linear", "parabola"):
        kept = (out / "trajectories" / f"s1-{function}.csv").read_text()
        assert kept == header + "".join(line for line in lines if line.startswith(f"{function},"))
        assert f"\n{function},0.0,ego,ego," in kept and ",traffic," in kept


@pytest.mark.parametrize("mode, seed, function, extra, error", [
    ("exit", 1, "parabola", (), "worker process died (exit status 17)"),
    ("raise", 2, "linear", (), "RuntimeError: fault injected into seed 2, linear"),
    ("hang", 0, "parabola", ("--task-timeout", "8"), "worker process ended: no result within 8 s"),
])
def test_a_failing_run_is_recorded_and_the_rest_finish(reference_batch, tmp_path, mode, seed, function, extra, error):
    out = tmp_path / "faulty"
    process = _cli(out, "--workers", "2", *extra, fault=f"{mode}:{seed}:{function}")
    assert process.wait(timeout=120) == 0, process.communicate()
    reference = {r["run_id"]: r for r in _rows(reference_batch / "runs.csv")}
    rows = _rows(out / "runs.csv")
    failed = [r for r in rows if r["status"] == "failed"]
    assert [(r["run_id"], r["error"]) for r in failed] == [(f"s{seed}-{function}", error)]
    assert all(r["min_gap_m"] == "" for r in failed)
    assert [r for r in rows if r["status"] == "ok"] == [r for k, r in reference.items() if k != failed[0]["run_id"]]
    comparison = {c["function"]: c for c in _rows(out / "comparison.csv")}
    assert comparison[function]["failures"] == "1" and comparison[function]["ok_runs"] == "2"
    # the failed run is kept on a plain rerun, and run again with --retry-failed
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--out", str(out)]) == 0
    assert (out / "runs.csv").read_bytes() != (reference_batch / "runs.csv").read_bytes()
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--out", str(out), "--retry-failed"]) == 0
    assert (out / "runs.csv").read_bytes() == (reference_batch / "runs.csv").read_bytes()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_an_interrupted_batch_resumes_to_the_same_runs_csv(reference_batch, tmp_path, sig):
    out = tmp_path / "interrupted"
    process = _cli(out, "--workers", "1")
    _wait_for_rows(out, 2, process)
    process.send_signal(sig)
    code = process.wait(timeout=60)
    assert code == (130 if sig == signal.SIGINT else -signal.SIGKILL)
    reference_lines = (reference_batch / "runs.csv").read_text().splitlines()
    if (out / "runs.csv").exists():  # never half-written: every line is a whole line of the full file
        partial = (out / "runs.csv").read_text().splitlines()
        assert partial[0] == reference_lines[0] and set(partial[1:]) <= set(reference_lines[1:])
        if sig == signal.SIGINT:
            assert len(partial) - 1 >= 2
    done = len(list((out / "journal").glob("s*.json")))
    assert 2 <= done < 6
    again = _cli(out, "--workers", "2")
    stdout, stderr = again.communicate(timeout=120)
    assert again.returncode == 0, stderr
    assert f"resumed: {done} of 6 runs were already done" in stdout
    assert (out / "runs.csv").read_bytes() == (reference_batch / "runs.csv").read_bytes()
    assert (out / "comparison.csv").read_bytes() == (reference_batch / "comparison.csv").read_bytes()


def test_a_folder_of_another_batch_is_refused(reference_batch, capsys):
    before = (reference_batch / "runs.csv").read_bytes()
    args = [str(NETWORK_DIR), "--traffic", "50", "--batch", "3", "--functions", "linear,parabola",
            "--no-figures", "--out", str(reference_batch)]
    assert main(args) == 2
    assert "different configuration" in capsys.readouterr().err
    assert (reference_batch / "runs.csv").read_bytes() == before


def test_an_unwritable_journal_mid_batch_stops_with_one_error_line_and_a_rerun_completes(
        reference_batch, tmp_path, monkeypatch, capsys):
    # root writes through chmod, so the journal folder refuses writes from the third run on by other means
    import odgpf_sumo.batch.io as batch_io

    out = tmp_path / "unwritable"
    real_write, calls = batch_io.atomic_write_text, []

    def write(path, text):
        calls.append(path)
        if len(calls) > 3:  # the manifest, then two runs
            raise PermissionError(13, "Permission denied", str(path))
        real_write(path, text)

    monkeypatch.setattr(batch_io, "atomic_write_text", write)
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--workers", "2", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"error: cannot write in {out / 'journal'} (Permission denied)")
    assert "2 of 6 runs are recorded" in err and "Traceback" not in err
    monkeypatch.undo()
    reference_lines = (reference_batch / "runs.csv").read_text().splitlines()
    kept = (out / "runs.csv").read_text().splitlines()
    assert kept[0] == reference_lines[0] and len(kept) == 3 and set(kept[1:]) <= set(reference_lines[1:])
    assert len(list((out / "journal").glob("s*.json"))) == 2
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--workers", "2", "--out", str(out)]) == 0
    assert "resumed: 2 of 6 runs were already done" in capsys.readouterr().out
    assert (out / "runs.csv").read_bytes() == (reference_batch / "runs.csv").read_bytes()
