"""BEMT as OpenMDAO components: inflow angles (implicit) and integrated rotor performance."""

from __future__ import annotations

from dataclasses import replace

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
PLANFORM = {"chord": ("m", "chord"), "twist": ("rad", "built-in twist (the collective adds to it)"),
            "sweep": ("rad", "sweep, aft positive")}


def declare_bemt_options(comp):
    """The options of the BEMT components and of the group that assembles them."""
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


def _add_planform(comp):
    """The annuli of the rotor and the planform inputs at their midpoints (the rotor file's
    values by default)."""
    comp.geometry = bemt.geometry_of(comp.options["rotor"], comp.options["num_radial"])
    for name, (units, desc) in PLANFORM.items():
        comp.add_input(name, val=getattr(comp.geometry, name), units=units, desc=f"{desc} at the annulus midpoints")


def geometry_with(geometry, planform):
    """``geometry`` with the chord, twist and sweep of ``planform`` (arrays per annulus)."""
    return replace(geometry, **{name: planform[name] for name in PLANFORM})


class BEMTInflowComp(om.ImplicitComponent):
    """Inflow angle of every annulus, the root of the BEMT residual (``bemt.residual``).

    ``solve_nonlinear`` finds each annulus's root by bisection and Newton polishing, so the
    component converges by itself inside a Newton solver with ``solve_subsystems=True``; no
    thrusting solution raises ``AnalysisError`` naming the annuli. The planform (``chord``,
    ``twist``, ``sweep`` per annulus) is an input. Partials by complex step, one evaluation for
    each diagonal block (the angles, each planform field) and one per scalar input.
    """

    def initialize(self):
        declare_bemt_options(self)

    def setup(self):
        _add_planform(self)
        n = self.options["num_radial"]
        for name in ("collective", "rotor_speed", "axial_speed", "speed_of_sound"):
            units, desc = SCALARS[name]
            self.add_input(name, val=1.0, units=units, desc=desc)
        self.add_output("phi", val=np.full(n, 0.05), units="rad", desc="inflow angle of each annulus")

    def setup_partials(self):
        n = self.options["num_radial"]
        self.declare_partials("phi", ["phi", *PLANFORM], rows=np.arange(n), cols=np.arange(n))
        self.declare_partials("phi", ["collective", "rotor_speed", "axial_speed", "speed_of_sound"],
                              rows=np.arange(n), cols=np.zeros(n, dtype=int))

    def _args(self, inputs):
        return (inputs["collective"][0], inputs["rotor_speed"][0], inputs["axial_speed"][0],
                inputs["speed_of_sound"][0], _kernel_options(self))

    def apply_nonlinear(self, inputs, outputs, residuals):
        residuals["phi"] = bemt.residual(geometry_with(self.geometry, inputs), outputs["phi"], *self._args(inputs))

    def solve_nonlinear(self, inputs, outputs):
        try:
            outputs["phi"] = bemt.solve_inflow(geometry_with(self.geometry, inputs), *self._args(inputs))
        except ValueError as problem:
            raise om.AnalysisError(f"{self.msginfo}: {problem}") from None

    def linearize(self, inputs, outputs, partials):
        args = list(self._args(inputs))
        phi = outputs["phi"]
        geometry = geometry_with(self.geometry, inputs)
        partials["phi", "phi"] = np.imag(bemt.residual(geometry, phi + 1j * STEP, *args)) / STEP
        for name in PLANFORM:
            stepped = replace(geometry, **{name: inputs[name] + 1j * STEP})
            partials["phi", name] = np.imag(bemt.residual(stepped, phi, *args)) / STEP
        for position, name in enumerate(("collective", "rotor_speed", "axial_speed", "speed_of_sound")):
            perturbed = list(args)
            perturbed[position] = args[position] + 1j * STEP
            partials["phi", name] = np.imag(bemt.residual(geometry, phi, *perturbed)) / STEP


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
    annulus inflow angles and the planform (see :mod:`bemt`). ``solidity`` (the reference of
    the coefficients, fixed as the design changes) defaults to the rotor's thrust-weighted
    solidity. Partials by complex step: each annulus's loads depend on its own inflow angle and
    planform only, so one evaluation per field gives the whole row."""

    def initialize(self):
        declare_bemt_options(self)
        self.options.declare("solidity", types=float, default=None, allow_none=True,
                             desc="solidity for CT/sigma, CP/sigma (default: the rotor's)")

    def setup(self):
        rotor = self.options["rotor"]
        _add_planform(self)
        self.solidity = self.options["solidity"] or rotor.solidity()
        self.add_input("phi", val=np.full(self.options["num_radial"], 0.05), units="rad", desc="annulus inflow angles")
        for name, (units, desc) in SCALARS.items():
            self.add_input(name, val=1.0, units=units, desc=desc)
        for name, (units, desc) in PERFORMANCE.items():
            self.add_output(name, val=1.0, units=units, desc=desc)

    def setup_partials(self):
        self.declare_partials(list(PERFORMANCE), ["phi", *PLANFORM, *SCALARS])

    def _evaluate(self, phi, scalars, geometry):
        return performance(geometry, phi, scalars["collective"], scalars["rotor_speed"],
                           scalars["axial_speed"], scalars["density"], scalars["speed_of_sound"],
                           _kernel_options(self), self.solidity)

    def compute(self, inputs, outputs):
        scalars = {name: inputs[name][0] for name in SCALARS}
        values, _ = self._evaluate(inputs["phi"], scalars, geometry_with(self.geometry, inputs))
        for name in PERFORMANCE:
            outputs[name] = values[name]

    def compute_partials(self, inputs, partials):
        scalars = {name: inputs[name][0] for name in SCALARS}
        phi = inputs["phi"]
        geometry = geometry_with(self.geometry, inputs)
        base, _ = self._evaluate(phi, scalars, geometry)
        base_totals = {name: base[name] for name in LOAD_TOTALS}
        args = (scalars["rotor_speed"], scalars["axial_speed"], scalars["density"], self.geometry.radius, self.solidity)
        # d outputs / d totals, once: the totals are sums over the annuli
        d_derived = {}
        for total in LOAD_TOTALS:
            stepped = derived({**base_totals, total: base_totals[total] + 1j * STEP}, *args)
            d_derived[total] = {name: np.imag(stepped[name]) / STEP for name in PERFORMANCE}
        # Per-annulus loads with one per-annulus input stepped at every annulus at once, then the
        # chain through the totals.
        for vector in ("phi", *PLANFORM):
            if vector == "phi":
                _, loads = self._evaluate(phi + 1j * STEP, scalars, geometry)
            else:
                _, loads = self._evaluate(phi, scalars, replace(geometry, **{vector: inputs[vector] + 1j * STEP}))
            d_vector = {name: np.zeros_like(phi) for name in PERFORMANCE}
            for total in LOAD_TOTALS:
                d_total = np.imag(loads[total]) / STEP
                for name in PERFORMANCE:
                    d_vector[name] += d_derived[total][name] * d_total
            for name in PERFORMANCE:
                partials[name, vector] = d_vector[name]
        for scalar in SCALARS:
            stepped, _ = self._evaluate(phi, {**scalars, scalar: scalars[scalar] + 1j * STEP}, geometry)
            for name in PERFORMANCE:
                partials[name, scalar] = np.imag(stepped[name]) / STEP
