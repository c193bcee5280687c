"""Study modules live in studies/<study>/ (not a package): load them by path."""

import importlib.util
import sys
from pathlib import Path

import pytest

STUDIES = Path(__file__).resolve().parents[2] / "studies"


@pytest.fixture(scope="session")
def study_module():
    """``load(study, module)``: the module ``studies/<study>/<module>.py``, registered in
    ``sys.modules`` as ``<study>_<module>`` (dataclasses resolve their annotations there)."""

    def load(study: str, module: str):
        name = f"{study}_{module}"
        if name not in sys.modules:
            spec = importlib.util.spec_from_file_location(name, STUDIES / study / f"{module}.py")
            loaded = importlib.util.module_from_spec(spec)
            sys.modules[name] = loaded
            spec.loader.exec_module(loaded)
        return sys.modules[name]

    return load
