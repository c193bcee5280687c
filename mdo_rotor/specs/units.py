"""Physical quantities in definition files, converted with OpenMDAO's unit system.

A quantity may be written three ways; plain numbers are SI (angles in radians):

- ``4.685`` (already in the field's SI unit),
- ``"4.685 ft"`` (a number, a space, a unit expression),
- ``{value: 4.685, units: ft}``.

Unit expressions are OpenMDAO's (``ft``, ``lbf``, ``slug/ft**3``, ``rpm``, ``deg``, ``N*m**2``),
written in the grammar of :mod:`.unit_expressions` (names, numbers, ``*``, ``/``, ``**`` and
parentheses), which is checked before OpenMDAO reads the text.
A few spellings common in rotorcraft work are accepted as aliases: ``kt``/``knot``/``knots`` for
knots (OpenMDAO's ``kn``; its own ``kt`` is a kilotonne) and ``in`` for inches.
"""

from __future__ import annotations

import math
import re

import numpy as np
from openmdao.utils import units as om_units

from .unit_expressions import UnitSyntaxError, UnknownUnitName, check_unit_expression

UNIT_ALIASES = {"kt": "kn", "kts": "kn", "knot": "kn", "knots": "kn", "in": "inch", "sec": "s"}

_ALIAS_PATTERN = re.compile(r"\b(" + "|".join(UNIT_ALIASES) + r")\b")
_NUMBER_WITH_UNITS = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")

# What each SI unit used by the specs measures, for error messages.
DIMENSION_NAMES = {
    "m": "length",
    "m**2": "area",
    "m**3": "volume",
    "kg": "mass",
    "kg/m": "mass per length",
    "kg*m": "mass moment (mass times length)",
    "kg*m**2/m": "mass moment of inertia per length",
    "kg*m**2": "mass moment of inertia",
    "kg/m**3": "density",
    "N": "force",
    "N*m": "moment",
    "N*m**2": "bending or torsional stiffness",
    "N/rad": "force per angle",
    "N*m/rad": "rotational spring stiffness",
    "N*m*s/rad": "rotational damping",
    "N/m": "force per length",
    "Pa": "pressure or modulus",
    "rad": "angle",
    "1/rad": "per angle (lift slope)",
    "rad/s": "angular rate",
    "m/s": "speed",
    "degK": "temperature",
    "s": "time",
}


def normalize_unit_expression(expression: str) -> str:
    """Replace the accepted aliases in a unit expression by OpenMDAO's names."""
    return _ALIAS_PATTERN.sub(lambda m: UNIT_ALIASES[m.group(1)], expression.strip())


def describe_units(units: str | None) -> str:
    """Words for what a unit measures, e.g. ``'m' -> "length (m)"``."""
    if units is None:
        return "dimensionless"
    name = DIMENSION_NAMES.get(units)
    return f"{name} ({units})" if name else units


class UnitProblem(ValueError):
    """A unit expression is unknown or does not fit the field; the caller adds the field name."""


def conversion_to(units_given: str | None, units_target: str | None) -> tuple[float, float]:
    """Scale and offset that take a value in ``units_given`` to ``units_target``.

    ``value_target = (value_given + offset) * scale``, as in OpenMDAO's ``unit_conversion``.

    Raises
    ------
    UnitProblem
        If the unit is unknown, or not compatible with the target.
    """
    if units_target is None:
        if units_given is None:
            return 1.0, 0.0
        raise UnitProblem(f"this quantity is dimensionless; write a plain number, not units '{units_given}'")
    if units_given is None:
        return 1.0, 0.0
    expression = normalize_unit_expression(units_given)
    try:
        check_unit_expression(expression)
    except UnknownUnitName as unknown:
        suggestion = _suggest_units(unknown.name)
        detail = suggestion if expression.strip() == unknown.name else f"{unknown}" + (
            f", {suggestion}" if suggestion else "")
        raise UnitProblem(f"unknown units '{units_given}'" + (f" ({detail})" if detail else "")) from None
    except UnitSyntaxError as malformed:
        raise UnitProblem(f"invalid unit expression '{units_given}': {malformed}") from None
    try:
        compatible = om_units.is_compatible(expression, units_target)
        scale, offset = om_units.unit_conversion(expression, units_target) if compatible else (1.0, 0.0)
    except Exception as failure:  # noqa: BLE001 - OpenMDAO evaluates the text; any failure is bad input
        raise UnitProblem(f"invalid unit expression '{units_given}' ({type(failure).__name__})") from None
    if not compatible:
        raise UnitProblem(
            f"units '{units_given}' are not compatible with {describe_units(units_target)}"
        )
    if not (math.isfinite(scale) and scale > 0.0 and math.isfinite(offset)):
        raise UnitProblem(f"units '{units_given}' give the conversion factor {scale:g}")
    return float(scale), float(offset)


def _suggest_units(name: str) -> str:
    """OpenMDAO's guesses for an unknown unit name, as "did you mean one of [...]?"."""
    try:
        om_units.convert_units(1.0, name, "m")
    except Exception as error:  # noqa: BLE001 - only the message is wanted
        text = str(error)
        marker = "Perhaps you meant one of the following units?:"
        guesses = text.split(marker, 1)[1].strip() if marker in text else "[]"
        if guesses != "[]":
            return f"did you mean one of {guesses}?"
    return ""


def split_number_and_units(text: str) -> tuple[float, str | None]:
    """Parse ``"4.685 ft"`` into ``(4.685, "ft")``; a bare number gives units None."""
    match = _NUMBER_WITH_UNITS.match(text)
    if not match:
        raise UnitProblem(f"expected a number followed by units, like '4.685 ft', got '{text}'")
    number, units = match.groups()
    return float(number), (units or None)


def is_number(value) -> bool:
    """True for int/float (and numpy scalars) but not for bool, which YAML also produces."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def to_si(value: float, units_given: str | None, units_target: str | None) -> float:
    """Convert one number; raises UnitProblem as :func:`conversion_to` does."""
    scale, offset = conversion_to(units_given, units_target)
    converted = (float(value) + offset) * scale
    if not math.isfinite(converted):
        raise UnitProblem(f"value {value!r} is not a finite number")
    return converted
