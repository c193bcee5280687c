"""Sectional aerodynamics components on an (azimuth x radial) grid (see :mod:`sectional`): the
unfused form of the airloads that ``BladeResponseComp`` and ``RotorLoadsComp`` evaluate in one
kernel, kept as their tested reference and for analyses of prescribed sectional flow."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...atmosphere import SEA_LEVEL_DENSITY, SEA_LEVEL_SPEED_OF_SOUND
from ...specs import RotorSpec
from ...utils import stationwise
from . import sectional
from .airfoil import evaluator_for

GRID_INPUTS = {
    "u_t": ("m/s", "in-plane velocity normal to the span, towards the leading edge"),
    "u_p": ("m/s", "velocity normal to the rotor plane, positive down through the disk"),
    "theta": ("rad", "blade pitch: collective, cyclic, twist and elastic twist"),
    "theta_dot": ("rad/s", "pitch rate"),
    "camber": (None, "parabolic camber deformation, maximum camber over chord"),
    "camber_rate": ("1/s", "rate of the camber deformation"),
}


def _declare_grid_options(comp):
    comp.options.declare("num_azimuth", types=int, lower=1, desc="azimuth (time) points")
    comp.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with chord and airfoils")
    comp.options.declare("r_over_R", types=np.ndarray, desc="radial stations")
    comp.options.declare("camber", types=bool, default=False, desc="camber-morphing inputs")


def _grid_geometry(comp):
    rotor = comp.options["rotor"]
    x = comp.options["r_over_R"]
    if rotor.chord is None or not rotor.airfoils:
        raise ValueError(f"{comp.msginfo}: rotor '{rotor.name}' needs a chord and an airfoil")
    nn = comp.options["num_azimuth"]
    comp.shape = (nn, x.size)
    comp.size = nn * x.size
    comp.chord = np.broadcast_to(rotor.chord(x), comp.shape).ravel()
    sweep = rotor.sweep(x) if rotor.sweep is not None else np.zeros_like(x)
    comp.sweep = np.broadcast_to(sweep, comp.shape).ravel()
    groups = {}
    for j, xj in enumerate(x):
        airfoil = rotor.airfoil_at(xj)
        groups.setdefault(id(airfoil), [airfoil, []])[1].append(j)
    points = np.arange(comp.size).reshape(comp.shape)
    comp.groups = tuple((evaluator_for(a), points[:, cols].ravel()) for a, cols in groups.values())


class SectionFlowComp(om.ExplicitComponent):
    """Inflow angle, resultant velocity, normal Mach number and the quasi-steady circulatory
    angle of attack at every grid point, from the sectional velocities, pitch, pitch rate and
    (with ``camber``) the camber deformation and its rate. Partials by point-wise complex step."""

    def initialize(self):
        _declare_grid_options(self)

    def setup(self):
        _grid_geometry(self)
        names = ["u_t", "u_p", "theta", "theta_dot"] + (["camber", "camber_rate"] if self.options["camber"] else [])
        self.grid_inputs = names
        for name in names:
            units, desc = GRID_INPUTS[name]
            self.add_input(name, val=np.zeros(self.shape), units=units, desc=desc)
        self.add_input("speed_of_sound", val=SEA_LEVEL_SPEED_OF_SOUND, units="m/s", desc="speed of sound")
        self.add_output("inflow_angle", val=np.zeros(self.shape), units="rad", desc="atan2(u_p, u_t)")
        self.add_output("velocity", val=np.ones(self.shape), units="m/s", desc="resultant normal velocity")
        self.add_output("mach", val=np.zeros(self.shape), desc="normal Mach number")
        self.add_output("alpha_qs", val=np.zeros(self.shape), units="rad",
                        desc="quasi-steady circulatory angle of attack (three-quarter chord)")

    def setup_partials(self):
        stationwise.declare_pointwise_partials(self, ["inflow_angle", "velocity", "mach", "alpha_qs"],
                                               self.grid_inputs, ["speed_of_sound"], self.size)

    def _evaluate(self, v):
        flat = {k: np.ravel(v[k]) for k in self.grid_inputs}
        return sectional.flow_state(flat["u_t"], flat["u_p"], flat["theta"], flat["theta_dot"], self.chord,
                                    self.sweep, v["speed_of_sound"], flat.get("camber"), flat.get("camber_rate"))

    def compute(self, inputs, outputs):
        result = self._evaluate({**{k: inputs[k] for k in self.grid_inputs}, "speed_of_sound": inputs["speed_of_sound"][0]})
        for name, value in result.items():
            outputs[name] = value.reshape(self.shape)

    def compute_partials(self, inputs, partials):
        blocks = stationwise.pointwise_complex_step(
            self._evaluate, {k: inputs[k] for k in self.grid_inputs}, {"speed_of_sound": inputs["speed_of_sound"]},
            ["inflow_angle", "velocity", "mach", "alpha_qs"])
        for key, value in blocks.items():
            partials[key] = value


LOAD_OUTPUTS = {
    "lift": ("N/m", "lift per unit span, normal to the resultant velocity"),
    "drag": ("N/m", "drag per unit span"),
    "moment": ("N*m/m", "quarter-chord pitching moment per unit span, nose up"),
    "normal_force": ("N/m", "force normal to the rotor plane, up"),
    "inplane_force": ("N/m", "in-plane force, positive opposing the rotation"),
    "cl": (None, "circulatory lift coefficient"),
    "cd": (None, "drag coefficient"),
    "cm": (None, "quarter-chord moment coefficient with the camber increment"),
}


class SectionLoadsComp(om.ExplicitComponent):
    """Lift, drag, moment and blade-frame forces per unit span at every grid point
    (:func:`sectional.section_loads`): airfoil coefficients at the effective angle
    (``alpha_qs`` less the attached-flow lag states when ``unsteady``), apparent-mass terms, and
    the thin-airfoil camber moment. Partials by point-wise complex step, through the airfoil
    spline with its analytic slopes."""

    def initialize(self):
        _declare_grid_options(self)
        self.options.declare("unsteady", types=bool, default=False, desc="subtract attached-flow lag states")

    def setup(self):
        _grid_geometry(self)
        grid = {
            "alpha_qs": ("rad", "quasi-steady circulatory angle"),
            "inflow_angle": ("rad", "inflow angle"),
            "velocity": ("m/s", "resultant normal velocity"),
            "mach": (None, "normal Mach number"),
            "theta_dot": ("rad/s", "pitch rate"),
            "theta_ddot": ("rad/s**2", "pitch acceleration"),
            "plunge_acceleration": ("m/s**2", "plunge acceleration, positive down"),
        }
        if self.options["unsteady"]:
            grid["lag_state_1"] = ("rad", "first attached-flow lag state")
            grid["lag_state_2"] = ("rad", "second attached-flow lag state")
        if self.options["camber"]:
            grid["camber"] = GRID_INPUTS["camber"]
        self.grid_inputs = list(grid)
        for name, (units, desc) in grid.items():
            self.add_input(name, val=np.zeros(self.shape) if name != "velocity" else np.ones(self.shape),
                           units=units, desc=desc)
        self.add_input("density", val=SEA_LEVEL_DENSITY, units="kg/m**3", desc="air density")
        for name, (units, desc) in LOAD_OUTPUTS.items():
            self.add_output(name, val=np.zeros(self.shape), units=units, desc=desc)

    def setup_partials(self):
        stationwise.declare_pointwise_partials(self, list(LOAD_OUTPUTS), self.grid_inputs, ["density"], self.size)

    def _evaluate(self, v):
        flat = {k: np.ravel(v[k]) for k in self.grid_inputs}
        alpha = flat["alpha_qs"]
        if self.options["unsteady"]:
            alpha = alpha - flat["lag_state_1"] - flat["lag_state_2"]
        return sectional.section_loads(self.groups, alpha, flat["inflow_angle"], flat["velocity"], flat["mach"],
                                       self.chord, v["density"], flat["theta_dot"], flat["theta_ddot"],
                                       flat["plunge_acceleration"], flat.get("camber"))

    def compute(self, inputs, outputs):
        result = self._evaluate({**{k: inputs[k] for k in self.grid_inputs}, "density": inputs["density"][0]})
        for name in LOAD_OUTPUTS:
            outputs[name] = result[name].reshape(self.shape)

    def compute_partials(self, inputs, partials):
        blocks = stationwise.pointwise_complex_step(
            self._evaluate, {k: inputs[k] for k in self.grid_inputs}, {"density": inputs["density"]}, list(LOAD_OUTPUTS))
        for key, value in blocks.items():
            partials[key] = value
