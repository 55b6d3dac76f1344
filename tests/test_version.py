"""The code version recorded with every run (runs.csv's code_version, config.toml's [provenance])."""

import warnings
from pathlib import Path

from odgpf_sumo import version


def test_code_version_outside_a_git_checkout_is_the_package_version(monkeypatch):
    monkeypatch.setattr(version, "git_commit", lambda: "")  # an installed copy: no checkout around it
    assert version.code_version() == version.package_version()


def test_code_version_in_a_checkout_names_the_commit(monkeypatch):
    monkeypatch.setattr(version, "git_commit", lambda: "0123456789abcdef0123+dirty")
    assert version.code_version() == f"{version.package_version()}+g0123456789ab.dirty"


def test_an_api_call_is_recorded_as_the_call():
    from odgpf_sumo.api.run import api_call
    from odgpf_sumo.version import provenance

    call = api_call("run_scenario", "networks/x", functions=["linear"], seed=3, traffic=None, fcd=False)
    assert call == "odgpf_sumo.run_scenario('networks/x', functions=['linear'], seed=3)"
    assert provenance(command=call)["command"] == call
    assert provenance(argv=["a", "b c"])["command"] == "a 'b c'"


def test_a_config_written_by_other_code_is_a_provenance_warning(capsys):
    import pytest

    data = {"scenario": {}, "provenance": {"version": "0.0.1", "git_commit": ""}}
    with pytest.warns(version.ProvenanceWarning,
                      match="written by odgpf-sumo 0.0.1 .*; this is " + version.__version__):
        assert version.split_provenance(Path("old.toml"), data) == {"scenario": {}}
    assert capsys.readouterr().err == ""  # a Python warning: the command line says it when the run proceeds
    same = {"provenance": {"version": version.__version__, "git_commit": ""}}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert version.split_provenance(Path("same.toml"), same) == {}


def test_tree_clean_counts_tracked_changes_outside_the_regenerated_folders(tmp_path):
    import subprocess

    def git(*args):
        subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=tmp_path, check=True,
                       capture_output=True)

    git("init", "-q")
    for name in ("code.py", "docs/page.md", "benchmarks/results/r.jsonl"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("one\n")
    git("add", ".")
    git("commit", "-q", "-m", "first")
    clean = version.tree_clean.__wrapped__  # uncached: the tree changes between the calls
    assert clean(tmp_path) is True
    (tmp_path / "docs" / "page.md").write_text("regenerated\n")
    (tmp_path / "benchmarks" / "results" / "r.jsonl").write_text("measured\n")
    (tmp_path / "scratch.txt").write_text("untracked\n")
    assert clean(tmp_path) is True  # only what a regeneration writes, and an untracked file
    (tmp_path / "code.py").write_text("two\n")
    assert clean(tmp_path) is False


def test_tree_clean_is_none_outside_a_checkout(tmp_path):
    assert version.tree_clean.__wrapped__(tmp_path) is None
