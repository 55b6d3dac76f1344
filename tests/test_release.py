"""The habits of a released tool: one version (odgpf_sumo/version.py) that pyproject.toml, CITATION.cff,
CHANGELOG.md, --version and [provenance] all show; a LICENSE that matches pyproject's."""

import re
import tomllib

from conftest import ROOT

from odgpf_sumo import version


def test_pyproject_reads_the_version_from_version_py():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "version" not in project["project"] and "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "odgpf_sumo.version.__version__"}


def test_setuptools_finds_the_same_version():
    from setuptools.config.pyprojecttoml import read_configuration

    config = read_configuration(ROOT / "pyproject.toml", expand=True)
    assert config["project"]["version"] == version.__version__


def test_the_version_is_semantic_and_shown_everywhere():
    assert re.fullmatch(r"\d+\.\d+\.\d+", version.__version__)
    import odgpf_sumo

    assert odgpf_sumo.__version__ == version.__version__ == version.package_version()
    assert version.provenance()["version"] == version.__version__  # a checkout records it too, not "unknown"


def test_citation_cff_names_this_version():
    text = (ROOT / "CITATION.cff").read_text()
    assert re.search(r"^cff-version: 1\.2\.0$", text, re.M)
    assert re.findall(r'^version: "?([^"\n]+)"?$', text, re.M) == [version.__version__]
    assert "Modified Attractive Equations of Gaussian" in text and "10.1155/2018/5041401" in text


def test_changelog_has_this_version_as_its_latest_release():
    releases = re.findall(r"^## \[([^\]]+)\]", (ROOT / "CHANGELOG.md").read_text(), re.M)
    assert releases[0] == "Unreleased" and releases[1] == version.__version__
    assert releases[-1] == "0.1.0"


def test_the_license_is_mit_as_pyproject_says():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    text = (ROOT / "LICENSE").read_text()
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    assert text.startswith("MIT License\n\nCopyright (c) 2026 the odgpf-sumo authors\n")
