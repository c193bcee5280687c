"""``mdo-rotor study list | run NAME [--quick] [--out DIR]``: the registered studies.

The studies are found by their entry points (:mod:`mdo_rotor.study.registry`): mdo_rotor's own
in the installed ``studies`` package, and any other distribution's that registers one.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..study.output import OutputFolderError, check_output_folder
from ..study.registry import available_studies, broken_studies, find_study
from .options import flag_error

__all__ = ["available_studies", "find_study", "register"]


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
    for name, error in broken_studies.items():
        print(f"{name:<34} (cannot be imported: {error})")
    return 0


def run_study(args) -> int:
    study = find_study(args.name)
    out = args.out if args.out is not None else study.output_folder
    try:
        check_output_folder(out)        # before any work: a file, or a folder that cannot be written
    except OutputFolderError as problem:
        raise flag_error("--out", str(problem)) from None
    study.main((["--quick"] if args.quick else []) + ["--out", str(out)])
    print(f"results written to {out}/")
    return 0
