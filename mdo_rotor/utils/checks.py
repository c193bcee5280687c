"""Input checks of library and study functions: named values, choices from a list, counts,
positive numbers and non-negative fractions, settings with overrides. Each raises a ValueError
whose message starts with the argument's label and says what was expected."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np


def is_number(value) -> bool:
    """A real number that is not a bool (numpy scalars included) and that a float can hold."""
    if not isinstance(value, int | float | np.integer | np.floating) or isinstance(value, bool):
        return False
    try:
        float(value)
    except OverflowError:
        return False
    return True


def named_values(values, names, label: str, *, positive: bool = False, what: str = "value") -> dict:
    """``{name: float}`` from a mapping with exactly the keys ``names`` or a sequence of
    ``len(names)`` values in that order; every value finite (and positive when ``positive``)."""
    names = tuple(names)
    if isinstance(values, Mapping):
        if set(values) != set(names):
            raise ValueError(f"{label}: expected the keys {names}, got {tuple(values)}")
        values = {name: values[name] for name in names}
    else:
        if isinstance(values, str) or not isinstance(values, Sequence | np.ndarray) or np.ndim(values) != 1 \
                or len(values) != len(names):
            raise ValueError(f"{label}: expected {len(names)} {what}s {names}, got {values!r}")
        values = dict(zip(names, values))
    checked = {}
    for name, value in values.items():
        if not (is_number(value) and np.isfinite(value) and (value > 0.0 or not positive)):
            kind = "a positive, finite" if positive else "a finite"
            raise ValueError(f"{label}: {name} must be {kind} {what}, got {value!r}")
        checked[name] = float(value)
    return checked


def choice(value, allowed, label: str, kind: str = "name", hint: str = "") -> str:
    """``value`` if it is one of ``allowed`` (``kind`` names what it is in the message)."""
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{label}: unknown {kind} {value!r}; expected one of {tuple(allowed)}{hint}")
    return value


def choices(values, allowed, label: str, kind: str = "name", hint: str = "") -> tuple:
    """A non-empty tuple of distinct entries of ``allowed`` (one name alone is accepted too)."""
    if isinstance(values, str):
        values = (values,)
    if not isinstance(values, Sequence) or len(values) == 0:
        raise ValueError(f"{label}: expected a non-empty sequence of {kind}s from {tuple(allowed)}, got {values!r}")
    checked = tuple(choice(value, allowed, label, kind, hint) for value in values)
    if len(set(checked)) != len(checked):
        raise ValueError(f"{label}: a {kind} is named more than once in {checked}")
    return checked


def count(value, label: str, minimum: int = 0, maximum: int | None = None) -> int:
    """``value`` as an int if it is an integer of at least ``minimum`` (and at most ``maximum``)."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < minimum \
            or (maximum is not None and value > maximum):
        bound = f" and <= {maximum}" if maximum is not None else ""
        raise ValueError(f"{label}: expected an integer >= {minimum}{bound}, got {value!r}")
    return int(value)


def fraction(value, label: str, what: str = "a non-negative fraction", allow_none: bool = False):
    """``value`` as a float if it is a finite number >= 0 (None passes when ``allow_none``);
    ``what`` says in the message what the number means (for example "the allowed growth, 0.05
    for 5 %")."""
    if value is None and allow_none:
        return None
    if not (is_number(value) and np.isfinite(value) and value >= 0.0):
        alternative = " or None" if allow_none else ""
        raise ValueError(f"{label}: expected {what}{alternative}, got {value!r}")
    return float(value)


def positive(value, label: str, what: str = "a positive number") -> float:
    """``value`` as a float if it is a finite number > 0 (``what`` says what it means)."""
    if not (is_number(value) and np.isfinite(value) and value > 0.0):
        raise ValueError(f"{label}: expected {what}, got {value!r}")
    return float(value)


def with_overrides(defaults: Mapping, overrides: Mapping | None, label: str) -> dict:
    """``defaults`` updated with ``overrides`` (None for none), refusing names ``defaults`` lacks."""
    unknown = sorted(set(overrides or {}) - set(defaults))
    if unknown:
        raise ValueError(f"{label}: unknown settings {unknown}; the settings are {sorted(defaults)}")
    return {**defaults, **(overrides or {})}
