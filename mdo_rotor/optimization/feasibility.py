"""Constraint violations at the model's current point: the check behind every driver's success.

A driver of this package reports success only when the point it leaves the model at satisfies
every constraint within the driver's feasibility tolerance. The tolerance is on the driver-scaled
constraints (``ref``/``ref0``/``scaler``/``adder`` of ``add_constraint``), the values the
optimizer itself sees: an inequality's violation is its excess over the scaled bound, an
equality's the absolute scaled residual. :func:`constraint_violations` reads them from the model
(not from a driver's own bookkeeping), and a failed run's message names the largest one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_UNBOUNDED = 1.0e29          # |bound| at or beyond this is no bound (OpenMDAO's INF_BOUND is 1e30)


@dataclass(frozen=True)
class Violation:
    """One violated bound of one constraint entry: ``amount`` in driver scaling (the units of the
    feasibility tolerance), ``value`` and ``limit`` unscaled (the constraint's own units)."""
    constraint: str
    kind: str                # "lower", "upper" or "equals"
    amount: float
    value: float
    limit: float

    def __str__(self):
        relation = {"lower": ">=", "upper": "<=", "equals": "=="}[self.kind]
        return (f"constraint '{self.constraint}' {relation} {self.limit:.6g} violated by {self.amount:.3g} "
                f"(scaled; value {self.value:.6g})")


def constraint_violations(driver) -> list[Violation]:
    """Every violated bound of the driver's constraints at the model's current point, largest
    (scaled) first. The model must have been run at that point."""
    scaled = driver.get_constraint_values(driver_scaling=True)
    unscaled = driver.get_constraint_values(driver_scaling=False)
    bounds = driver._autoscaler.get_bounds_scaling("constraint")
    found = []
    for name, meta in driver._cons.items():
        size = meta["size"]
        value_s = np.atleast_1d(np.asarray(scaled[name], dtype=float)).ravel()
        value = np.atleast_1d(np.asarray(unscaled[name], dtype=float)).ravel()
        scaler = meta.get("total_scaler")
        sign = np.ones(size) if scaler is None else np.sign(np.broadcast_to(scaler, (size,)))
        kinds = ("equals",) if meta["equals"] is not None else ("lower", "upper")
        for kind in kinds:
            if meta[kind] is None or getattr(bounds[name], kind) is None:
                continue
            limit = np.broadcast_to(np.asarray(meta[kind], dtype=float), (size,))
            limit_s = np.broadcast_to(np.asarray(getattr(bounds[name], kind), dtype=float), (size,))
            for k in range(size):
                if abs(limit[k]) >= _UNBOUNDED:
                    continue
                excess = value_s[k] - limit_s[k]
                amount = {"equals": abs(excess), "upper": sign[k] * excess, "lower": -sign[k] * excess}[kind]
                if amount > 0.0 or not np.isfinite(amount):
                    label = name if size == 1 else f"{name}[{k}]"
                    found.append(Violation(label, kind, float(amount), float(value[k]), float(limit[k])))
    return sorted(found, key=lambda v: -v.amount if np.isfinite(v.amount) else -np.inf)


def largest_violation(driver) -> Violation | None:
    """The largest scaled constraint violation at the model's current point (None if none)."""
    found = constraint_violations(driver)
    return found[0] if found else None


def infeasibility_message(driver, tolerance: float) -> str | None:
    """``"infeasible: <largest violation>; N constraint entries above the tolerance"`` when a
    constraint is violated by more than ``tolerance`` (driver scaling) at the model's point,
    else None."""
    above = [v for v in constraint_violations(driver) if not v.amount <= tolerance]
    if not above:
        return None
    others = f" ({len(above)} constraint entries violated by more than {tolerance:.3g})" if len(above) > 1 else ""
    return f"infeasible: {above[0]} > feasibility tolerance {tolerance:.3g}{others}"
