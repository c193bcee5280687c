"""The ``mdo-rotor`` command.

Every verb takes a YAML file or the name of a built-in definition. Exit status, one rule for
every verb (docs/command_line.md): 0 the analysis converged; 1 it did not converge or ended
outside its envelope (the JSON is still printed, with ``converged: false`` and the message);
2 bad input (a file or a flag), with one line naming the file or the flag, the field and the
reason, and no JSON; never a traceback.
"""

from __future__ import annotations

import os
import sys
import traceback
from pathlib import Path

from . import __version__
from .commands import catalog, modes, n2, performance, section, stability, study, trim
from .commands.options import EXIT_BAD_INPUT, EXIT_INTERRUPTED, EXIT_NOT_CONVERGED, OneLineParser
from .specs import DefinitionError

VERBS = (catalog, section, modes, performance, trim, stability, n2, study)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except DefinitionError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # The reader of stdout stopped early (`| head`): nothing more can be shown to anyone.
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())   # no second error at exit
        except (OSError, ValueError):
            pass
        return EXIT_NOT_CONVERGED
    except Exception as error:  # noqa: BLE001 - a defect of mdo-rotor, reported in one line, not a traceback
        print(f"error: internal error of mdo-rotor {args.verb}: {type(error).__name__}: {' '.join(str(error).split())}"
              f" (at {_innermost_frame(error)}); please report it", file=sys.stderr)
        return EXIT_NOT_CONVERGED


def _innermost_frame(error: BaseException) -> str:
    frames = traceback.extract_tb(error.__traceback__)
    return f"{Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else "unknown place"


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
