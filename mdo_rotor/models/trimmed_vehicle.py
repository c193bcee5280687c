"""Vehicle trim in steady flight: the trimmed rotor analysis with the vehicle's equilibrium as its
trim (helicopter, gyroplane with free rotor speed, compound with a fixed or tilting shaft)."""

from __future__ import annotations

import numpy as np

from ..components.trim import classical
from ..components.trim.vehicle import edgewise_induced_velocity
from ..components.trim.vehicle_trim_comps import (
    ROTOR_CONTROLS,
    VEHICLE_VARIABLES,
    ShaftAngleComp,
    VehicleEquationsComp,
    VehicleEquilibriumComp,
    VehiclePerformanceComp,
    vehicle_trim,
)
from ..specs import VehicleSpec
from ..specs.rotor import airfoil_lift_slope
from .trimmed_rotor import TrimmedRotorGroup, profile_drag_coefficient, reset_response_states, twist_at_root_and_tip


class TrimmedVehicleGroup(TrimmedRotorGroup):
    """A vehicle (``VehicleSpec``) trimmed in steady flight at ``flight_speed`` and
    ``climb_angle``: the main rotor's periodic response, inflow and loads (as in
    :class:`TrimmedRotorGroup`) solved by one Newton together with the vehicle's equilibrium
    (:class:`VehicleEquilibriumComp`), with the shaft angle following the pitch attitude.

    Trim unknowns by configuration (``vehicle_trim``):

    - helicopter: collective, both cyclics, tail-rotor thrust, pitch and roll attitudes for the
      six force and moment equations; the rotor speed is an input (a design variable);
    - gyroplane: rotor speed (zero mean torque: autorotation), both cyclics (rotor-disk tilt),
      auxiliary thrust, pitch and roll attitudes for the forces, the rolling and pitching
      moments and the torque; collective fixed (input); yaw left to the rudder;
    - compound: auxiliary thrust, pitch attitude, elevator, roll attitude, lateral cyclic (hub
      rolling moment zero) and longitudinal cyclic (zero torque), with a tilting shaft also its
      angle (hub pitching moment zero), as the thesis' Eqs. 6.2-6.4 and 6.7-6.8; flight speed,
      rotor speed and collective stay inputs, the independent variables of its GRG partition.

    Further promoted outputs: the trim unknowns, ``shaft_angle``, ``tail_rotor_power``,
    ``auxiliary_power``, ``total_power``, ``equivalent_drag``, ``lift_to_drag``, ``wing_CL``;
    inputs ``climb_angle`` and the vehicle variables not trimmed.

    With ``trim_by="driver"`` the trim unknowns are inputs instead and the equations explicit
    outputs ``trim_<equation>`` (:class:`VehicleEquationsComp`, scaled), for a driver that trims
    the vehicle itself: the thesis' optimal trim by ``GRGDriver`` (the unknowns its dependent
    variables, the equations its equality constraints) or an all-at-once SQP. The blade
    response and inflow stay solved by the group's Newton.
    """

    def __init__(self, vehicle: VehicleSpec, **kwargs):
        by_driver = kwargs.get("trim_by", "newton") == "driver"
        trim = {} if by_driver else {name: "vehicle" for name in vehicle_trim(vehicle) if name in ROTOR_CONTROLS}
        trim["shaft_angle"] = "vehicle"                       # an output of the attitude
        super().__init__(rotor=vehicle.main_rotor, trim=trim, vehicle=vehicle, **kwargs)

    @property
    def vehicle_trim(self) -> dict:
        """The trim unknowns and the equations they are paired with."""
        return vehicle_trim(self.options["vehicle"])

    def initialize(self):
        super().initialize()
        self.options.declare("vehicle", types=VehicleSpec, recordable=False, desc="the vehicle")
        self.options.declare("trim_by", default="newton", values=("newton", "driver"),
                             desc="trim unknowns solved by the group's Newton, or left to a driver (inputs, with "
                                  "the equations as outputs trim_<equation>)")

    def _add_trim(self, coupled, trim):
        vehicle = self.options["vehicle"]
        coupled.add_subsystem("attitude", ShaftAngleComp(fixed_tilt=vehicle.shaft_tilt), promotes=["*"])
        if self.options["trim_by"] == "driver":
            equations = tuple(vehicle_trim(vehicle).values())
            coupled.add_subsystem("equations", VehicleEquationsComp(vehicle=vehicle, equations=equations,
                                                                    solidity=self.solidity), promotes=["*"])
            return
        coupled.add_subsystem("equilibrium", VehicleEquilibriumComp(vehicle=vehicle, trim=vehicle_trim(vehicle),
                                                                    solidity=self.solidity), promotes=["*"])

    def _add_after_trim(self):
        self.add_subsystem("vehicle_performance", VehiclePerformanceComp(vehicle=self.options["vehicle"]),
                           promotes=["*"])

    def configure(self):
        super().configure()
        vehicle = self.options["vehicle"]
        self.set_input_defaults("climb_angle", 0.0, units="rad")
        if not vehicle.tilting_shaft or self.options["trim_by"] == "driver":
            self.set_input_defaults("shaft_tilt", 0.0, units="rad")
        if self.options["trim_by"] == "driver":
            for name in dict.fromkeys(("pitch_attitude",) + tuple(n for n in vehicle_trim(vehicle)
                                                                  if n in VEHICLE_VARIABLES)):
                self.set_input_defaults(name, 0.0, units=VEHICLE_VARIABLES[name][0])

    def initial_guess(self, inputs, outputs):
        """Momentum and classical rigid-blade estimates: the thrust tilted to balance the drag
        (helicopter), the autorotation shaft angle of the energy balance (gyroplane, compound),
        the wing carrying what the autorotating rotor does not (compound), the tail rotor the
        torque, the roll attitude its thrust."""
        if self.options["warm_start"] and getattr(self, "_solved_once", False):
            return
        self._solved_once = True
        vehicle, trim = self.options["vehicle"], vehicle_trim(self.options["vehicle"])
        rotor = vehicle.main_rotor
        W = vehicle.gross_weight
        speed, density = inputs["flight.flight_speed"][0], inputs["performance.density"][0]
        climb = inputs["attitude.climb_angle"][0]
        omega = outputs["rotor_speed"][0] if "rotor_speed" in self.trimmed else inputs["flight.rotor_speed"][0]
        tip, area = omega * rotor.radius, rotor.disk_area
        q = 0.5 * density * speed**2
        drag = q * vehicle.fuselage.drag_area
        twist_root, twist_tip = twist_at_root_and_tip(rotor, self.options["num_radial"], inputs)
        twist = twist_tip - twist_root
        slope, cd0 = airfoil_lift_slope(rotor.airfoil_at(0.75)), profile_drag_coefficient(rotor)
        lock = classical.lock_number(rotor, density)
        guess = {}
        if vehicle.configuration == "helicopter":
            thrust = np.hypot(W, drag)
            alpha_s = -np.arctan2(drag, W)
            mu, mu_z = speed * np.cos(alpha_s) / tip, -speed * np.sin(alpha_s) / tip
            controls = classical.trim_guess(thrust / (density * area * tip**2 * self.solidity), mu, mu_z, twist, lock,
                                            slope, self.solidity)
            controls["collective"] -= twist_root
            guess.update({k: controls[k] for k in ("collective", "cyclic_cos", "cyclic_sin")})
            induced = edgewise_induced_velocity(thrust, speed, density, area)
            power = (1.15 * thrust * induced + density * area * tip**3 * self.solidity * cd0 / 8 * (1 + 4.65 * mu**2)
                     + drag * speed)
            guess["tail_rotor_thrust"] = power / omega / (vehicle.tail_rotor.arm + vehicle.cg_x)
            guess["roll_attitude"] = -guess["tail_rotor_thrust"] / W
            inflow = controls["inflow_0"]
        else:
            collective = inputs["performance.collective"][0]
            mu = max(speed / tip, 0.05)
            if mu < 0.5:
                auto = classical.autorotation_guess(collective + twist_root, mu, twist, slope, self.solidity, cd0)
                alpha_s, inflow, cyclic = auto["shaft_angle"], auto["inflow_0"], auto["cyclic_sin"]
                rotor_thrust = auto["CT"] * density * area * tip**2
            else:
                # Beyond the classical theory's range (mu > 0.5) the rotor of a compound is lightly
                # loaded: start it unloaded with no cyclic and let the wing carry the weight.
                alpha_s, inflow, cyclic, rotor_thrust = 0.0, 0.0, 0.0, 0.0
            propulsor = drag + rotor_thrust * np.sin(alpha_s)
            if vehicle.wing is not None:
                wing = vehicle.wing
                cl = float(np.clip((W - rotor_thrust) / (q * wing.area), -0.5, 1.2)) if q > 0 else 0.0
                alpha_f = cl / wing.lift_slope - wing.incidence + wing.zero_lift_angle
                cd = wing.cd0 + cl**2 / (np.pi * wing.oswald_efficiency * wing.aspect_ratio)
                propulsor += q * wing.area * cd
                if mu < 0.5:   # the cyclic tilts the disk from the shaft to the autorotating angle
                    cyclic -= alpha_s - (alpha_f - vehicle.shaft_tilt)
                alpha_s = alpha_f - vehicle.shaft_tilt
            guess.update(cyclic_sin=cyclic, cyclic_cos=0.0, auxiliary_thrust=propulsor, roll_attitude=0.0,
                         elevator=0.0, shaft_tilt=0.0)
        guess["pitch_attitude"] = alpha_s + climb + vehicle.shaft_tilt
        for name, value in guess.items():
            if name in trim and self.options["trim_by"] == "newton":
                outputs[name] = value
        reset_response_states(self, outputs, inflow)
