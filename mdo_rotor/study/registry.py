"""The study registry: every installed study, found by its entry point.

A study is a Python package registered in the ``mdo_rotor.studies`` entry-point group of its
distribution (mdo_rotor's own are in the ``studies`` package of the source tree, installed with
it)::

    [project.entry-points."mdo_rotor.studies"]
    my_study = "my_package.my_study"

The package holds ``README.md`` (its first line, a Markdown title, describes the study) and a
module ``run`` with ``main(argv)`` taking ``--quick`` and ``--out``; its ``__init__`` may declare
other names as ``ALIASES = ("...",)`` and the default output folder as ``DEFAULT_OUT``. Listing
imports only the packages' ``__init__`` (keep it light); running imports ``run``.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.resources
import importlib.util
from dataclasses import dataclass
from pathlib import Path

from ..specs import DefinitionError

ENTRY_POINT_GROUP = "mdo_rotor.studies"


@dataclass(frozen=True)
class Study:
    """One registered study: ``name`` (the entry point's), ``package`` (import path),
    ``description`` (its README's title), ``aliases`` and ``default_out``."""

    name: str
    package: str
    description: str
    aliases: tuple = ()
    default_out: Path | None = None

    def main(self, argv=None):
        """Run the study's ``run.main(argv)``; returns what it returns."""
        return importlib.import_module(f"{self.package}.run").main(argv)

    @property
    def output_folder(self) -> Path:
        return self.default_out if self.default_out is not None else Path(f"{self.name}_out")


def _describe(name: str, package: str) -> Study:
    module = importlib.import_module(package)
    if importlib.util.find_spec(f"{package}.run") is None:
        raise ImportError(f"the package '{package}' has no module 'run' (with main(argv))")
    readme = importlib.resources.files(package).joinpath("README.md")
    lines = [line for line in readme.read_text(encoding="utf-8").splitlines() if line.strip()] \
        if readme.is_file() else []
    title = lines[0].lstrip("# ").strip() if lines else ""
    default_out = getattr(module, "DEFAULT_OUT", None)
    return Study(name, package, title, tuple(getattr(module, "ALIASES", ())),
                 Path(default_out) if default_out is not None else None)


def available_studies() -> dict[str, Study]:
    """Every registered study by name, sorted; a study whose package cannot be imported is left
    out with its error in :data:`broken_studies`."""
    studies = {}
    broken_studies.clear()
    for entry in sorted(importlib.metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            studies[entry.name] = _describe(entry.name, entry.value)
        except Exception as error:              # a third-party study must not break the listing
            broken_studies[entry.name] = f"{type(error).__name__}: {error}"
    return studies


broken_studies: dict[str, str] = {}


def find_study(name: str) -> Study:
    """The study called ``name`` (or with ``name`` among its aliases); a
    :class:`~mdo_rotor.specs.DefinitionError` listing the available ones otherwise."""
    studies = available_studies()
    for study in studies.values():
        if name == study.name or name in study.aliases:
            return study
    if name in broken_studies:
        raise DefinitionError(name, "study", f"its package cannot be imported ({broken_studies[name]})")
    known = ", ".join(studies) if studies else \
        f"none: no package registers an entry point in the '{ENTRY_POINT_GROUP}' group (reinstall mdo_rotor)"
    raise DefinitionError(name, "study", f"no study of that name; available: {known}")
