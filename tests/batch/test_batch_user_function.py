"""A user's attractive function in batches: local workers and Dask import it by reference, compared with linear."""

from __future__ import annotations

import sys
import textwrap

import pytest

import odgpf_sumo
from odgpf_sumo.errors import UserError

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

MODULE = "batch_user_steep"
SOURCE = """
import numpy as np

def steep(delta_deg):
    return 3.6 * np.asarray(delta_deg)
"""
BATCH = dict(seeds=range(0, 2), traffic=30, functions=["linear", f"{MODULE}:steep"],
             overrides={"scenario": {"goal_distance_m": 30.0}, "traffic": {"warmup_s": 60.0}}, figures=False)
"""2 seeds x (linear, steep) in about 30 vehicles, a short goal and warm-up."""


@pytest.fixture(scope="module")
def user_module(tmp_path_factory):
    folder = tmp_path_factory.mktemp("user_module")
    (folder / f"{MODULE}.py").write_text(textwrap.dedent(SOURCE))
    sys.path.insert(0, str(folder))
    yield folder
    sys.path.remove(str(folder))
    sys.modules.pop(MODULE, None)


@pytest.fixture(scope="module")
def local_batch(user_module, tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "batch"
    return odgpf_sumo.run_batch("square_crossroad", workers=2, out=out, **BATCH)


def test_two_local_workers_run_it_and_compare_it_with_linear(local_batch):
    runs = local_batch.runs
    assert local_batch.complete and local_batch.failures == 0
    assert list(runs["run_id"]) == ["s0-linear", "s0-steep", "s1-linear", "s1-steep"]
    assert set(runs["status"]) == {"ok"}
    comparison = local_batch.comparison
    assert list(comparison["function"]) == ["linear", "steep"]
    assert comparison["min_gap_m_pairs_vs_linear"].tolist()[1] == 2
    assert local_batch.config.run.functions == ("linear", f"{MODULE}:steep")
    # the workers ran the user's function: its run is the one a single run in this process gives
    single = odgpf_sumo.run_scenario("square_crossroad", functions=[f"{MODULE}:steep"], seed=0, traffic=30,
                                     overrides=BATCH["overrides"])
    steep = runs[runs["run_id"] == "s0-steep"].iloc[0]
    assert steep["min_gap_m"] == single.summary["min_gap_m"][0]
    assert steep["steps"] == single.summary["steps"][0]


def test_a_changed_module_is_another_batch(local_batch, user_module):
    path = user_module / f"{MODULE}.py"
    original = path.read_text()
    try:
        path.write_text(original + "\n# tuned\n")
        with pytest.raises(UserError, match="different configuration"):
            odgpf_sumo.run_batch("square_crossroad", workers=2, out=local_batch.out, **BATCH)
    finally:
        path.write_text(original)
    again = odgpf_sumo.run_batch("square_crossroad", workers=2, out=local_batch.out, **BATCH)
    assert again.done_before == 4 and again.complete  # the same batch resumes: nothing to run


def test_a_dask_cluster_imports_it_too(local_batch, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None, silence_logs=40) as cluster:
        dask = odgpf_sumo.run_batch("square_crossroad", scheduler=cluster.scheduler_address, out=tmp_path / "dask",
                                    **BATCH)
    assert dask.failures == 0
    assert (dask.out / "runs.csv").read_bytes() == (local_batch.out / "runs.csv").read_bytes()
    assert (dask.out / "comparison.csv").read_bytes() == (local_batch.out / "comparison.csv").read_bytes()
