"""Bad traffic and batch options: one 'error:' line, exit status 2, nothing written."""

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.cli.main import main


@pytest.mark.parametrize("args, message", [
    (["--batch", "0", "--traffic", "10"], "--batch"),
    (["--batch", "two", "--traffic", "10"], "--batch"),
    (["--batch", "2"], "--batch needs surrounding traffic"),
    (["--traffic", "-1"], "--traffic"),
    (["--traffic", "ten"], "--traffic"),
    (["--traffic", "10", "--traffic-file", str(NETWORK_DIR / "square_crossroad.net.xml")], "exclude each other"),
    (["--traffic-file", "no/such.rou.xml"], "no such file"),
    (["--warmup", "-5", "--traffic", "10"], "--warmup"),
    (["--warmup", "nan", "--traffic", "10"], "--warmup"),
    (["--workers", "2", "--traffic", "10"], "--workers needs --batch"),
    (["--scheduler", "127.0.0.1:8786", "--traffic", "10"], "--scheduler needs --batch"),
    (["--retry-failed", "--traffic", "10"], "--retry-failed needs --batch"),
    (["--task-timeout", "60", "--traffic", "10"], "--task-timeout needs --batch"),
    (["--keep-trajectories", "--traffic", "10"], "--keep-trajectories needs --batch"),
    (["--batch", "2", "--traffic", "10", "--task-timeout", "0"], "--task-timeout"),
    (["--batch", "2", "--traffic", "10", "--task-timeout", "-3"], "--task-timeout"),
    (["--batch", "2", "--traffic", "10", "--task-timeout", "inf"], "--task-timeout"),
    (["--batch", "2", "--traffic", "10", "--workers", "0"], "--workers"),
    (["--batch", "2", "--traffic", "10", "--workers", "2", "--scheduler", "127.0.0.1:8786"], "exclude each other"),
    (["--batch", "2", "--traffic", "10", "--scheduler", " "], "--scheduler is empty"),
    (["--batch", "2", "--traffic", "10", "--seed", "2147483647"], "exceeds SUMO's largest seed"),
])
def test_bad_batch_options(tmp_path, capsys, args, message):
    out = tmp_path / "out"
    assert main([str(NETWORK_DIR), *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and message in err
    assert not out.exists()


@pytest.mark.sumo
def test_the_fault_hook_is_not_in_the_production_path(tmp_path, monkeypatch):
    # the variable that once set a fault from outside is only a variable now: a batch's spec never has one
    from odgpf_sumo.api.inputs import prepare
    from odgpf_sumo.api.run import batch_request

    monkeypatch.setenv("ODGPF_SUMO_FAULT", "exit:0:linear")
    request = batch_request(prepare(NETWORK_DIR, traffic=10, for_workers=True), range(0, 1), tmp_path / "out")
    assert request.spec.fault is None


@pytest.mark.sumo
def test_an_unreachable_scheduler_is_refused_before_anything_is_written(tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed")
    from odgpf_sumo.batch import dask_executor

    monkeypatch.setattr(dask_executor, "CONNECT_TIMEOUT_S", 1)
    out = tmp_path / "out"
    assert main([str(NETWORK_DIR), "--traffic", "10", "--batch", "1", "--scheduler", "tcp://127.0.0.1:9",
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: cannot reach the Dask scheduler") and err.count("\n") == 1
    assert not out.exists()
