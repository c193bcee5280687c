"""Inflow of the trimmed rotor: the induced-inflow states of every model (uniform momentum,
Glauert; linear, Drees; steady Pitt-Peters) and the flight state they see."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import inflow

INFLOW_MODELS = ("uniform", "linear", "pitt_peters")


class InflowStatesComp(om.ImplicitComponent):
    """Induced inflow of a rotor in forward flight as three states, for every inflow model:

        lambda_i(psi, r) = inflow_0 + (r/R) (inflow_sin sin psi + inflow_cos cos psi)

    (positive down, over the tip speed), with the total inflow ratio ``lambda = normal_flow_ratio
    + inflow_0`` (the free stream's component along the shaft, positive down, plus the mean
    induced inflow). Residuals by ``model``:

    - ``uniform``: Glauert's momentum inflow ``inflow_0 = kappa CT/(2 sqrt(mu^2 + lambda^2))``,
      no gradients;
    - ``linear``: the same mean with Drees' gradients ``inflow_cos = k_x inflow_0``,
      ``inflow_sin = k_y inflow_0`` (``inflow.drees_coefficients``);
    - ``pitt_peters``: the steady Pitt-Peters states ``L [CT, C_roll, C_pitch]``
      (``inflow.pitt_peters_gain``) from the aerodynamic thrust and lift moments.

    The momentum balances are residuals multiplied through by their mass-flow parameters,
    ``2 inflow_0 sqrt(mu^2 + lambda^2) - kappa CT`` (``inflow.momentum_residual``) and the rows of
    ``inflow.pitt_peters_residuals``: the same roots, but finite slopes where the thrust and the
    flow through the disk vanish in hover, so that Newton solves zero and negative thrust too
    (with the wake skew of a negative thrust that of its mirror image, ``inflow.wake_skew``).
    Partials by complex step (three residuals of a few scalars).
    """

    def initialize(self):
        self.options.declare("model", default="uniform", values=INFLOW_MODELS, desc="inflow model")
        self.options.declare("induced_factor", types=float, default=1.0, lower=0.5,
                             desc="induced power factor kappa (uniform and linear)")

    def setup(self):
        for name, desc in (("CT", "aerodynamic thrust coefficient"),
                           ("C_roll", "lift roll moment coefficient, positive more lift on the advancing side"),
                           ("C_pitch", "lift pitch moment coefficient, positive more lift aft"),
                           ("advance_ratio", "advance ratio in the hub plane"),
                           ("normal_flow_ratio", "free stream along the shaft over tip speed, positive down")):
            self.add_input(name, val=0.005 if name == "CT" else 0.0, desc=desc)
        self.add_output("inflow_0", val=0.05, desc="mean induced inflow ratio")
        self.add_output("inflow_sin", val=0.0, desc="lateral induced inflow gradient (sin psi)")
        self.add_output("inflow_cos", val=0.0, desc="longitudinal induced inflow gradient (cos psi)")
        self.declare_partials(["inflow_0", "inflow_sin", "inflow_cos"], "*", method="cs")

    def apply_nonlinear(self, inputs, outputs, residuals):
        mu = inputs["advance_ratio"][0]
        lam0, lam_s, lam_c = outputs["inflow_0"][0], outputs["inflow_sin"][0], outputs["inflow_cos"][0]
        total = inputs["normal_flow_ratio"][0] + lam0
        model, kappa = self.options["model"], self.options["induced_factor"]
        if model == "pitt_peters":
            loading = (inputs["CT"][0], inputs["C_roll"][0], inputs["C_pitch"][0])
            residuals["inflow_0"], residuals["inflow_sin"], residuals["inflow_cos"] = \
                inflow.pitt_peters_residuals((lam0, lam_s, lam_c), loading, mu, total)
            return
        residuals["inflow_0"] = inflow.momentum_residual(lam0, total, mu, inputs["CT"][0], kappa)
        if model == "linear":
            k_x, k_y = inflow.drees_coefficients(mu, total, lam0)
            residuals["inflow_sin"], residuals["inflow_cos"] = lam_s - k_y * lam0, lam_c - k_x * lam0
        else:
            residuals["inflow_sin"], residuals["inflow_cos"] = lam_s, lam_c

    def guess_nonlinear(self, inputs, outputs, residuals):
        # zero and negative inflow are states (zero and negative thrust); only a failed solve is reset
        if not np.isfinite(outputs["inflow_0"][0]):
            outputs["inflow_0"] = np.sqrt(max(inputs["CT"][0], 1e-6) / 2.0)


class FlightStateComp(om.ExplicitComponent):
    """Advance ratio and the free stream's normal flow through a rotor at shaft angle
    ``alpha_s`` (positive tilting the disk aft, Johnson's convention):
    ``mu = V cos(alpha_s)/(Omega R)`` and ``normal_flow_ratio = -V sin(alpha_s)/(Omega R)``
    (positive down through the disk). Analytic partials."""

    def initialize(self):
        self.options.declare("radius", types=float, desc="rotor radius (m)")

    def setup(self):
        self.add_input("flight_speed", val=0.0, units="m/s", desc="free-stream speed")
        self.add_input("shaft_angle", val=0.0, units="rad", desc="shaft angle, positive tilting the disk aft")
        self.add_input("rotor_speed", val=1.0, units="rad/s", desc="rotor speed")
        self.add_output("advance_ratio", val=0.0, desc="V cos(alpha_s)/(Omega R)")
        self.add_output("normal_flow_ratio", val=0.0, desc="-V sin(alpha_s)/(Omega R), positive down")
        self.declare_partials(["advance_ratio", "normal_flow_ratio"], ["flight_speed", "shaft_angle", "rotor_speed"])

    def compute(self, inputs, outputs):
        V, alpha, tip = inputs["flight_speed"][0], inputs["shaft_angle"][0], inputs["rotor_speed"][0] * self.options["radius"]
        outputs["advance_ratio"] = V * np.cos(alpha) / tip
        outputs["normal_flow_ratio"] = -V * np.sin(alpha) / tip

    def compute_partials(self, inputs, partials):
        V, alpha, omega = inputs["flight_speed"][0], inputs["shaft_angle"][0], inputs["rotor_speed"][0]
        tip = omega * self.options["radius"]
        for name, value in (("advance_ratio", np.cos(alpha)), ("normal_flow_ratio", -np.sin(alpha))):
            partials[name, "flight_speed"] = value / tip
            partials[name, "rotor_speed"] = -V * value / (tip * omega)
        partials["advance_ratio", "shaft_angle"] = -V * np.sin(alpha) / tip
        partials["normal_flow_ratio", "shaft_angle"] = -V * np.cos(alpha) / tip
