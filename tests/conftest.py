"""Shared test fixtures."""

import os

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
    """``demo_study(run_py)``: a study folder ``demo_study`` (README title "A demonstration
    study") whose ``run.py`` is ``run_py``, in a studies folder the command looks in."""
    from mdo_rotor.commands import study

    def make(run_py: str):
        folder = tmp_path / "studies" / "demo_study"
        folder.mkdir(parents=True)
        (folder / "README.md").write_text("# A demonstration study\n")
        (folder / "run.py").write_text(run_py)
        monkeypatch.setattr(study, "STUDIES_FOLDER", tmp_path / "studies")
        return folder

    return make
