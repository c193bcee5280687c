"""Vehicle definition: weight, centre of gravity, main rotor and the rest of the airframe.

Positions are in body axes with the origin at the main-rotor hub: ``x`` forward, ``z`` down.

File form::

    kind: vehicle
    name: thesis_helicopter
    configuration: helicopter          # helicopter | gyroplane | compound
    gross_weight: {value: 14350, units: lbf}
    main_rotor: thesis_main_rotor      # built-in name, file, or inline rotor mapping
    shaft_tilt: {value: 0, units: deg} # positive forward
    tilting_shaft: false               # compound: the shaft tilt is a trim variable (hub moments zero)
    cg: {x: 0.0, z: {value: 6, units: ft}}
    fuselage:
      drag_area: {value: 30, units: ft**2}
      lift_slope_area: 0.0             # m**2/rad: fuselage lift = q * lift_slope_area * alpha
      pitch_moment_volume: 0.0         # m**3: moment at zero incidence = q * volume
      pitch_moment_slope: 0.0          # m**3/rad
      yaw_moment_slope: 0.0            # m**3/rad (with sideslip)
    tail_rotor: {rotor: thesis_tail_rotor, arm: {value: 22, units: ft}, z: 0.0}
    wing: {area, span, lift_slope, CLmax, incidence, zero_lift_angle, cd0, oswald_efficiency, x, z}
    elevator: {area, arm, z, lift_slope, effectiveness, incidence, max_deflection}
    auxiliary_thrust: {max_thrust, x, z, thrust_angle, propulsive_efficiency}
    attitude_limits: {pitch, roll, shaft_tilt}   # mdo_rotor.specs.limits
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .airfoil import ANGLE_HINT
from .limits import AttitudeLimits, parse_attitude_limits
from .reader import Fields

CONFIGURATIONS = ("helicopter", "gyroplane", "compound")
_ANGLE = dict(hint=ANGLE_HINT)


@dataclass(frozen=True)
class FuselageSpec:
    """Fuselage aerodynamics as areas and volumes (forces and moments are q times these).

    Attributes
    ----------
    drag_area : float
        Equivalent flat-plate drag area f (m**2).
    lift_slope_area : float
        dL/d(alpha) / q (m**2/rad).
    pitch_moment_volume, pitch_moment_slope, yaw_moment_slope : float
        Pitching moment at zero incidence / q (m**3), and its slopes with incidence and sideslip
        (m**3/rad).
    """

    drag_area: float
    lift_slope_area: float = 0.0
    pitch_moment_volume: float = 0.0
    pitch_moment_slope: float = 0.0
    yaw_moment_slope: float = 0.0


@dataclass(frozen=True)
class TailRotorSpec:
    """Anti-torque rotor: its rotor definition and position (``arm`` aft of the main shaft)."""

    rotor: object
    arm: float
    z: float = 0.0


@dataclass(frozen=True)
class WingSpec:
    """Fixed wing (3-D lift slope per rad; CLmax is the limit the compound studies constrain)."""

    area: float
    span: float
    lift_slope: float
    CLmax: float
    incidence: float = 0.0
    zero_lift_angle: float = 0.0
    cd0: float = 0.01
    oswald_efficiency: float = 0.8
    x: float = 0.0
    z: float = 0.0

    @property
    def aspect_ratio(self) -> float:
        return self.span**2 / self.area


@dataclass(frozen=True)
class ElevatorSpec:
    """Horizontal tail with elevator, its aerodynamic centre ``arm`` aft of the main-rotor shaft;
    ``effectiveness`` is dCL/d(delta_e) per rad."""

    area: float
    arm: float
    lift_slope: float
    effectiveness: float
    incidence: float = 0.0
    max_deflection: float = np.radians(25.0)
    z: float = 0.0


@dataclass(frozen=True)
class AuxiliaryThrustSpec:
    """Propeller or jet: thrust line through (x, z), tilted ``thrust_angle`` nose-up from the
    body x axis; ``max_thrust`` (N) bounds the trimmed thrust (the envelope, either way)."""

    max_thrust: float
    x: float = 0.0
    z: float = 0.0
    thrust_angle: float = 0.0
    propulsive_efficiency: float = 0.8


@dataclass(frozen=True)
class VehicleSpec:
    """A rotorcraft in SI units; optional components are None when absent."""

    name: str
    configuration: str
    gross_weight: float
    main_rotor: object
    shaft_tilt: float
    cg_x: float
    cg_z: float
    fuselage: FuselageSpec
    tilting_shaft: bool = False
    tail_rotor: TailRotorSpec | None = None
    wing: WingSpec | None = None
    elevator: ElevatorSpec | None = None
    auxiliary_thrust: AuxiliaryThrustSpec | None = None
    description: str = ""
    source: str = ""
    attitude_limits: AttitudeLimits = field(default_factory=AttitudeLimits)

    kind = "vehicle"

    @property
    def disk_loading(self) -> float:
        """Gross weight over main-rotor disk area (N/m**2)."""
        return self.gross_weight / self.main_rotor.disk_area


def parse_vehicle(fields: Fields, name: str) -> VehicleSpec:
    configuration = fields.text("configuration", "helicopter", choices=CONFIGURATIONS)
    gross_weight = fields.quantity("gross_weight", "N", positive=True, upper=1.0e7)
    main_rotor = fields.reference("main_rotor", "rotor")
    radius = main_rotor.radius
    shaft_tilt = fields.quantity("shaft_tilt", "rad", 0.0, lower=-np.radians(30.0),
                                 upper=np.radians(30.0), **_ANGLE)
    tilting_shaft = fields.flag("tilting_shaft", False)
    cg = fields.mapping("cg")
    cg_x = cg.quantity("x", "m", 0.0, lower=-radius, upper=radius, radius=radius)
    cg_z = cg.quantity("z", "m", lower=-radius, upper=radius, radius=radius)
    cg.finish()
    fuselage = _parse_fuselage(fields.mapping("fuselage"))
    tail_rotor = _optional(fields, "tail_rotor", _parse_tail_rotor, radius)
    wing = _optional(fields, "wing", _parse_wing, radius)
    elevator = _optional(fields, "elevator", _parse_elevator, radius)
    auxiliary = _optional(fields, "auxiliary_thrust", _parse_auxiliary, radius)
    attitude_limits = parse_attitude_limits(fields.mapping("attitude_limits", None))
    description = fields.text("description", "")

    if configuration == "helicopter" and tail_rotor is None:
        raise fields.error("tail_rotor", "a single-main-rotor helicopter needs a tail rotor for torque balance")
    if configuration in ("gyroplane", "compound") and auxiliary is None:
        raise fields.error("auxiliary_thrust", f"a {configuration} needs a propulsor (its rotor autorotates)")
    if configuration == "compound" and wing is None:
        raise fields.error("wing", "a compound needs a wing")
    if tilting_shaft and configuration == "helicopter":
        raise fields.error("tilting_shaft", "a tilting shaft is a compound or gyroplane option")
    fields.finish()
    return VehicleSpec(name, configuration, gross_weight, main_rotor, shaft_tilt, cg_x, cg_z, fuselage,
                       tilting_shaft, tail_rotor, wing, elevator, auxiliary, description,
                       fields.context.source, attitude_limits)


def _optional(fields: Fields, key: str, parse, radius: float):
    sub = fields.mapping(key, None)
    if sub is None:
        return None
    spec = parse(sub, radius)
    sub.finish()
    return spec


def _parse_fuselage(fields: Fields) -> FuselageSpec:
    spec = FuselageSpec(
        drag_area=fields.quantity("drag_area", "m**2", nonnegative=True, upper=100.0),
        lift_slope_area=fields.quantity("lift_slope_area", "m**2/rad", 0.0),
        pitch_moment_volume=fields.quantity("pitch_moment_volume", "m**3", 0.0),
        pitch_moment_slope=fields.quantity("pitch_moment_slope", "m**3/rad", 0.0),
        yaw_moment_slope=fields.quantity("yaw_moment_slope", "m**3/rad", 0.0),
    )
    fields.finish()
    return spec


def _parse_tail_rotor(fields: Fields, radius: float) -> TailRotorSpec:
    return TailRotorSpec(
        rotor=fields.reference("rotor", "rotor"),
        arm=fields.quantity("arm", "m", positive=True, upper=5.0 * radius),
        z=fields.quantity("z", "m", 0.0, lower=-radius, upper=radius),
    )


def _parse_wing(fields: Fields, radius: float) -> WingSpec:
    area = fields.quantity("area", "m**2", positive=True, upper=500.0)
    span = fields.quantity("span", "m", positive=True, upper=100.0)
    return WingSpec(
        area=area,
        span=span,
        lift_slope=fields.quantity("lift_slope", "1/rad", positive=True, upper=2.0 * np.pi,
                                   hint="; the lift slope is per radian"),
        CLmax=fields.number("CLmax", positive=True, upper=4.0),
        incidence=fields.quantity("incidence", "rad", 0.0, lower=-np.radians(20.0),
                                  upper=np.radians(20.0), **_ANGLE),
        zero_lift_angle=fields.quantity("zero_lift_angle", "rad", 0.0, lower=-np.radians(15.0),
                                        upper=np.radians(15.0), **_ANGLE),
        cd0=fields.number("cd0", 0.01, positive=True, upper=0.2),
        oswald_efficiency=fields.number("oswald_efficiency", 0.8, positive=True, upper=1.0),
        x=fields.quantity("x", "m", 0.0, lower=-5.0 * radius, upper=5.0 * radius),
        z=fields.quantity("z", "m", 0.0, lower=-radius, upper=radius),
    )


def _parse_elevator(fields: Fields, radius: float) -> ElevatorSpec:
    return ElevatorSpec(
        area=fields.quantity("area", "m**2", positive=True, upper=100.0),
        arm=fields.quantity("arm", "m", positive=True, upper=5.0 * radius),
        lift_slope=fields.quantity("lift_slope", "1/rad", positive=True, upper=2.0 * np.pi),
        effectiveness=fields.quantity("effectiveness", "1/rad", positive=True, upper=2.0 * np.pi),
        incidence=fields.quantity("incidence", "rad", 0.0, lower=-np.radians(20.0),
                                  upper=np.radians(20.0), **_ANGLE),
        max_deflection=fields.quantity("max_deflection", "rad", np.radians(25.0), positive=True,
                                       upper=np.radians(45.0), **_ANGLE),
        z=fields.quantity("z", "m", 0.0, lower=-radius, upper=radius),
    )


def _parse_auxiliary(fields: Fields, radius: float) -> AuxiliaryThrustSpec:
    return AuxiliaryThrustSpec(
        max_thrust=fields.quantity("max_thrust", "N", positive=True, upper=1.0e7),
        x=fields.quantity("x", "m", 0.0, lower=-5.0 * radius, upper=5.0 * radius),
        z=fields.quantity("z", "m", 0.0, lower=-radius, upper=radius),
        thrust_angle=fields.quantity("thrust_angle", "rad", 0.0, lower=-np.radians(30.0),
                                     upper=np.radians(30.0), **_ANGLE),
        propulsive_efficiency=fields.number("propulsive_efficiency", 0.8, positive=True, upper=1.0),
    )
