"""The ``mdo-rotor`` command.

Every verb takes a YAML file or the name of a built-in definition. Bad input ends with exit
status 2 and one message naming the file, the field and the reason (no traceback).
"""

from __future__ import annotations

import sys

from . import __version__
from .commands import catalog, modes, performance, section, stability, study, trim
from .commands.options import OneLineParser
from .specs import DefinitionError

EXIT_BAD_INPUT = 2
VERBS = (catalog, section, modes, performance, trim, stability, study)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except DefinitionError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT


def build_parser() -> OneLineParser:
    parser = OneLineParser(
        prog="mdo-rotor",
        description="Rotorcraft multidisciplinary design optimization workbench (OpenMDAO).")
    parser.add_argument("--version", action="version", version=f"mdo-rotor {__version__}")
    verbs = parser.add_subparsers(dest="verb", required=True, metavar="VERB")
    for module in VERBS:
        module.register(verbs)
    return parser


if __name__ == "__main__":
    sys.exit(main())
