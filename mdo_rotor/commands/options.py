"""Command-line flags checked as carefully as definition files.

Every number a verb takes is parsed by one of the ``argparse`` types here, which reject text that
is not a finite number and values outside the flag's physical range, naming the flag. Checks
that need the loaded rotor or vehicle (tip speed, blade count, what applies to the target) raise
:func:`flag_error`, a :class:`DefinitionError` whose source is the command line. Parsing errors of
``argparse`` itself print one line too (:class:`OneLineParser`).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..specs import DefinitionError

COMMAND_LINE = "command line"
# Exit statuses, one rule for every verb (docs/command_line.md)
EXIT_NOT_CONVERGED = 1      # the analysis did not converge, ended outside its envelope, or failed
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130      # Ctrl-C, the shell's convention
MAX_TIP_SPEED = 400.0        # m/s, the rotor file's own limit (specs/rotor.py)
MAX_COLLECTIVE_DEG = 60.0


class OneLineParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose usage errors are one line on standard error, exit status 2."""

    def error(self, message):
        self.exit(2, f"error: {COMMAND_LINE}: {message} (see '{self.prog} --help')\n")


def flag_error(flag: str, reason: str) -> DefinitionError:
    """The error of a flag's value: ``command line: --rpm: reason``."""
    return DefinitionError(COMMAND_LINE, flag, reason)


def _shown(value: float, units: str) -> str:
    return f"{value:g}{' ' + units if units else ''}"


def real(lower: float | None = None, upper: float | None = None, *, units: str = "",
         lower_open: bool = False, what: str = ""):
    """An ``argparse`` type: a finite float within ``[lower, upper]`` (``(lower, upper]`` with
    ``lower_open``), ``what`` saying what the range means (``"positive"``)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be a finite number, got '{text}'")
        below = lower is not None and (value <= lower if lower_open else value < lower)
        above = upper is not None and value > upper
        if below or above:
            if what:
                bound = what
            else:
                parts = [f"{'above' if lower_open else 'at least'} {_shown(lower, units)}"] if lower is not None else []
                parts += [f"at most {_shown(upper, units)}"] if upper is not None else []
                bound = " and ".join(parts)
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def whole(lower: int, upper: int):
    """An ``argparse`` type: a whole number within ``[lower, upper]``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got '{text}'") from None
        if not lower <= value <= upper:
            raise argparse.ArgumentTypeError(f"must be from {lower} to {upper}, got {value}")
        return value

    parse.__name__ = "whole number"
    return parse


POSITIVE = real(0.0, lower_open=True, what="positive")
COLLECTIVE = real(-MAX_COLLECTIVE_DEG, MAX_COLLECTIVE_DEG, units="deg")
CT_SIGMA = real(0.0, 0.3, lower_open=True)


def rotor_speed_from(args, rotor, *, allow_zero: bool = False) -> float:
    """The rotor speed (rad/s) of ``--rpm`` or ``--rotor-speed``, else the rotor's own; its tip
    speed within the rotor file's limit, and positive (or zero, with ``allow_zero``)."""
    if args.rpm is not None:
        flag, speed = "--rpm", args.rpm * math.pi / 30.0
    elif args.rotor_speed is not None:
        flag, speed = "--rotor-speed", args.rotor_speed
    else:
        return rotor.rotor_speed
    shown = args.rpm if flag == "--rpm" else args.rotor_speed
    if speed < 0.0 or (speed == 0.0 and not allow_zero):
        raise flag_error(flag, f"must be {'non-negative' if allow_zero else 'positive'}, got {shown:g}")
    if speed * rotor.radius > MAX_TIP_SPEED:
        raise flag_error(flag, f"{shown:g} gives a tip speed of {speed * rotor.radius:.0f} m/s on the "
                         f"{rotor.radius:.4g} m rotor, beyond {MAX_TIP_SPEED:.0f} m/s")
    return speed


def reject_given(args, reason: str, *flags: str) -> None:
    """A flag that does not apply to the target is an error, never silently ignored."""
    for flag in flags:
        value = getattr(args, flag.lstrip("-").replace("-", "_"), None)
        if value not in (None, False):
            raise flag_error(flag, reason)


def output_file(flag: str, text: str, formats: dict[str, str] | None = None) -> Path:
    """The file a ``--plot``-like flag writes: its folder must exist and the path must not be a
    folder; with ``formats`` (suffix -> description) the suffix picks the format, ``.png`` when
    there is none. Returns the path actually written."""
    path = Path(text)
    if path.is_dir() or text.endswith(("/", "\\")):
        raise flag_error(flag, f"'{text}' names a folder; give a file name")
    if formats is not None:
        if path.suffix == "":
            path = path.with_name(path.name + ".png")
        elif path.suffix.lower().lstrip(".") not in formats:
            raise flag_error(flag, f"'{text}': unknown image format '{path.suffix}'; use one of "
                             + ", ".join(f".{s}" for s in sorted(formats)))
    if path.is_dir():
        raise flag_error(flag, f"'{path}' is a folder; give a file name")
    folder = path.parent
    if not folder.is_dir():
        raise flag_error(flag, f"the folder '{folder}' of '{path}' does not exist")
    return path
