"""The batch on a Dask cluster on loopback: the local batch's runs.csv, and a worker that dies."""

import csv

import pytest
from conftest import BATCH_ARGS, NETWORK_DIR
from fault_hook import with_fault

from odgpf_sumo.batch.tasks import Fault, FaultMode
from odgpf_sumo.cli.main import main

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


@pytest.fixture(scope="module")
def cluster():
    """A scheduler and two worker processes with two threads each, on 127.0.0.1."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=2, processes=True, host="127.0.0.1",
                                  dashboard_address=None, silence_logs=40) as c:
        yield c


def test_dask_cluster_gives_the_same_runs_csv(cluster, reference_batch, tmp_path):
    # two threads per worker: the process lock keeps one libsumo simulation running per process
    out = tmp_path / "dask"
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--scheduler", cluster.scheduler_address, "--out", str(out)]) == 0
    assert (out / "runs.csv").read_bytes() == (reference_batch / "runs.csv").read_bytes()
    assert (out / "comparison.csv").read_bytes() == (reference_batch / "comparison.csv").read_bytes()


def test_a_dying_simulation_fails_only_its_run_and_the_workers_live_on(cluster, reference_batch, tmp_path,
                                                                       monkeypatch):
    workers = set(cluster.scheduler.workers)
    with_fault(monkeypatch, Fault(0, "parabola", FaultMode.EXIT))
    out = tmp_path / "dask-fault"
    assert main([str(NETWORK_DIR), *BATCH_ARGS, "--scheduler", cluster.scheduler_address, "--out", str(out)]) == 0
    with open(out / "runs.csv", newline="") as f:
        rows = {r["run_id"]: r for r in csv.DictReader(f)}
    with open(reference_batch / "runs.csv", newline="") as f:
        reference = {r["run_id"]: r for r in csv.DictReader(f)}
    assert rows.pop("s0-parabola")["error"] == "worker process died (exit status 17)"  # as in a local batch
    reference.pop("s0-parabola")
    assert rows == reference
    assert set(cluster.scheduler.workers) == workers  # no Dask worker was lost
