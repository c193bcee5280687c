"""Attached-flow unsteady aerodynamics: circulatory lag (deficiency) states in a periodic
(time-spectral) response.

The circulatory lift builds up after a step in angle of attack as Wagner's function, in the
two-exponential form of R. T. Jones, ``phi(s) = 1 - A1 exp(-b1 beta^2 s) - A2 exp(-b2 beta^2 s)``
with ``A1, A2, b1, b2 = 0.165, 0.335, 0.0455, 0.3`` (Leishman, Principles of Helicopter
Aerodynamics, 2006, Eq. 8.105), in semichords travelled ``s = 2 U t / c``; the factor
``beta^2 = 1 - M^2`` is Leishman & Beddoes' compressibility scaling of the indicial time
("A semi-empirical model for dynamic stall", JAHS 34(3), 1989). In frequency domain the model
is ``C(k) = 1 - sum A_i i k/(i k + b_i beta^2)``, R. T. Jones' approximation of Theodorsen's
function. The effective angle is ``alpha_e = alpha_qs - X1 - X2`` with deficiency states obeying

    dX_i/dt + b_i beta^2 (2 U / c) X_i = A_i d(alpha_qs)/dt.

In a periodic steady state sampled at N equally spaced azimuths, ``d/dt = Omega D`` with the
spectral derivative matrix D, so the states are the roots of the residuals

    R_i = Omega D X_i + b_i beta^2 (2 U/c) X_i - A_i Omega D alpha_qs

at every radial station (D acting along azimuth). A steady angle gives X = 0 (quasi-steady);
an oscillating one is attenuated and delayed as by Theodorsen's function. The non-circulatory
part is the incompressible apparent mass of :mod:`sectional`; Leishman & Beddoes' compressible
impulsive terms are not modelled (at rotor harmonics their time constant c/a is short and they
act nearly quasi-statically).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec
from ...utils.spectral import derivative_matrix

A_COEFFICIENTS = (0.165, 0.335)
B_COEFFICIENTS = (0.0455, 0.3)


def lag_residuals(states, alpha_qs, velocity, mach, chord, rotor_speed, D):
    """Residuals (2, N, n_radial) of the two lag states (2, N, n_radial)."""
    beta2 = 1.0 - np.minimum(mach, 0.95) ** 2
    rate = rotor_speed * np.einsum("jk,kr->jr", D, alpha_qs)
    out = []
    for i, (a, b) in enumerate(zip(A_COEFFICIENTS, B_COEFFICIENTS)):
        x = states[i]
        out.append(rotor_speed * np.einsum("jk,kr->jr", D, x) + b * beta2 * 2.0 * velocity / chord * x - a * rate)
    return np.stack(out)


class AttachedFlowLagComp(om.ImplicitComponent):
    """The two circulatory lag states at every (azimuth, radial) point of a
    periodic response (see the module docstring). Linear in the states; analytic partials."""

    def initialize(self):
        self.options.declare("num_azimuth", types=int, lower=3, desc="equally spaced azimuth points")
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with a chord")
        self.options.declare("r_over_R", types=np.ndarray, desc="radial stations")

    def setup(self):
        nn, x = self.options["num_azimuth"], self.options["r_over_R"]
        self.shape = (nn, x.size)
        self.chord = np.broadcast_to(self.options["rotor"].chord(x), self.shape)
        self.D = derivative_matrix(nn)
        for name, units, desc in (("alpha_qs", "rad", "quasi-steady circulatory angle"),
                                  ("velocity", "m/s", "resultant normal velocity"),
                                  ("mach", None, "normal Mach number")):
            self.add_input(name, val=np.zeros(self.shape) if name != "velocity" else np.ones(self.shape),
                           units=units, desc=desc)
        self.add_input("rotor_speed", val=1.0, units="rad/s", desc="rotor speed")
        for i in (1, 2):
            self.add_output(f"lag_state_{i}", val=np.zeros(self.shape), units="rad", desc=f"lag state X{i}")

    def setup_partials(self):
        nn, nr = self.shape
        index = np.arange(nn * nr).reshape(nn, nr)
        # D couples the azimuths of one radial station: rows (j, r), cols (k, r).
        rows = np.repeat(index[:, None, :], nn, axis=1).ravel()
        cols = np.repeat(index[None, :, :], nn, axis=0).ravel()
        self._coupled = (rows, cols)
        diagonal = np.arange(nn * nr)
        for i in (1, 2):
            state = f"lag_state_{i}"
            self.declare_partials(state, state, rows=rows, cols=cols)
            self.declare_partials(state, "alpha_qs", rows=rows, cols=cols)
            self.declare_partials(state, ["velocity", "mach"], rows=diagonal, cols=diagonal)
            self.declare_partials(state, "rotor_speed", rows=diagonal, cols=np.zeros(nn * nr, dtype=int))

    def apply_nonlinear(self, inputs, outputs, residuals):
        states = np.stack([outputs["lag_state_1"], outputs["lag_state_2"]])
        r = lag_residuals(states, inputs["alpha_qs"], inputs["velocity"], inputs["mach"], self.chord,
                          inputs["rotor_speed"][0], self.D)
        residuals["lag_state_1"], residuals["lag_state_2"] = r[0], r[1]

    def solve_nonlinear(self, inputs, outputs):
        """Each radial station's states solve a linear N x N system."""
        nn, nr = self.shape
        omega = inputs["rotor_speed"][0]
        beta2 = 1.0 - np.minimum(inputs["mach"], 0.95) ** 2
        rate = omega * self.D @ inputs["alpha_qs"]
        for i, (a, b) in enumerate(zip(A_COEFFICIENTS, B_COEFFICIENTS)):
            decay = b * beta2 * 2.0 * inputs["velocity"] / self.chord
            solution = np.empty(self.shape)
            for r in range(nr):
                solution[:, r] = np.linalg.solve(omega * self.D + np.diag(decay[:, r]), a * rate[:, r])
            outputs[f"lag_state_{i + 1}"] = solution

    def linearize(self, inputs, outputs, partials):
        nn, nr = self.shape
        omega = inputs["rotor_speed"][0]
        mach = inputs["mach"]
        capped = mach < 0.95
        beta2 = 1.0 - np.minimum(mach, 0.95) ** 2
        velocity = inputs["velocity"]
        identity = np.eye(nn)
        block = np.repeat((omega * self.D)[:, :, None], nr, axis=2)          # (j, k, r)
        for i, (a, b) in enumerate(zip(A_COEFFICIENTS, B_COEFFICIENTS)):
            state = f"lag_state_{i + 1}"
            x = outputs[state]
            decay = b * beta2 * 2.0 * velocity / self.chord
            dstate = block + identity[:, :, None] * decay[:, None, :]
            partials[state, state] = np.transpose(dstate, (0, 1, 2)).ravel()
            partials[state, "alpha_qs"] = (-a * block).ravel()
            partials[state, "velocity"] = (b * beta2 * 2.0 / self.chord * x).ravel()
            partials[state, "mach"] = (np.where(capped, -2.0 * mach, 0.0) * b * 2.0 * velocity / self.chord * x).ravel()
            partials[state, "rotor_speed"] = (self.D @ x - a * (self.D @ inputs["alpha_qs"])).ravel()
