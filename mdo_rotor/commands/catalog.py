"""``mdo-rotor list`` and ``mdo-rotor check``: the built-in catalogue and definition validation."""

from __future__ import annotations

import json
import sys

from .. import data as builtin_data
from ..specs import KINDS, DefinitionError, load_with_info
from .options import EXIT_BAD_INPUT
from .study import available_studies

PLURALS = dict(builtin_data.FOLDERS)


def register(verbs) -> None:
    listing = verbs.add_parser("list", help="built-in rotors, vehicles, sections, materials, airfoils, studies")
    listing.add_argument("--json", action="store_true", help="print one JSON object")
    listing.set_defaults(run=run_list)

    check = verbs.add_parser("check", help="validate a definition file or built-in")
    check.add_argument("definition", nargs="?", metavar="FILE_OR_NAME", help="YAML file or built-in name")
    check.add_argument("--all", action="store_true", help="check every built-in definition")
    check.add_argument("--json", action="store_true",
                       help="print one JSON object (kind, name, sources, assumptions)")
    check.set_defaults(run=run_check)


def run_list(args) -> int:
    catalog = {PLURALS[kind]: list(builtin_data.names(kind)) for kind in KINDS}
    studies = available_studies()
    catalog["studies"] = list(studies)
    if args.json:
        print(json.dumps(catalog, indent=2))
        return 0
    for kind in KINDS:
        print(f"{PLURALS[kind]}:")
        for name in builtin_data.names(kind):
            print(f"  {name:<34} {builtin_data.description(kind, name)}")
    print("studies:")
    for name, study in studies.items():
        print(f"  {name:<34} {study.description}")
    return 0


def run_check(args) -> int:
    if args.all and args.definition is not None:
        print(f"error: command line: --all: checks every built-in; '{args.definition}' was given too "
              "(give either FILE_OR_NAME or --all)", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not args.all and args.definition is None:
        print("error: command line: give a FILE_OR_NAME to check, or --all", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not args.all:
        _, info = load_with_info(args.definition)
        if args.json:
            print(json.dumps({"ok": True, "kind": info.kind, "name": info.name,
                              "description": info.description, "sources": list(info.sources),
                              "assumptions": info.assumptions}, indent=2))
        else:
            print(f"ok: {info.kind} {info.name}")
        return 0

    failures, results = 0, []
    for kind in KINDS:
        for name in builtin_data.names(kind):
            try:
                load_with_info(name, kind)
                results.append({"kind": kind, "name": name, "ok": True})
                if not args.json:
                    print(f"ok: {kind} {name}")
            except DefinitionError as error:
                failures += 1
                results.append({"kind": kind, "name": name, "ok": False, "error": str(error)})
                print(f"error: {error}", file=sys.stderr)
    if args.json:
        print(json.dumps({"ok": failures == 0, "checked": results}, indent=2))
    else:
        print(f"checked {len(results)} built-in definitions: "
              + ("all ok" if not failures else f"{failures} failed"))
    return EXIT_BAD_INPUT if failures else 0
