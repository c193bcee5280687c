"""Airfoil section characteristics: analytic polars or tables in angle of attack and Mach number.

Analytic form (every field but ``lift_slope`` and ``cd0`` optional)::

    kind: airfoil
    name: sc1095_like
    type: analytic
    lift_slope: 5.73             # 1/rad, incompressible
    zero_lift_angle: 0.0         # rad
    cd0: 0.008                   # cd = cd0 + cd1*alpha + cd2*alpha**2 below stall
    cd1: 0.0
    cd2: 0.40
    cm0: 0.0                     # about the quarter chord
    stall_angle: {value: 14, units: deg}
    max_drag: 2.0                # drag coefficient normal to the flow (alpha = 90 deg)
    compressibility: prandtl_glauert    # or none
    drag_divergence_mach: 0.78   # optional drag rise
    thickness_ratio: 0.095       # optional

Table form: ``alpha`` (strictly increasing, covering -180 to 180 deg so reverse flow is defined),
``mach`` (strictly increasing), and ``cl``, ``cd``, ``cm`` as lists of rows, one row per angle of
attack and one column per Mach number. ``provenance`` says where the numbers come from.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .reader import Fields

AIRFOIL_TYPES = ("analytic", "table")
COMPRESSIBILITY_MODELS = ("prandtl_glauert", "none")
ANGLE_HINT = "; plain numbers are radians, write {value: ..., units: deg} for degrees"
_FULL_CIRCLE_TOLERANCE = np.radians(0.01)


@dataclass(frozen=True)
class AnalyticAirfoil:
    """Analytic airfoil polar (evaluation lives in the aerodynamics discipline).

    Attributes
    ----------
    lift_slope : float
        Incompressible lift-curve slope (1/rad).
    zero_lift_angle : float
        Angle of zero lift (rad).
    cd0, cd1, cd2 : float
        Attached-flow drag polar ``cd0 + cd1*alpha + cd2*alpha**2`` (alpha in rad).
    cm0 : float
        Quarter-chord pitching moment at zero lift.
    stall_angle : float or None
        Angle of attack at stall (rad); None for linear lift at all angles.
    max_drag : float
        Drag coefficient with the flow normal to the chord (flat-plate value about 2).
    compressibility : str
        ``prandtl_glauert`` or ``none``.
    drag_divergence_mach : float or None
        Mach number of drag divergence; None for no drag rise.
    thickness_ratio : float or None
        Thickness over chord.
    """

    name: str
    lift_slope: float
    cd0: float
    zero_lift_angle: float = 0.0
    cd1: float = 0.0
    cd2: float = 0.0
    cm0: float = 0.0
    stall_angle: float | None = None
    max_drag: float = 2.0
    compressibility: str = "prandtl_glauert"
    drag_divergence_mach: float | None = None
    thickness_ratio: float | None = None
    provenance: str = ""
    source: str = ""

    kind = "airfoil"
    type = "analytic"


@dataclass(frozen=True, eq=False)
class TabulatedAirfoil:
    """Airfoil coefficients tabulated over angle of attack (rows) and Mach number (columns).

    Attributes
    ----------
    alpha : ndarray, shape (n_alpha,)
        Angles of attack (rad), strictly increasing, spanning -pi to pi.
    mach : ndarray, shape (n_mach,)
        Mach numbers, strictly increasing.
    cl, cd, cm : ndarray, shape (n_alpha, n_mach)
        Lift, drag and quarter-chord moment coefficients.
    """

    name: str
    alpha: np.ndarray
    mach: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    reynolds_number: float | None = None
    thickness_ratio: float | None = None
    provenance: str = ""
    source: str = ""

    kind = "airfoil"
    type = "table"


Airfoil = AnalyticAirfoil | TabulatedAirfoil


def parse_airfoil(fields: Fields, name: str) -> Airfoil:
    airfoil_type = fields.text("type", choices=AIRFOIL_TYPES)
    provenance = fields.text("provenance", "")
    thickness = fields.number("thickness_ratio", None, positive=True, upper=1.0)
    if airfoil_type == "analytic":
        airfoil = _parse_analytic(fields, name, provenance, thickness)
    else:
        airfoil = _parse_table(fields, name, provenance, thickness)
    fields.finish()
    return airfoil


def _parse_analytic(fields: Fields, name: str, provenance: str, thickness) -> AnalyticAirfoil:
    stall = fields.quantity("stall_angle", "rad", None, positive=True, upper=np.radians(45.0),
                            hint=ANGLE_HINT)
    return AnalyticAirfoil(
        name=name,
        lift_slope=fields.quantity("lift_slope", "1/rad", positive=True, upper=4.0 * np.pi,
                                   hint="; the lift slope is per radian (2*pi = 6.28 for a thin airfoil)"),
        cd0=fields.number("cd0", nonnegative=True, upper=0.5),   # 0: the ideal inviscid section
        zero_lift_angle=fields.quantity("zero_lift_angle", "rad", 0.0, lower=-np.radians(15.0),
                                        upper=np.radians(15.0), hint=ANGLE_HINT),
        cd1=fields.quantity("cd1", "1/rad", 0.0),
        cd2=fields.quantity("cd2", "1/rad**2", 0.0, nonnegative=True),
        cm0=fields.number("cm0", 0.0, lower=-0.5, upper=0.5),
        stall_angle=stall,
        max_drag=fields.number("max_drag", 2.0, positive=True, upper=3.0),
        compressibility=fields.text("compressibility", "prandtl_glauert", choices=COMPRESSIBILITY_MODELS),
        drag_divergence_mach=fields.number("drag_divergence_mach", None, positive=True, upper=1.0),
        thickness_ratio=thickness,
        provenance=provenance,
        source=fields.context.source,
    )


def _parse_table(fields: Fields, name: str, provenance: str, thickness) -> TabulatedAirfoil:
    alpha = fields.quantity_array("alpha", "rad")
    mach = fields.quantity_array("mach", None, nonnegative=True, upper=2.0)
    if np.any(np.diff(alpha) <= 0.0):
        raise fields.error("alpha", "angles of attack must increase strictly")
    if alpha[0] < -np.pi - _FULL_CIRCLE_TOLERANCE or alpha[-1] > np.pi + _FULL_CIRCLE_TOLERANCE:
        raise fields.error("alpha", "angles of attack must lie within -180 to 180 deg" + ANGLE_HINT)
    if alpha[0] > -np.pi + _FULL_CIRCLE_TOLERANCE or alpha[-1] < np.pi - _FULL_CIRCLE_TOLERANCE:
        raise fields.error(
            "alpha", f"the table must cover -180 to 180 deg (reverse flow); it covers "
            f"{np.degrees(alpha[0]):.2f} to {np.degrees(alpha[-1]):.2f} deg" + ANGLE_HINT)
    if np.any(np.diff(mach) <= 0.0):
        raise fields.error("mach", "Mach numbers must increase strictly")
    shape = (alpha.size, mach.size)
    tables = {}
    for key in ("cl", "cd", "cm"):
        table = fields.quantity_array(key, None, shape_rank=2)
        if table.shape != shape:
            raise fields.error(
                key, f"expected {shape[0]} rows (one per alpha) of {shape[1]} values (one per Mach), "
                f"got {table.shape[0]} rows of {table.shape[1]}")
        # The coefficients at -180 and +180 deg describe the same flow.
        if np.max(np.abs(table[0] - table[-1])) > 1e-3:
            raise fields.error(key, "values at -180 and +180 deg must agree (same flow direction)")
        tables[key] = table
    if np.any(tables["cd"] <= 0.0):
        raise fields.error("cd", "drag coefficients must be positive")
    return TabulatedAirfoil(
        name, alpha, mach, tables["cl"], tables["cd"], tables["cm"],
        reynolds_number=fields.number("reynolds_number", None, positive=True),
        thickness_ratio=thickness, provenance=provenance, source=fields.context.source)
