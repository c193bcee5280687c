"""Vibration and dynamic-load indices of a rotor from its load harmonics (Murugan & Ganguli,
J. Aircraft 42(4), 2005, Eqs. 7-9):

    J_v  = |F^Np| / F_ref + |M^Np| / M_ref     fixed-frame hub loads at the blade passage N_b/rev
    J_dn = |F^np| / F_ref + |M^np| / M_ref     rotating-frame blade-root loads at n/rev

with ``F_ref = m0 Omega^2 R^2`` and ``M_ref = m0 Omega^2 R^3`` in the paper. ``|F^np| =
sqrt(sum_i (a_in^2 + b_in^2))`` over the three forces (likewise the moments), ``a_in`` and
``b_in`` the cos and sin coefficients of load ``i`` in ``x(psi) = a_0 + sum_n (a_n cos n psi +
b_n sin n psi)`` as ``RotorLoadsComp`` fits them: the Euclidean norm of the three components'
n/rev amplitudes (half the peak-to-peak of that harmonic).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om


def load_index(cos, sin, harmonic: int, force_reference: float, moment_reference: float):
    """``|F^np|/F_ref + |M^np|/M_ref`` of the n/rev harmonic (Eqs. 7-9) and its gradients.

    Parameters
    ----------
    cos, sin : array, shape (H + 1, 6)
        Harmonic coefficients 0..H of ``[Fx, Fy, Fz, Mx, My, Mz]`` (N, N*m).
    harmonic : int
        ``n``, at most ``H``.
    force_reference, moment_reference : float
        N and N*m.

    Returns
    -------
    value : float
    d_cos, d_sin : ndarray, shape (6,)
        Derivatives with respect to row ``n`` of ``cos`` and ``sin`` (zero where a norm is zero).
    """
    cos, sin = np.asarray(cos), np.asarray(sin)
    if cos.ndim != 2 or cos.shape[1] != 6 or sin.shape != cos.shape:
        raise ValueError(f"cos and sin must both be (harmonics, 6), got {cos.shape} and {sin.shape}")
    if not 0 < harmonic < cos.shape[0]:
        raise ValueError(f"harmonic {harmonic} is not among the 1..{cos.shape[0] - 1}/rev coefficients given")
    dtype = np.result_type(cos, sin, float)          # complex under complex step
    value, d_cos, d_sin = 0.0, np.zeros(6, dtype=dtype), np.zeros(6, dtype=dtype)
    for part, reference in ((slice(0, 3), force_reference), (slice(3, 6), moment_reference)):
        a, b = cos[harmonic, part], sin[harmonic, part]
        norm = np.sqrt(np.sum(a * a + b * b))
        value = value + norm / reference
        if norm.real > 0.0:
            d_cos[part], d_sin[part] = a / (norm * reference), b / (norm * reference)
    return value, d_cos, d_sin


class HubLoadIndexComp(om.ExplicitComponent):
    """Vibration index J_v (Eq. 7, fixed-frame hub loads at ``vibration_harmonic``/rev) and the
    blade-root dynamic-load indices J_dn (Eqs. 8-9, rotating frame, ``n`` in ``root_harmonics``)
    from the load harmonics of ``RotorLoadsComp`` (``hub_loads_cos``/``_sin``,
    ``root_loads_cos``/``_sin``; module docstring). Analytic partials."""

    def initialize(self):
        self.options.declare("max_harmonic", types=int, lower=1, desc="highest harmonic of the inputs (2 N_b)")
        self.options.declare("vibration_harmonic", types=int, lower=1,
                             desc="n/rev of the hub loads in J_v (the blade passage frequency N_b)")
        self.options.declare("root_harmonics", types=tuple, default=(1, 2),
                             desc="n/rev of the root loads, one output J_d<n> each")
        self.options.declare("force_reference", types=float, desc="m0 Omega^2 R^2 (N)")
        self.options.declare("moment_reference", types=float, desc="m0 Omega^2 R^3 (N*m)")

    def setup(self):
        h = self.options["max_harmonic"]
        harmonics = (self.options["vibration_harmonic"],) + tuple(self.options["root_harmonics"])
        if any(not isinstance(n, int) or not 0 < n <= h for n in harmonics):
            raise ValueError(f"{self.msginfo}: harmonics {harmonics} must be integers in 1..{h}")
        for frame in ("hub", "root"):
            for part in ("cos", "sin"):
                self.add_input(f"{frame}_loads_{part}", val=np.zeros((h + 1, 6)),
                               desc=f"{frame} load harmonic {part} coefficients 0..{h}/rev (N, N*m)")
        self.add_output("J_v", val=0.0, desc="4/rev hub-load vibration index, Eq. 7")
        for n in self.options["root_harmonics"]:
            self.add_output(f"J_d{n}", val=0.0, desc=f"{n}/rev blade-root load index, Eqs. 8-9")

    def _indices(self):
        yield "J_v", "hub", self.options["vibration_harmonic"]
        for n in self.options["root_harmonics"]:
            yield f"J_d{n}", "root", n

    def setup_partials(self):
        for out, frame, n in self._indices():
            cols = 6 * n + np.arange(6)
            for part in ("cos", "sin"):
                self.declare_partials(out, f"{frame}_loads_{part}", rows=np.zeros(6, dtype=int), cols=cols)

    def compute(self, inputs, outputs):
        refs = self.options["force_reference"], self.options["moment_reference"]
        for out, frame, n in self._indices():
            outputs[out] = load_index(inputs[f"{frame}_loads_cos"], inputs[f"{frame}_loads_sin"], n, *refs)[0]

    def compute_partials(self, inputs, partials):
        refs = self.options["force_reference"], self.options["moment_reference"]
        for out, frame, n in self._indices():
            _, d_cos, d_sin = load_index(inputs[f"{frame}_loads_cos"], inputs[f"{frame}_loads_sin"], n, *refs)
            partials[out, f"{frame}_loads_cos"] = d_cos
            partials[out, f"{frame}_loads_sin"] = d_sin
