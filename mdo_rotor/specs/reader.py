"""Reading one mapping of a definition file, field by field, with errors that name the field.

Every spec parser works through a :class:`Fields` view of its mapping. Each accessor converts and
checks one field (units, type, bounds) and raises :class:`DefinitionError` naming the source, the
dotted field path and the reason. :meth:`Fields.finish` then rejects any field that nothing read,
suggesting the nearest known name, so a misspelt optional field is never silently ignored.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import DefinitionError
from .units import UnitProblem, describe_units, is_number, split_number_and_units, to_si

MISSING: Any = object()


@dataclass(frozen=True)
class LoadContext:
    """Where a mapping came from, and how to resolve references to other definitions.

    Attributes
    ----------
    source : str
        Text naming the file or built-in, used in every error message.
    directory : Path or None
        Folder against which relative file references (``material: ./ply.yaml``) resolve.
    resolve : callable
        ``resolve(kind, reference, fields, key)`` returns the spec a reference names: a built-in
        name, a file path, or an inline mapping of the same fields.
    """

    source: str
    directory: Path | None
    resolve: Callable[..., Any]


def _format_raw(raw) -> str:
    if isinstance(raw, Mapping):
        return "{" + ", ".join(f"{k}: {v}" for k, v in raw.items()) + "}"
    return repr(raw) if isinstance(raw, str) else str(raw)


class Fields:
    """A mapping of a definition being read; see the module docstring."""

    def __init__(self, data, context: LoadContext, path: str = ""):
        if not isinstance(data, Mapping):
            raise DefinitionError(
                context.source, path, f"expected a mapping of fields, got {type(data).__name__}"
            )
        self._data = dict(data)
        self._used: set[str] = set()
        self._known: set[str] = set()  # names asked about, offered as suggestions
        self.context = context
        self.path = path

    # ----------------------------------------------------------------------------- basics
    def field_path(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else str(key)

    def error(self, key: str | int, reason: str) -> DefinitionError:
        return DefinitionError(self.context.source, self.field_path(key), reason)

    def whole_error(self, reason: str) -> DefinitionError:
        return DefinitionError(self.context.source, self.path, reason)

    def has(self, key: str) -> bool:
        """Whether ``key`` is given (a null value counts as absent)."""
        self._known.add(key)
        return self._data.get(key) is not None

    def keys(self) -> list[str]:
        return list(self._data)

    def raw(self, key: str, default=MISSING):
        """The raw YAML value of ``key``; a missing required field is an error."""
        if self._absent(key, default):
            return default
        return self._data[key]

    def _absent(self, key: str, default) -> bool:
        """Mark ``key`` read; True if it is missing (or null) and has a default."""
        self._used.add(key)
        if key in self._data and self._data[key] is not None:
            return False
        if default is MISSING:
            raise self.error(key, "missing required field" + self._typo_of(key))
        return True

    def _typo_of(self, key: str) -> str:
        """"; unknown field 'raduis' (did you mean 'radius'?)" when an unread field of this
        mapping looks like a misspelling of the missing ``key``; else ""."""
        unread = [str(k) for k in self._data
                  if k not in self._used and k not in self._known and abs(len(str(k)) - len(key)) <= 2]
        close = difflib.get_close_matches(key, unread, n=1, cutoff=0.78)
        return f"; unknown field '{close[0]}' (did you mean '{key}'?)" if close else ""

    def require_one_of(self, *keys: str) -> str:
        """Exactly one of ``keys`` must be present; returns it."""
        present = [k for k in keys if self.has(k)]
        if len(present) != 1:
            listed = ", ".join(f"'{k}'" for k in keys)
            if not present:
                raise self.whole_error(f"needs one of the fields {listed}")
            raise self.whole_error(
                f"give only one of {listed}; found {', '.join(repr(k) for k in present)}"
            )
        return present[0]

    def finish(self) -> None:
        """Reject fields that no accessor read (typos, unsupported options)."""
        unknown = [k for k in self._data if k not in self._used]
        if unknown:
            key = unknown[0]
            known = sorted(self._used | self._known)
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else (
                f"; known fields here: {', '.join(known)}" if known else "")
            raise self.error(key, f"unknown field{hint}")

    # ----------------------------------------------------------------------------- scalars
    def quantity(
        self,
        key: str,
        units: str | None,
        default=MISSING,
        *,
        positive: bool = False,
        nonnegative: bool = False,
        lower: float | None = None,
        upper: float | None = None,
        hint: str = "",
        radius: float | None = None,
    ) -> float:
        """A physical quantity converted to ``units`` (SI), with optional bounds in SI.

        ``hint`` is appended to a bound violation (e.g. the reminder that plain angles are radians);
        ``radius`` admits lengths in the unit ``R`` (see :func:`parse_quantity`).
        """
        if self._absent(key, default):
            return default
        raw = self._data[key]
        value = parse_quantity(raw, units, lambda reason: self.error(key, reason), radius)
        check_bounds(value, units, raw, positive, nonnegative, lower, upper,
                     lambda reason: self.error(key, reason + hint))
        return value

    def number(self, key: str, default=MISSING, **bounds) -> float:
        """A dimensionless number."""
        return self.quantity(key, None, default, **bounds)

    def integer(self, key: str, default=MISSING, *, lower: int | None = None,
                upper: int | None = None) -> int:
        if self._absent(key, default):
            return default
        raw = self._data[key]
        if not (is_number(raw) and float(raw).is_integer()):
            raise self.error(key, f"expected a whole number, got {_format_raw(raw)}")
        value = int(raw)
        if lower is not None and value < lower:
            raise self.error(key, f"must be at least {lower}, got {value}")
        if upper is not None and value > upper:
            raise self.error(key, f"must be at most {upper}, got {value}")
        return value

    def text(self, key: str, default=MISSING, *, choices: tuple[str, ...] | None = None) -> str:
        if self._absent(key, default):
            return default
        raw = self._data[key]
        if not isinstance(raw, str):
            raise self.error(key, f"expected text, got {_format_raw(raw)}")
        if choices is not None and raw not in choices:
            raise self.error(key, f"must be one of {', '.join(choices)}; got '{raw}'")
        return raw

    def flag(self, key: str, default=MISSING) -> bool:
        if self._absent(key, default):
            return default
        raw = self._data[key]
        if not isinstance(raw, bool):
            raise self.error(key, f"expected true or false, got {_format_raw(raw)}")
        return raw

    # ----------------------------------------------------------------------------- containers
    def mapping(self, key: str, default=MISSING) -> Fields | None:
        if self._absent(key, default):
            return default
        raw = self._data[key]
        return Fields(raw, self.context, self.field_path(key))

    def mapping_list(self, key: str, default=MISSING) -> list[Fields]:
        if self._absent(key, default):
            return default
        raw = self._data[key]
        if not isinstance(raw, list) or not raw:
            raise self.error(key, "expected a non-empty list of mappings")
        return [Fields(item, self.context, f"{self.field_path(key)}[{i}]") for i, item in enumerate(raw)]

    def quantity_array(self, key: str, units: str | None, default=MISSING, *, shape_rank: int = 1,
                       default_units: str | None = None, positive: bool = False, nonnegative: bool = False,
                       lower: float | None = None, upper: float | None = None) -> np.ndarray:
        """A list (or list of lists) of numbers with common units.

        Written as a plain list (SI, or ``default_units`` where a field's convention differs, as
        for ply angles in degrees) or ``{units: deg, values: [...]}``.
        """
        if self._absent(key, default):
            return default
        raw = self._data[key]
        array = parse_array(raw, units, shape_rank, lambda reason: self.error(key, reason),
                            default_units)
        for value in np.ravel(array):
            check_bounds(value, units, value, positive, nonnegative, lower, upper,
                         lambda reason: self.error(key, reason))
        return array

    def reference(self, key: str, kind: str, default=MISSING):
        """A referenced definition: built-in name, file path, or inline mapping of its fields."""
        if self._absent(key, default):
            return default
        raw = self._data[key]
        return self.context.resolve(kind, raw, self, key)


# --------------------------------------------------------------------------------- helpers
RADIUS_UNIT = "R"


def parse_quantity(raw, units: str | None, fail: Callable[[str], DefinitionError],
                   radius: float | None = None) -> float:
    """Convert one YAML value (number, ``"4.7 ft"`` or ``{value, units}``) to ``units``.

    With ``radius`` given, lengths may also be written in the unit ``R`` (fraction of the rotor
    radius), e.g. ``{value: 0.22, units: R}``.
    """
    given_units = None
    try:
        if is_number(raw):
            number = float(raw)
        elif isinstance(raw, str):
            number, given_units = split_number_and_units(raw)
        elif isinstance(raw, Mapping):
            extra = set(raw) - {"value", "units"}
            if extra or "value" not in raw:
                raise fail(
                    "a quantity mapping needs exactly the fields 'value' and 'units', got "
                    + _format_raw(raw))
            if not is_number(raw["value"]):
                raise fail(f"'value' must be a number, got {_format_raw(raw['value'])}")
            number, given_units = float(raw["value"]), raw.get("units")
            if given_units is not None and not isinstance(given_units, str):
                raise fail(f"'units' must be text, got {_format_raw(given_units)}")
        else:
            expected = "a number" if units is None else f"a number or {{value, units}} ({describe_units(units)})"
            raise fail(f"expected {expected}, got {_format_raw(raw)}")
        if not math.isfinite(number):
            raise fail(f"value must be finite, got {number}")
        if given_units is not None and given_units.strip() == RADIUS_UNIT:
            if radius is None or units != "m":
                raise fail("the unit 'R' (fraction of the rotor radius) is only for lengths on a rotor")
            return number * radius
        return to_si(number, given_units, units)
    except UnitProblem as problem:
        raise fail(str(problem)) from None


def parse_array(raw, units: str | None, rank: int, fail: Callable[[str], DefinitionError],
                default_units: str | None = None) -> np.ndarray:
    """Convert a (nested) list of numbers with common units; see :meth:`Fields.quantity_array`."""
    given_units = default_units
    values = raw
    if isinstance(raw, Mapping):
        extra = set(raw) - {"values", "units"}
        if extra or "values" not in raw:
            raise fail("an array mapping needs the fields 'values' and (optionally) 'units'")
        values, given_units = raw["values"], raw.get("units", default_units)
    if not isinstance(values, list) or not values:
        raise fail("expected a non-empty list of numbers")
    try:
        array = np.array(values, dtype=object)
        if array.ndim != rank or any(not is_number(v) for v in array.ravel()):
            kind = "list of numbers" if rank == 1 else f"rectangular {rank}-D list of numbers"
            raise fail(f"expected a {kind}")
        array = array.astype(float)
        if not np.all(np.isfinite(array)):
            raise fail("values must be finite numbers")
        return np.array([to_si(v, given_units, units) for v in array.ravel()]).reshape(array.shape)
    except UnitProblem as problem:
        raise fail(str(problem)) from None
    except ValueError as problem:  # ragged lists
        if isinstance(problem, DefinitionError):
            raise
        raise fail(f"expected a rectangular list of numbers ({problem})") from None


def check_bounds(value: float, units: str | None, raw, positive: bool, nonnegative: bool,
                 lower: float | None, upper: float | None,
                 fail: Callable[[str], DefinitionError]) -> None:
    """Raise ``fail(reason)`` if ``value`` (SI) breaks a bound; ``raw`` is shown as written."""
    unit_text = f" {units}" if units else ""
    shown = _format_raw(raw)
    if positive and not value > 0.0:
        raise fail(f"must be positive, got {shown}")
    if nonnegative and value < 0.0:
        raise fail(f"must not be negative, got {shown}")
    if lower is not None and value < lower:
        raise fail(f"must be at least {lower:g}{unit_text}, got {shown}")
    if upper is not None and value > upper:
        raise fail(f"must be at most {upper:g}{unit_text}, got {shown}")
