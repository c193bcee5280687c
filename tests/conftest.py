"""Shared test fixtures."""

import os
import sys

import pytest

os.environ.setdefault("OPENMDAO_REPORTS", "0")


@pytest.fixture
def write_yaml(tmp_path):
    """Write a YAML text to a file in a temporary folder and return its path."""

    def write(text: str, name: str = "definition.yaml"):
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path

    return write


@pytest.fixture
def demo_study(tmp_path, monkeypatch):
    """``demo_study(init_py, run_py)``: an installed study package ``demo_study_package`` (README
    title "A demonstration study") with ``__init__.py`` and ``run.py`` as given, registered as the
    ``demo_study`` entry point of a distribution on ``sys.path``, as a third party would ship one."""

    def make(init_py: str, run_py: str):
        site = tmp_path / "site"
        package = site / "demo_study_package"
        package.mkdir(parents=True)
        (package / "__init__.py").write_text(init_py)
        (package / "README.md").write_text("# A demonstration study\n")
        (package / "run.py").write_text(run_py)
        metadata = site / "demo_study-1.0.dist-info"
        metadata.mkdir()
        (metadata / "METADATA").write_text("Metadata-Version: 2.1\nName: demo-study\nVersion: 1.0\n")
        (metadata / "entry_points.txt").write_text("[mdo_rotor.studies]\ndemo_study = demo_study_package\n")
        monkeypatch.syspath_prepend(str(site))
        return package

    yield make
    for name in [name for name in sys.modules if name.split(".")[0] == "demo_study_package"]:
        del sys.modules[name]                   # the next test's package is another one
