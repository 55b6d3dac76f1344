"""The docs come from the code (issue 21): this fails when a committed output no longer is what the code writes.

* The paper run, done again (figures off, a few seconds), writes the committed docs/figures CSV files: numbers
  equal to 1e-9 (relative or absolute: numpy, numba and SUMO versions may move a last digit), text columns
  exactly, and the same configuration (config.toml but for its comments and [provenance]).
* Every generated block of docs/*.md is what its generator writes from its committed results files
  (tools/regenerate_docs.py's ``blocks``), without running anything.
* docs/regenerated.toml names every committed output in docs/figures and docs/data, with the SHA-256 of the
  file as the regeneration wrote it, and says the tree was clean.

On a failure: ``python tools/regenerate_docs.py`` (``--all`` where a batch's or the sweep's results moved), and
commit the outputs with the change that moved them.
"""

from __future__ import annotations

import hashlib
import importlib.util
import io
import math
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "docs" / "figures"
TOLERANCE = 1e-9


def _regenerate_docs():
    spec = importlib.util.spec_from_file_location("regenerate_docs", ROOT / "tools" / "regenerate_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


REGEN = _regenerate_docs()


def _text(column: pd.Series) -> pd.Series:
    """A column as text, an empty cell as a marker of its own (pandas' string dtype keeps NaN, and NaN != NaN)."""
    return column.astype(object).where(column.notna(), "<empty>").astype(str)


def frame_differences(committed: pd.DataFrame, current: pd.DataFrame, tol: float = TOLERANCE) -> list[str]:
    """What differs between two CSV tables: columns, shape, numbers beyond ``tol`` (relative or absolute; nan
    equals nan), text exactly. Empty when they agree."""
    if list(committed.columns) != list(current.columns):
        return [f"columns differ: {sorted(set(committed.columns) ^ set(current.columns))} (or their order)"]
    if committed.shape != current.shape:
        return [f"shape {committed.shape} != {current.shape}"]
    out = []
    for c in committed.columns:
        a, b = committed[c], current[c]
        if pd.api.types.is_numeric_dtype(a) and pd.api.types.is_numeric_dtype(b) and not pd.api.types.is_bool_dtype(a):
            x, y = a.to_numpy(float), b.to_numpy(float)
            close = np.isclose(x, y, rtol=tol, atol=tol, equal_nan=True)
            if not close.all():
                i = int(np.flatnonzero(~close)[0])
                out.append(f"{c}: {int((~close).sum())} rows differ, first row {i}: "
                           f"{float(x[i])!r} != {float(y[i])!r}")
        else:
            x, y = _text(a), _text(b)
            if not (x == y).all():
                i = int(np.flatnonzero((x != y).to_numpy())[0])
                out.append(f"{c}: row {i}: {a.iloc[i]!r} != {b.iloc[i]!r}")
    return out


def test_frame_differences_by_hand():
    a = pd.DataFrame({"t_s": [0.0, 0.05], "x_m": [1.0, 1e12], "function": ["linear", "linear"], "ok": [True, False]})
    assert frame_differences(a, a.copy()) == []
    b = a.copy()
    b.loc[1, "x_m"] = 1e12 * (1 + 5e-10)  # a last-digits move: within 1e-9 relative
    b.loc[0, "x_m"] = 1.0 + 5e-10  # within 1e-9 absolute
    assert frame_differences(a, b) == []
    b.loc[0, "t_s"] = 2e-9
    assert frame_differences(a, b) == ["t_s: 1 rows differ, first row 0: 0.0 != 2e-09"]
    c = a.copy()
    c.loc[1, "function"] = "parabola"
    assert frame_differences(a, c) == ["function: row 1: 'linear' != 'parabola'"]
    assert frame_differences(a, a.drop(columns="ok"))[0].startswith("columns differ")
    text = pd.DataFrame({"who": ["obstacle", None]})  # a text column with an empty cell (pandas: str dtype)
    assert frame_differences(text, pd.read_csv(io.StringIO("who\nobstacle\n\n"), skip_blank_lines=False)) == []
    assert frame_differences(text, pd.DataFrame({"who": ["obstacle", "traffic"]})) != []
    nan = pd.DataFrame({"v": [math.nan, 1.0]})
    assert frame_differences(nan, nan.copy()) == []
    assert frame_differences(nan, pd.DataFrame({"v": [0.0, 1.0]})) != []


def _config(path: Path) -> dict:
    data = tomllib.loads(path.read_text())
    data.pop("provenance", None)
    return data


@pytest.mark.sumo
def test_the_committed_paper_run_is_what_the_code_writes(tmp_path):
    from odgpf_sumo.cli.main import main

    out = tmp_path / "paper"
    assert main([str(ROOT / "networks" / "square_crossroad"), "--no-figures", "--out", str(out)]) == 0
    for name in ("summary.csv", "timeseries.csv", "trajectories.csv"):
        differences = frame_differences(pd.read_csv(FIGURES / name), pd.read_csv(out / name))
        assert not differences, (f"docs/figures/{name} is not what the code writes ({'; '.join(differences[:5])}): "
                                 "run python tools/regenerate_docs.py and commit docs/")
    assert _config(FIGURES / "config.toml") == _config(out / "config.toml"), \
        "docs/figures/config.toml's configuration is not the code's: run python tools/regenerate_docs.py"


SINGLE_RUNS = [r for r in REGEN.RUNS if r.step == "scenarios"]


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("run", SINGLE_RUNS, ids=lambda r: Path(r.keep).name)
def test_the_committed_scenario_runs_are_what_the_code_writes(run, tmp_path, monkeypatch):
    """The catalogue's single runs (moving obstacles, the two-lane road: what the paper run does not reach),
    against their committed summary.csv in docs/data/scenarios/."""
    from odgpf_sumo.cli.main import main

    monkeypatch.chdir(ROOT)  # the runs' arguments are relative to the repository
    assert main([*run.args, "--out", str(tmp_path / "run")]) == 0
    differences = frame_differences(pd.read_csv(ROOT / run.keep / "summary.csv"),
                                    pd.read_csv(tmp_path / "run" / "summary.csv"))
    assert not differences, f"{run.keep}/summary.csv is not what the code writes: {'; '.join(differences[:5])}"


@pytest.mark.parametrize("block", REGEN.blocks(), ids=lambda b: f"{Path(b.doc).stem}:{b.name}")
def test_every_generated_block_is_what_its_generator_writes(block):
    text = (ROOT / block.doc).read_text()
    found = REGEN.block_text(text, block)
    assert found is not None, f"{block.doc} lost its block {block.begin} ... {block.end}"
    missing = [s for s in block.sources if not (ROOT / s).is_file()]
    assert not missing, (f"{block.doc} {block.begin}: its results files are not in the repository ({missing[0]}, "
                         f"...): python tools/regenerate_docs.py --all")
    assert found == block.render(), (f"{block.doc}'s block {block.begin} differs from what its generator writes "
                                     "from the committed results: python tools/regenerate_docs.py --only blocks")


def test_every_block_marker_of_the_docs_is_known():
    """A new generated block must be added to tools/regenerate_docs.py, so that it is regenerated and checked."""
    known = {(b.doc, b.begin) for b in REGEN.blocks()}
    for doc in sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"]:
        for line in doc.read_text().splitlines():
            if line.startswith("<!-- BEGIN"):
                assert (str(doc.relative_to(ROOT)), line.strip()) in known, f"{doc.name}: {line} is not regenerated"


def test_every_batch_table_not_made_at_head_says_its_commit_above_it():
    """The 50-seed batches are not rerun by the fast default: a page showing one made by older code must name,
    in the paragraph above its block, the commit its config.toml's [provenance] records (and how to rerun)."""
    batch_blocks = [b for b in REGEN.blocks() if any(s.startswith(r.keep + "/") for r in REGEN.RUNS if r.batch
                                                       for s in b.sources)]
    assert len(batch_blocks) == 17  # six scenario batches, road boundaries' block with two, issue 18's six, 19's four
    for b in batch_blocks:
        commits = {REGEN.made_at(r.keep) for r in REGEN.RUNS if r.batch and any(s.startswith(r.keep + "/")
                                                                                for s in b.sources)}
        above = (ROOT / b.doc).read_text().split(b.begin, 1)[0].rstrip().rsplit("\n\n", 1)[-1]
        for commit in commits:
            assert commit and commit in above and "--all" in above, f"{b.doc} {b.begin}: say it was made at {commit}"


MANIFEST = tomllib.loads(REGEN.MANIFEST.read_text()) if REGEN.MANIFEST.is_file() else {}


def test_every_committed_output_is_in_the_manifest_as_written():
    outputs = {str(p.relative_to(ROOT)) for folder in ("docs/figures", "docs/data") for p in (ROOT / folder).rglob("*")
               if p.is_file()} | {REGEN.SENSITIVITY_CSV}
    unmade = sorted(outputs - set(MANIFEST) - set(REGEN.NOT_MADE))
    assert not unmade, f"committed outputs nothing regenerates: {unmade} (add them to tools/regenerate_docs.py)"
    for path, entry in MANIFEST.items():
        assert (ROOT / path).is_file(), f"docs/regenerated.toml names {path}, which is gone"
        digest = hashlib.sha256((ROOT / path).read_bytes()).hexdigest()
        assert digest == entry["sha256"], (f"{path} is not the file tools/regenerate_docs.py wrote (edited by hand, "
                                           "or copied from elsewhere): regenerate it")


def test_the_outputs_come_from_a_clean_tree():
    dirty = sorted(p for p, e in MANIFEST.items() if not e["tree_clean"] or e["git_commit"].endswith("+dirty"))
    assert not dirty, f"made from a tree with uncommitted changes: {dirty[:5]}"
    provenance = tomllib.loads((FIGURES / "config.toml").read_text())["provenance"]
    assert provenance.get("tree_clean") is True and not provenance["git_commit"].endswith("+dirty")
