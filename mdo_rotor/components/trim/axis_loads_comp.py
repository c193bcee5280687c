"""One blade's loads at the rotation axis: the root loads moved inboard along the rigid hub arm.

An articulated blade's flap and lag moments vanish at its hinges; what it puts into the hub, in
the rotating frame, are its root shears and the moments of those shears about the rotation axis.
Those are the loads this component gives: the reading the seed 001 study takes of the report's
"root" flap and lag moments of an articulated blade, which are not zero (docs/theory/blade_design.md).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om


def transfer_matrix(offset: float) -> np.ndarray:
    """``T`` (6, 6) with ``[F, M]_axis = T [F, M]_root`` for the blade frame (x radial, y lead,
    z up) and the root ``offset`` (m) out along x: forces unchanged, ``M_axis = M_root + r x F``
    with ``r = (offset, 0, 0)``, i.e. ``My -= offset Fz`` and ``Mz += offset Fy``."""
    matrix = np.eye(6)
    matrix[4, 2] = -offset
    matrix[5, 1] = offset
    return matrix


class BladeLoadsAtAxisComp(om.ExplicitComponent):
    """The harmonics of one blade's loads at the rotation axis (rotating frame) from those at its
    structural root (``root_loads_cos``, ``root_loads_sin`` of :class:`RotorLoadsComp`, harmonics
    0..``max_harmonic`` by ``[Fx, Fy, Fz, Mx, My, Mz]``, N and N m): ``axis_loads_cos``,
    ``axis_loads_sin`` (:func:`transfer_matrix` applied to each harmonic) and the amplitudes
    ``axis_loads_nrev`` (``sqrt(cos^2 + sin^2)``; the 0/rev entry the signed mean). Analytic
    partials; an amplitude's derivative is taken as zero where the amplitude is zero."""

    def initialize(self):
        self.options.declare("max_harmonic", types=int, lower=0, desc="highest harmonic of the root loads")
        self.options.declare("offset", types=float, lower=0.0, desc="structural root's distance from the axis (m)")

    def setup(self):
        shape = (self.options["max_harmonic"] + 1, 6)
        self.matrix = transfer_matrix(self.options["offset"])
        jacobian = np.kron(np.eye(shape[0]), self.matrix)             # row-major (harmonic, component)
        for part in ("cos", "sin"):
            self.add_input(f"root_loads_{part}", val=np.zeros(shape), units=None,
                           desc=f"{part} coefficients of the root loads (N, N m)")
            self.add_output(f"axis_loads_{part}", val=np.zeros(shape), units=None,
                            desc=f"{part} coefficients of the loads at the axis (N, N m)")
            rows, cols = np.nonzero(jacobian)
            self.declare_partials(f"axis_loads_{part}", f"root_loads_{part}", rows=rows, cols=cols,
                                  val=jacobian[rows, cols])
        self.add_output("axis_loads_nrev", val=np.zeros(shape), units=None,
                        desc="amplitudes of the loads at the axis (N, N m; 0/rev: the mean)")
        self.declare_partials("axis_loads_nrev", ["root_loads_cos", "root_loads_sin"], rows=rows, cols=cols)
        self.pattern = (rows, cols)

    def _coefficients(self, inputs):
        return (inputs["root_loads_cos"] @ self.matrix.T, inputs["root_loads_sin"] @ self.matrix.T)

    def compute(self, inputs, outputs):
        cos, sin = self._coefficients(inputs)
        outputs["axis_loads_cos"], outputs["axis_loads_sin"] = cos, sin
        amplitude = np.sqrt(cos**2 + sin**2)
        amplitude[0] = cos[0]
        outputs["axis_loads_nrev"] = amplitude

    def compute_partials(self, inputs, partials):
        cos, sin = self._coefficients(inputs)
        amplitude = np.sqrt(cos**2 + sin**2)
        safe = np.where(amplitude > 0.0, amplitude, 1.0)
        d_cos, d_sin = np.where(amplitude > 0.0, cos / safe, 0.0), np.where(amplitude > 0.0, sin / safe, 0.0)
        d_cos[0], d_sin[0] = 1.0, 0.0                                  # the 0/rev entry is the mean
        rows, cols = self.pattern
        harmonic, component = np.divmod(rows, 6)
        source = cols % 6
        weight = self.matrix[component, source]
        partials["axis_loads_nrev", "root_loads_cos"] = d_cos[harmonic, component] * weight
        partials["axis_loads_nrev", "root_loads_sin"] = d_sin[harmonic, component] * weight
