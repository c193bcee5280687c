"""BEMT as OpenMDAO components: inflow angles (implicit) and integrated rotor performance."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec
from . import bemt

SCALARS = {
    "collective": ("rad", "collective pitch, added to the twist distribution"),
    "rotor_speed": ("rad/s", "rotor speed"),
    "axial_speed": ("m/s", "flow speed through the disk from the front (climb or flight speed)"),
    "density": ("kg/m**3", "air density"),
    "speed_of_sound": ("m/s", "speed of sound"),
}
PERFORMANCE = {
    "thrust": ("N", "rotor thrust"),
    "torque": ("N*m", "rotor shaft torque"),
    "power": ("W", "shaft power, torque times rotor speed"),
    "induced_power": ("W", "sum of induced velocity times annulus thrust"),
    "profile_power": ("W", "power dissipated by profile drag, drag times resultant velocity"),
    "swirl_power": ("W", "power left in the wake's swirl, disk swirl velocity times torque over radius"),
    "CT": (None, "thrust coefficient T/(rho pi R^2 (Omega R)^2)"),
    "CP": (None, "power coefficient P/(rho pi R^2 (Omega R)^3)"),
    "CT_sigma": (None, "thrust coefficient over solidity"),
    "CP_sigma": (None, "power coefficient over solidity"),
    "figure_of_merit": (None, "CT^1.5/(sqrt(2) CP), the hover figure of merit"),
    "propulsive_efficiency": (None, "T V / P, the axial-flight propulsive efficiency"),
}
STEP = 1e-30
LOAD_TOTALS = ("thrust", "torque", "induced_power", "profile_power", "swirl_power")
KERNEL_OPTIONS = ("tip_loss", "root_loss", "small_angle", "swirl_drag")


def _declare_options(comp):
    comp.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with chord and airfoils")
    comp.options.declare("num_radial", types=int, default=40, lower=2, desc="blade-element annuli")
    comp.options.declare("tip_loss", types=bool, default=True, desc="Prandtl tip loss")
    comp.options.declare("root_loss", types=bool, default=False, desc="Prandtl root loss")
    comp.options.declare("small_angle", types=bool, default=False, desc="classical small-angle helicopter BEMT")
    comp.options.declare("swirl_drag", types=bool, default=True,
                         desc="the profile drag's torque in the swirl momentum balance (CCBlade's and AeroDyn's "
                              "default); without, the swirl is that of the lift")


def _kernel_options(comp) -> dict:
    return {key: comp.options[key] for key in KERNEL_OPTIONS}


class BEMTInflowComp(om.ImplicitComponent):
    """Inflow angle of every annulus, the root of the BEMT residual (``bemt.residual``).

    ``solve_nonlinear`` finds each annulus's root by bisection and Newton polishing, so the
    component converges by itself inside a Newton solver with ``solve_subsystems=True``; no
    thrusting solution raises ``AnalysisError`` naming the annuli. Partials by complex step, one
    evaluation for the diagonal block and one per scalar input.
    """

    def initialize(self):
        _declare_options(self)

    def setup(self):
        self.geometry = bemt.geometry_of(self.options["rotor"], self.options["num_radial"])
        n = self.options["num_radial"]
        for name in ("collective", "rotor_speed", "axial_speed", "speed_of_sound"):
            units, desc = SCALARS[name]
            self.add_input(name, val=1.0, units=units, desc=desc)
        self.add_output("phi", val=np.full(n, 0.05), units="rad", desc="inflow angle of each annulus")

    def setup_partials(self):
        n = self.options["num_radial"]
        self.declare_partials("phi", "phi", rows=np.arange(n), cols=np.arange(n))
        self.declare_partials("phi", ["collective", "rotor_speed", "axial_speed", "speed_of_sound"],
                              rows=np.arange(n), cols=np.zeros(n, dtype=int))

    def _args(self, inputs):
        return (inputs["collective"][0], inputs["rotor_speed"][0], inputs["axial_speed"][0],
                inputs["speed_of_sound"][0], _kernel_options(self))

    def apply_nonlinear(self, inputs, outputs, residuals):
        residuals["phi"] = bemt.residual(self.geometry, outputs["phi"], *self._args(inputs))

    def solve_nonlinear(self, inputs, outputs):
        try:
            outputs["phi"] = bemt.solve_inflow(self.geometry, *self._args(inputs))
        except ValueError as problem:
            raise om.AnalysisError(f"{self.msginfo}: {problem}") from None

    def linearize(self, inputs, outputs, partials):
        args = list(self._args(inputs))
        phi = outputs["phi"]
        partials["phi", "phi"] = np.imag(bemt.residual(self.geometry, phi + 1j * STEP, *args)) / STEP
        for position, name in enumerate(("collective", "rotor_speed", "axial_speed", "speed_of_sound")):
            perturbed = list(args)
            perturbed[position] = args[position] + 1j * STEP
            partials["phi", name] = np.imag(bemt.residual(self.geometry, phi, *perturbed)) / STEP


def performance(geometry, phi, collective, rotor_speed, axial_speed, density, speed_of_sound,
                options, solidity):
    """Integrated performance (dict of scalars, complex-step safe) and the per-annulus loads."""
    loads = bemt.annulus_loads(geometry, phi, collective, rotor_speed, axial_speed, density,
                               speed_of_sound, options)
    totals = {name: np.sum(loads[name]) for name in LOAD_TOTALS}
    return derived(totals, rotor_speed, axial_speed, density, geometry.radius, solidity), loads


def derived(totals, rotor_speed, axial_speed, density, radius, solidity):
    """Power, coefficients, figure of merit and efficiency from thrust, torque and the powers."""
    area = np.pi * radius**2
    tip = rotor_speed * radius
    power = totals["torque"] * rotor_speed
    ct = totals["thrust"] / (density * area * tip**2)
    cp = power / (density * area * tip**3)
    positive_ct = np.where(np.real(ct) > 0.0, ct, 0.0 * ct)
    return {**totals, "power": power, "CT": ct, "CP": cp, "CT_sigma": ct / solidity, "CP_sigma": cp / solidity,
            "figure_of_merit": positive_ct**1.5 / (np.sqrt(2.0) * cp),
            "propulsive_efficiency": totals["thrust"] * axial_speed / power}


class BEMTPerformanceComp(om.ExplicitComponent):
    """Thrust, torque, power, coefficients, figure of merit and propulsive efficiency from the
    annulus inflow angles (see :mod:`bemt`). ``solidity`` defaults to the rotor's thrust-weighted
    solidity. Partials by complex step: each annulus's loads depend on its own inflow angle
    only, so one evaluation gives the whole row."""

    def initialize(self):
        _declare_options(self)
        self.options.declare("solidity", types=float, default=None, allow_none=True,
                             desc="solidity for CT/sigma, CP/sigma (default: the rotor's)")

    def setup(self):
        rotor = self.options["rotor"]
        self.geometry = bemt.geometry_of(rotor, self.options["num_radial"])
        self.solidity = self.options["solidity"] or rotor.solidity()
        self.add_input("phi", val=np.full(self.options["num_radial"], 0.05), units="rad", desc="annulus inflow angles")
        for name, (units, desc) in SCALARS.items():
            self.add_input(name, val=1.0, units=units, desc=desc)
        for name, (units, desc) in PERFORMANCE.items():
            self.add_output(name, val=1.0, units=units, desc=desc)

    def setup_partials(self):
        self.declare_partials(list(PERFORMANCE), ["phi", *SCALARS])

    def _evaluate(self, phi, scalars):
        return performance(self.geometry, phi, scalars["collective"], scalars["rotor_speed"],
                           scalars["axial_speed"], scalars["density"], scalars["speed_of_sound"],
                           _kernel_options(self), self.solidity)

    def compute(self, inputs, outputs):
        scalars = {name: inputs[name][0] for name in SCALARS}
        values, _ = self._evaluate(inputs["phi"], scalars)
        for name in PERFORMANCE:
            outputs[name] = values[name]

    def compute_partials(self, inputs, partials):
        scalars = {name: inputs[name][0] for name in SCALARS}
        phi = inputs["phi"]
        # Per-annulus loads with every angle stepped at once, then the chain through the totals.
        _, loads = self._evaluate(phi + 1j * STEP, scalars)
        d_totals = {name: np.imag(loads[name]) / STEP for name in LOAD_TOTALS}
        base, _ = self._evaluate(phi, scalars)
        base_totals = {name: base[name] for name in d_totals}
        args = (scalars["rotor_speed"], scalars["axial_speed"], scalars["density"], self.geometry.radius, self.solidity)
        d_phi = {name: np.zeros_like(phi) for name in PERFORMANCE}
        for total in d_totals:
            stepped = derived({**base_totals, total: base_totals[total] + 1j * STEP}, *args)
            for name in PERFORMANCE:
                d_phi[name] += np.imag(stepped[name]) / STEP * d_totals[total]
        for name in PERFORMANCE:
            partials[name, "phi"] = d_phi[name]
        for scalar in SCALARS:
            stepped, _ = self._evaluate(phi, {**scalars, scalar: scalars[scalar] + 1j * STEP})
            for name in PERFORMANCE:
                partials[name, scalar] = np.imag(stepped[name]) / STEP
