"""``mdo-rotor study list | run NAME [--quick] [--out DIR]``: the published studies.

A study is a folder ``studies/<name>/`` of the source checkout holding ``run.py`` (with a
``main(argv)`` that takes ``--quick`` and ``--out``) and ``README.md`` (whose title describes
it). ``run.py`` may declare other names for it as ``ALIASES = ("...",)`` and its output folder
as ``DEFAULT_OUT``.
"""

from __future__ import annotations

import ast
import importlib.util
import json
from dataclasses import dataclass
from pathlib import Path

from ..specs import DefinitionError
from ..study_output import OutputFolderError, check_output_folder
from .options import flag_error

STUDIES_FOLDER = Path(__file__).resolve().parents[2] / "studies"


@dataclass(frozen=True)
class Study:
    name: str
    folder: Path
    description: str
    aliases: tuple[str, ...] = ()


def available_studies(folder: Path | None = None) -> dict[str, Study]:
    """Every study in ``folder`` (default: the checkout's ``studies/``) by name; empty when the
    package is installed without its source checkout."""
    folder = STUDIES_FOLDER if folder is None else folder
    studies = {}
    if not folder.is_dir():
        return studies
    for path in sorted(folder.iterdir()):
        script = path / "run.py"
        if not script.is_file():
            continue
        readme = path / "README.md"
        title = readme.read_text().splitlines()[0].lstrip("# ").strip() if readme.is_file() else ""
        studies[path.name] = Study(path.name, path, title, _declared_aliases(script))
    return studies


def _declared_aliases(script: Path) -> tuple[str, ...]:
    """The ``ALIASES`` tuple of a study script, read without importing it."""
    for node in ast.parse(script.read_text()).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "ALIASES" for t in node.targets):
            return tuple(ast.literal_eval(node.value))
    return ()


def find_study(name: str, folder: Path | None = None) -> Study:
    studies = available_studies(folder)
    for study in studies.values():
        if name == study.name or name in study.aliases:
            return study
    known = ", ".join(studies) if studies else ("none: the studies/ folder of the source checkout was not found "
                                                 "(install with pip install -e from a checkout)")
    raise DefinitionError(name, "study", f"no study of that name; available: {known}")


def register(verbs) -> None:
    parser = verbs.add_parser("study", help="list or run the published studies")
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    listing = actions.add_parser("list", help="the studies and what they reproduce")
    listing.add_argument("--json", action="store_true", help="print one JSON object")
    listing.set_defaults(run=run_list)
    run = actions.add_parser("run", help="run a study and write its results")
    run.add_argument("name", metavar="NAME", help="study name (mdo-rotor study list)")
    run.add_argument("--quick", action="store_true", help="the reduced version of the study")
    run.add_argument("--out", type=Path, default=None,
                     help="output folder (default: the study's DEFAULT_OUT, else NAME_out)")
    run.set_defaults(run=run_study)


def run_list(args) -> int:
    studies = available_studies()
    if args.json:
        print(json.dumps({name: {"description": s.description, "aliases": list(s.aliases)}
                          for name, s in studies.items()}, indent=2))
        return 0
    for name, study in studies.items():
        aliases = f" (also: {', '.join(study.aliases)})" if study.aliases else ""
        print(f"{name:<34} {study.description}{aliases}")
    return 0


def run_study(args) -> int:
    study = find_study(args.name)
    spec = importlib.util.spec_from_file_location(f"mdo_rotor_study_{study.name}", study.folder / "run.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = args.out if args.out is not None else Path(getattr(module, "DEFAULT_OUT", f"{study.name}_out"))
    try:
        check_output_folder(out)        # before any work: a file, or a folder that cannot be written
    except OutputFolderError as problem:
        raise flag_error("--out", str(problem)) from None
    module.main((["--quick"] if args.quick else []) + ["--out", str(out)])
    print(f"results written to {out}/")
    return 0
