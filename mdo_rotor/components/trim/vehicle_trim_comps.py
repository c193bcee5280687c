"""Vehicle trim components: shaft angle from the attitude, the equilibrium residuals, and the
vehicle's power and efficiency (see :mod:`vehicle` for axes and loads)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...atmosphere import SEA_LEVEL_DENSITY
from ...specs import VehicleSpec
from . import vehicle as kernel
from .vehicle import HUB_OUTPUTS

# Vehicle trim variables: (units, lower, upper, description); thrusts scale with the weight.
VEHICLE_VARIABLES = {
    "pitch_attitude": ("rad", -0.6, 0.6, "pitch attitude, nose up"),
    "roll_attitude": ("rad", -0.6, 0.6, "roll attitude, right side down"),
    "tail_rotor_thrust": ("N", -1.0, 1.0, "tail-rotor thrust, to starboard"),
    "auxiliary_thrust": ("N", -0.5, 1.0, "auxiliary thrust along its line"),
    "elevator": ("rad", -0.6, 0.6, "elevator deflection, trailing edge down"),
    "shaft_tilt": ("rad", -0.5, 0.5, "tilting-shaft angle, forward, beyond the fixed tilt"),
}
ROTOR_CONTROLS = {
    "collective": ("rad", -0.6, 1.0, "collective pitch over the built-in twist"),
    "cyclic_cos": ("rad", -0.6, 0.6, "lateral cyclic theta_1c"),
    "cyclic_sin": ("rad", -0.6, 0.6, "longitudinal cyclic theta_1s"),
    "rotor_speed": ("rad/s", 0.3, 2.0, "main-rotor speed"),
}
EQUATIONS = ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z", "torque", "hub_roll", "hub_pitch")
# The trim unknowns and the equations they are paired with, by configuration (the pairing only
# names the unknowns; Newton solves all equations together).
TRIMS = {
    "helicopter": {"collective": "F_z", "cyclic_cos": "M_x", "cyclic_sin": "M_y", "tail_rotor_thrust": "M_z",
                   "pitch_attitude": "F_x", "roll_attitude": "F_y"},
    "gyroplane": {"rotor_speed": "torque", "cyclic_cos": "M_x", "cyclic_sin": "M_y", "auxiliary_thrust": "F_x",
                  "pitch_attitude": "F_z", "roll_attitude": "F_y"},
    "compound": {"auxiliary_thrust": "F_x", "pitch_attitude": "F_z", "elevator": "M_y", "roll_attitude": "F_y",
                 "cyclic_cos": "hub_roll", "cyclic_sin": "torque"},
}


def vehicle_trim(vehicle: VehicleSpec) -> dict:
    """Unknown -> equation of a vehicle's trim; a tilting shaft adds ``shaft_tilt -> hub_pitch``."""
    trim = dict(TRIMS[vehicle.configuration])
    if vehicle.tilting_shaft:
        trim["shaft_tilt"] = "hub_pitch"
    return trim


class ShaftAngleComp(om.ExplicitComponent):
    """Shaft angle of the rotor analysis, ``alpha_s = pitch_attitude - climb_angle - tau``, with the
    forward shaft tilt ``tau`` = the vehicle's fixed tilt plus the ``shaft_tilt`` trim variable."""

    def initialize(self):
        self.options.declare("fixed_tilt", types=float, default=0.0, desc="shaft tilt of the vehicle file (rad)")

    def setup(self):
        self.add_input("pitch_attitude", val=0.0, units="rad", desc="pitch attitude")
        self.add_input("climb_angle", val=0.0, units="rad", desc="flight-path angle, climbing")
        self.add_input("shaft_tilt", val=0.0, units="rad", desc="tilting-shaft angle, forward")
        self.add_output("shaft_angle", val=0.0, units="rad", desc="shaft angle, positive tilting the disk aft")
        self.declare_partials("shaft_angle", "pitch_attitude", val=1.0)
        self.declare_partials("shaft_angle", ["climb_angle", "shaft_tilt"], val=-1.0)

    def compute(self, inputs, outputs):
        outputs["shaft_angle"] = (inputs["pitch_attitude"] - inputs["climb_angle"] - inputs["shaft_tilt"]
                                  - self.options["fixed_tilt"])


def equation_scales(vehicle: VehicleSpec, solidity: float) -> dict:
    """Scales of the equilibrium equations: forces over the weight, moments over the weight times
    the rotor radius, the torque and hub moments over ``rho_0 A (Omega R)^2 sigma R``."""
    rotor = vehicle.main_rotor
    W = vehicle.gross_weight
    torque_scale = SEA_LEVEL_DENSITY * rotor.disk_area * rotor.tip_speed**2 * solidity * rotor.radius
    return {"F_x": W, "F_y": W, "F_z": W, "M_x": W * rotor.radius, "M_y": W * rotor.radius, "M_z": W * rotor.radius,
            "torque": torque_scale, "hub_roll": torque_scale, "hub_pitch": torque_scale}


def vehicle_variable_present(vehicle: VehicleSpec, name: str) -> bool:
    """Whether the vehicle has the surface or propulsor a vehicle variable belongs to."""
    return {"tail_rotor_thrust": vehicle.tail_rotor is not None,
            "auxiliary_thrust": vehicle.auxiliary_thrust is not None,
            "elevator": vehicle.elevator is not None, "shaft_tilt": vehicle.tilting_shaft}.get(name, True)


def add_equilibrium_inputs(component, vehicle: VehicleSpec, variables) -> None:
    """The inputs of the equilibrium equations: the main rotor's hub loads, the flight state and
    the vehicle ``variables`` (names of ``VEHICLE_VARIABLES``) that are inputs."""
    for name in HUB_OUTPUTS:
        component.add_input(name, val=0.0, units="N" if name.endswith(("thrust", "force")) else "N*m",
                            desc=f"main rotor {name}")
    component.add_input("flight_speed", val=0.0, units="m/s", desc="flight speed")
    component.add_input("density", val=SEA_LEVEL_DENSITY, units="kg/m**3", desc="air density")
    component.add_input("climb_angle", val=0.0, units="rad", desc="flight-path angle, climbing")
    for name in variables:
        units, _, _, desc = VEHICLE_VARIABLES[name]
        component.add_input(name, val=0.0, units=units, desc=desc)


def equilibrium_equations(vehicle: VehicleSpec, inputs, value) -> dict:
    """The force and moment sums about the c.g. in body axes (:func:`vehicle.airframe_loads`),
    the rotor's mean torque and hub moments (unscaled), with ``value(name)`` giving each vehicle
    variable (0 when the vehicle lacks it)."""
    v = {name: inputs[name][0] for name in HUB_OUTPUTS}
    v.update(pitch=value("pitch_attitude"), roll=value("roll_attitude"), climb=inputs["climb_angle"][0],
             speed=inputs["flight_speed"][0], density=inputs["density"][0],
             tau=vehicle.shaft_tilt + value("shaft_tilt"), tail_thrust=value("tail_rotor_thrust"),
             auxiliary_thrust=value("auxiliary_thrust"), elevator=value("elevator"))
    force, moment, _ = kernel.airframe_loads(vehicle, v)
    return {"F_x": force[0], "F_y": force[1], "F_z": force[2], "M_x": moment[0], "M_y": moment[1],
            "M_z": moment[2], "torque": v["torque"], "hub_roll": v["roll_moment"], "hub_pitch": v["pitch_moment"]}


class VehicleEquilibriumComp(om.ImplicitComponent):
    """Trim residuals of a vehicle in steady flight (:func:`equilibrium_equations` over
    :func:`equation_scales`) for a Newton-solved trim: the unknowns of ``trim``
    (``vehicle_trim``) are outputs, each paired with its equation; the vehicle variables not
    trimmed are inputs. Partials by complex step (a handful of scalars)."""

    def initialize(self):
        self.options.declare("vehicle", types=VehicleSpec, recordable=False, desc="the vehicle")
        self.options.declare("trim", types=dict, desc="unknown -> equation")
        self.options.declare("solidity", types=float, desc="main-rotor solidity of the torque scale")

    def setup(self):
        vehicle, trim = self.options["vehicle"], self.options["trim"]
        rotor = vehicle.main_rotor
        W = vehicle.gross_weight
        self.scales = equation_scales(vehicle, self.options["solidity"])
        for unknown, equation in trim.items():
            if equation not in EQUATIONS:
                raise ValueError(f"{self.msginfo}: unknown equation '{equation}'")
            units, lower, upper, desc = {**VEHICLE_VARIABLES, **ROTOR_CONTROLS}[unknown]
            scale = W if units == "N" else (rotor.rotor_speed if unknown == "rotor_speed" else 1.0)
            value = rotor.rotor_speed if unknown == "rotor_speed" else 0.0
            # No ref/res_ref scaling here: the group's guess writes these outputs directly.
            self.add_output(unknown, val=value, units=units, lower=lower * scale, upper=upper * scale, desc=desc)
        self.fixed = [name for name in VEHICLE_VARIABLES if name not in trim and vehicle_variable_present(vehicle, name)]
        add_equilibrium_inputs(self, vehicle, self.fixed)
        self.declare_partials(list(trim), "*", method="cs")

    def apply_nonlinear(self, inputs, outputs, residuals):
        vehicle, trim = self.options["vehicle"], self.options["trim"]
        value = lambda name: outputs[name][0] if name in trim else (inputs[name][0] if name in inputs else 0.0)
        equations = equilibrium_equations(vehicle, inputs, value)
        for unknown, equation in trim.items():
            residuals[unknown] = equations[equation] / self.scales[equation]


class VehicleEquationsComp(om.ExplicitComponent):
    """The same trim equations as explicit outputs ``trim_<equation>`` (scaled as in
    :class:`VehicleEquilibriumComp`), with every vehicle variable an input: for a driver that
    trims the vehicle itself (``GRGDriver``, the thesis' optimal trim, or SLSQP with equality
    constraints). Partials by complex step."""

    def initialize(self):
        self.options.declare("vehicle", types=VehicleSpec, recordable=False, desc="the vehicle")
        self.options.declare("equations", types=tuple, desc="the equations (names of EQUATIONS)")
        self.options.declare("solidity", types=float, desc="main-rotor solidity of the torque scale")

    def setup(self):
        vehicle = self.options["vehicle"]
        for equation in self.options["equations"]:
            if equation not in EQUATIONS:
                raise ValueError(f"{self.msginfo}: unknown equation '{equation}'")
            self.add_output(f"trim_{equation}", val=0.0, desc=f"trim equation {equation}, scaled")
        self.scales = equation_scales(vehicle, self.options["solidity"])
        self.variables = [name for name in VEHICLE_VARIABLES if vehicle_variable_present(vehicle, name)]
        add_equilibrium_inputs(self, vehicle, self.variables)
        self.declare_partials("*", "*", method="cs")

    def compute(self, inputs, outputs):
        value = lambda name: inputs[name][0] if name in inputs else 0.0
        equations = equilibrium_equations(self.options["vehicle"], inputs, value)
        for equation in self.options["equations"]:
            outputs[f"trim_{equation}"] = equations[equation] / self.scales[equation]


class VehiclePerformanceComp(om.ExplicitComponent):
    """Power and efficiency of the trimmed vehicle: tail-rotor power (:func:`vehicle.tail_rotor_power`,
    its rotor speed geared to the main rotor's), auxiliary power ``T V/eta``, the total, the
    equivalent drag ``P/V`` and the lift-to-drag ratio ``W V/P`` (the thesis' ``W/T_e`` when the
    rotor autorotates and the propulsor is ideal), and the wing lift coefficient. Partials by
    complex step."""

    def initialize(self):
        self.options.declare("vehicle", types=VehicleSpec, recordable=False, desc="the vehicle")

    def setup(self):
        vehicle = self.options["vehicle"]
        for name, units in (("power", "W"), ("flight_speed", "m/s"), ("density", "kg/m**3"),
                            ("rotor_speed", "rad/s"), ("pitch_attitude", "rad"), ("climb_angle", "rad"),
                            ("tail_rotor_thrust", "N"), ("auxiliary_thrust", "N")):
            if name == "tail_rotor_thrust" and vehicle.tail_rotor is None:
                continue
            if name == "auxiliary_thrust" and vehicle.auxiliary_thrust is None:
                continue
            self.add_input(name, val=1.0 if name in ("rotor_speed", "density") else 0.0, units=units, desc=name)
        for name, units, desc in (("tail_rotor_power", "W", "tail-rotor power"),
                                  ("auxiliary_power", "W", "auxiliary propulsor power"),
                                  ("total_power", "W", "main rotor, tail rotor and auxiliary power"),
                                  ("equivalent_drag", "N", "total power over flight speed"),
                                  ("lift_to_drag", None, "weight times speed over total power"),
                                  ("wing_CL", None, "wing lift coefficient")):
            self.add_output(name, val=0.0, units=units, desc=desc)
        self.declare_partials("*", "*", method="cs")

    def compute(self, inputs, outputs):
        vehicle = self.options["vehicle"]
        speed, density = inputs["flight_speed"][0], inputs["density"][0]
        tail = 0.0 * speed
        if vehicle.tail_rotor is not None:
            ratio = inputs["rotor_speed"][0] / vehicle.main_rotor.rotor_speed
            tail = kernel.tail_rotor_power(vehicle.tail_rotor, inputs["tail_rotor_thrust"][0], speed, density, ratio)
        auxiliary = 0.0 * speed
        if vehicle.auxiliary_thrust is not None:
            auxiliary = inputs["auxiliary_thrust"][0] * speed / vehicle.auxiliary_thrust.propulsive_efficiency
        total = inputs["power"][0] + tail + auxiliary
        outputs["tail_rotor_power"] = tail
        outputs["auxiliary_power"] = auxiliary
        outputs["total_power"] = total
        outputs["equivalent_drag"] = total / speed if np.real(speed) > 0.0 else 0.0 * total
        outputs["lift_to_drag"] = vehicle.gross_weight * speed / total
        alpha = inputs["pitch_attitude"][0] - inputs["climb_angle"][0]
        wing = vehicle.wing
        outputs["wing_CL"] = 0.0 if wing is None else wing.lift_slope * (alpha + wing.incidence - wing.zero_lift_angle)
