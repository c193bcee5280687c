"""Wind-tunnel trim residuals: controls (and shaft angle, rotor speed) paired with targets."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...atmosphere import SEA_LEVEL_DENSITY

# control: (units, lower, upper, description); the rotor-speed bounds are factors of the
# rotor's own speed. The collective reaches about 1.1 rad on a proprotor in cruise.
CONTROLS = {
    "collective": ("rad", -0.6, 1.5, "collective pitch at r = 0 over the built-in twist"),
    "cyclic_cos": ("rad", -0.6, 0.6, "lateral cyclic theta_1c (pitch varying as cos psi)"),
    "cyclic_sin": ("rad", -0.6, 0.6, "longitudinal cyclic theta_1s (pitch varying as sin psi)"),
    "shaft_angle": ("rad", -0.8, 0.8, "shaft angle, positive tilting the disk aft"),
    "rotor_speed": ("rad/s", 0.3, 2.0, "rotor speed"),
}
# target: (input quantity, index in it or None, units, scale kind, description)
TARGETS = {
    "thrust": ("thrust", None, "N", "force", "thrust"),
    "CT_sigma": ("CT_sigma", None, None, "one", "thrust coefficient over solidity"),
    "flap_cos": ("flapping", 1, "rad", "one", "first-harmonic flapping beta_1c"),
    "flap_sin": ("flapping", 2, "rad", "one", "first-harmonic flapping beta_1s"),
    "roll_moment": ("roll_moment", None, "N*m", "moment", "hub rolling moment"),
    "pitch_moment": ("pitch_moment", None, "N*m", "moment", "hub pitching moment"),
    "propulsive_force": ("propulsive_force", None, "N", "force", "propulsive force"),
    "lift": ("lift", None, "N", "force", "lift in wind axes"),
    "torque": ("torque", None, "N*m", "moment", "mean shaft torque"),
}


class WindTunnelTrimComp(om.ImplicitComponent):
    """Trim residuals, one per control in ``trim`` (``{control: target}``):

        R = (quantity - <target>_target) / scale,

    with the scale ``rho_0 A (Omega_0 R)^2 sigma`` for forces, times R for moments, and 1 for
    CT/sigma and flapping (rad), at the rotor's own speed ``Omega_0`` and sea-level density, so
    the residuals are thrust and moment coefficients over solidity. The pairing only names the
    unknowns: Newton solves all residuals together with the response. Controls: ``collective``,
    ``cyclic_cos``, ``cyclic_sin``, ``shaft_angle``, ``rotor_speed``; targets: ``thrust``,
    ``CT_sigma``, ``flap_cos``, ``flap_sin`` (the first-harmonic flapping), ``roll_moment``,
    ``pitch_moment``, ``propulsive_force``, ``lift``, ``torque`` (zero for autorotation).
    """

    def initialize(self):
        self.options.declare("trim", types=dict, desc="control -> target")
        self.options.declare("rotor", recordable=False, desc="rotor spec (scales and rotor-speed bounds)")
        self.options.declare("solidity", types=float, desc="solidity of the scales")

    def setup(self):
        trim, rotor = self.options["trim"], self.options["rotor"]
        for control, target in trim.items():
            if control not in CONTROLS:
                raise ValueError(f"{self.msginfo}: unknown trim control '{control}' (one of {', '.join(CONTROLS)})")
            if target not in TARGETS:
                raise ValueError(f"{self.msginfo}: unknown trim target '{target}' (one of {', '.join(TARGETS)})")
        if len(set(trim.values())) != len(trim):
            raise ValueError(f"{self.msginfo}: each trim target may be used once, got {trim}")
        force = SEA_LEVEL_DENSITY * rotor.disk_area * rotor.tip_speed**2 * self.options["solidity"]
        self.scales = {"force": force, "moment": force * rotor.radius, "one": 1.0}
        added = set()
        for control, target in trim.items():
            units, lower, upper, desc = CONTROLS[control]
            if control == "rotor_speed":
                lower, upper, value = lower * rotor.rotor_speed, upper * rotor.rotor_speed, rotor.rotor_speed
            else:
                value = 0.0
            self.add_output(control, val=value, units=units, lower=lower, upper=upper, desc=desc)
            quantity, index, q_units, _, q_desc = TARGETS[target]
            if quantity not in added:
                self.add_input(quantity, val=np.zeros(3) if quantity == "flapping" else 0.0, units=q_units, desc=q_desc)
                added.add(quantity)
            self.add_input(f"{target}_target", val=0.0, units=q_units, desc=f"target {q_desc}")
        for control, target in trim.items():
            quantity, index, _, scale, _ = TARGETS[target]
            self.declare_partials(control, quantity, rows=[0], cols=[index or 0], val=1.0 / self.scales[scale])
            self.declare_partials(control, f"{target}_target", val=-1.0 / self.scales[scale])

    def apply_nonlinear(self, inputs, outputs, residuals):
        for control, target in self.options["trim"].items():
            quantity, index, _, scale, _ = TARGETS[target]
            value = inputs[quantity][index or 0]
            residuals[control] = (value - inputs[f"{target}_target"][0]) / self.scales[scale]
