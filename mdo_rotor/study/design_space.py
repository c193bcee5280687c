"""Coded design spaces: the physical variables of a response-surface study and their coding.

A central composite or factorial design, a quadratic response surface and the optimizer on it
all work in coded variables ``x``, related to the physical design ``p`` by

    p = p_0 + s x                                                                   (coding)

with ``p_0`` the centre (usually the baseline design) and ``s`` the physical change per coded
unit. ``x = +-1`` are the factorial levels; the optimizer searches the box ``|x_i| <= bound``
(for example the axial distance of a central composite design).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CodedDesignSpace:
    """Physical design ``p = center + scale x`` over the coded box ``|x_i| <= bound``.

    Parameters
    ----------
    variables : tuple of str
        Names of the physical design variables (promoted inputs of the analysis).
    center : tuple of float
        ``p_0``, the physical design at ``x = 0`` (in the variables' units).
    scale : tuple of float
        ``s``, physical change per coded unit (same units); positive.
    bound : float
        Coded half-width of the optimization box.
    name, description : str
        Label and one-line description (for reports).
    positive : bool
        Physical designs must be positive (stiffness, mass): :meth:`check_design` refuses others.
    """

    variables: tuple
    center: tuple
    scale: tuple
    bound: float = 1.0
    name: str = "design space"
    description: str = ""
    positive: bool = False

    def __post_init__(self):
        size = len(self.variables)
        if size == 0 or len(set(self.variables)) != size:
            raise ValueError(f"design space '{self.name}': variables must be distinct names, got {self.variables!r}")
        for label, values in (("center", self.center), ("scale", self.scale)):
            array = np.asarray(values, dtype=float)
            if array.shape != (size,) or not np.all(np.isfinite(array)):
                raise ValueError(f"design space '{self.name}': {label} must be {size} finite values "
                                 f"({', '.join(self.variables)}), got {values!r}")
        if np.any(np.asarray(self.scale, dtype=float) <= 0.0):
            raise ValueError(f"design space '{self.name}': every scale must be positive, got {self.scale!r}")
        if not (isinstance(self.bound, int | float) and np.isfinite(self.bound) and self.bound > 0.0):
            raise ValueError(f"design space '{self.name}': bound must be a positive coded half-width, "
                             f"got {self.bound!r}")

    @property
    def size(self) -> int:
        return len(self.variables)

    @property
    def center_array(self) -> np.ndarray:
        return np.array(self.center, dtype=float)

    @property
    def scale_array(self) -> np.ndarray:
        return np.array(self.scale, dtype=float)

    def check_coded(self, coded, label: str = "coded design") -> np.ndarray:
        """``coded`` as a finite vector of :attr:`size` values, or a ValueError naming the problem."""
        vector = np.asarray(coded, dtype=float)
        if vector.shape != (self.size,):
            raise ValueError(f"{label} must have {self.size} values ({', '.join(self.variables)}), "
                             f"got shape {vector.shape}")
        if not np.all(np.isfinite(vector)):
            raise ValueError(f"{label} must be finite, got {vector.tolist()}")
        return vector

    def check_design(self, design) -> np.ndarray:
        """The physical vector of ``design``: a mapping by variable name or :attr:`size` values in
        the order of :attr:`variables`; finite, and positive when :attr:`positive`."""
        if isinstance(design, Mapping):
            missing = [name for name in self.variables if name not in design]
            extra = sorted(set(design) - set(self.variables))
            if missing or extra:
                raise ValueError(f"a design needs exactly {list(self.variables)}; missing {missing}, "
                                 f"unknown {extra}")
            design = [design[name] for name in self.variables]
        vector = self.check_coded(design, "design")
        if self.positive and np.any(vector <= 0.0):
            bad = [name for name, value in zip(self.variables, vector) if value <= 0.0]
            raise ValueError(f"the design variables must be positive; {', '.join(bad)} are not: {vector.tolist()}")
        return vector

    def to_physical(self, coded) -> np.ndarray:
        """Physical design of coded ``x``: ``p = p_0 + s x``."""
        return self.center_array + self.scale_array * self.check_coded(coded)

    def to_coded(self, design) -> np.ndarray:
        """Coded ``x`` of a physical design (mapping by name or values in order)."""
        return (self.check_design(design) - self.center_array) / self.scale_array

    def as_dict(self, physical) -> dict:
        """``{variable: float}`` of a physical vector."""
        return dict(zip(self.variables, (float(v) for v in np.asarray(physical, dtype=float))))

    def physical_bounds(self, level: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Physical lower and upper bounds at coded ``-level`` and ``+level`` (default :attr:`bound`)."""
        level = self.bound if level is None else float(level)
        return self.to_physical(-level * np.ones(self.size)), self.to_physical(level * np.ones(self.size))

    def add_design_vars(self, model, level: float | None = None) -> None:
        """Add the physical variables to ``model`` as design variables bounded at coded
        ``+-level`` (default :attr:`bound`; ``level=1`` for the factorial points a
        :class:`~mdo_rotor.optimization.doe.CentralCompositeGenerator` maps to the bounds)."""
        lower, upper = self.physical_bounds(level)
        for name, low, high in zip(self.variables, lower, upper):
            model.add_design_var(name, lower=low, upper=high)

    def at_bound(self, coded, tolerance: float = 1e-6) -> list:
        """Per variable: whether coded ``x_i`` lies on ``+-bound`` (within ``tolerance``)."""
        return [bool(abs(abs(float(x)) - self.bound) < tolerance) for x in self.check_coded(coded)]


def percent_change(value, reference) -> float:
    """``100 (value/reference - 1)``; NaN (None in ``results.json``) for a zero reference."""
    if float(reference) == 0.0:
        return float("nan")
    return 100.0 * (float(value) / float(reference) - 1.0)
