"""The study modules are installed with mdo_rotor (the ``studies`` package): import them by name."""

import importlib

import pytest


@pytest.fixture(scope="session")
def study_module():
    """``load(study, module)``: the module ``studies.<study>.<module>``."""

    def load(study: str, module: str):
        return importlib.import_module(f"studies.{study}.{module}")

    return load
