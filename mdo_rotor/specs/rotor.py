"""Rotor definition: geometry, airfoils, hub and blade properties.

File form (chord, twist, sweep, airfoil and blade are optional, so that a purely structural or a
purely aerodynamic rotor can be written)::

    kind: rotor
    name: murugan2005_rotor
    num_blades: 4
    radius: 4.94                          # m
    root_cutout: 0.988                    # m from the rotation axis: where the airfoil starts
    tip_speed: 198.12                     # m/s; or rotor_speed (rad/s)
    rotation: counterclockwise            # seen from above (default)
    chord: 0.2717                         # any spanwise form of mdo_rotor.specs.distribution
    twist: {slope: {value: -8, units: deg}}
    sweep: 0.0                            # or quarter_chord_offset: (m, positive aft)
    airfoil: naca0012                     # or airfoils: [{r_over_R: 0.0, airfoil: ...}, ...]
    hub:
      type: hingeless                     # articulated | hingeless | teetering | gimballed
      hinge_offset: 0.0988                # articulated: hinge radius; hingeless: clamp radius
      precone: {value: 2.5, units: deg}
    blade: {uniform: {...}}               # see mdo_rotor.specs.blade
    control_limits: {collective_min: ..., collective_max: ..., cyclic: ...}   # mdo_rotor.specs.limits
    lock_number: 5.2                      # optional check against the blade's own data
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..atmosphere import SEA_LEVEL_DENSITY
from .airfoil import ANGLE_HINT
from .blade import BladeProperties, parse_blade
from .distribution import SpanwiseDistribution, parse_distribution
from .limits import ControlLimits, parse_control_limits
from .reader import Fields

HUB_TYPES = ("articulated", "hingeless", "teetering", "gimballed")
LOCK_NUMBER_TOLERANCE = 0.05


@dataclass(frozen=True)
class HubSpec:
    """Blade root conditions.

    Attributes
    ----------
    type : str
        ``articulated``, ``hingeless``, ``teetering`` or ``gimballed``.
    hinge_offset : float
        Radius (m) of the flap hinge (articulated), of the clamp of the elastic blade
        (hingeless), or of the teeter/gimbal pivot (0 for a centrally pivoted hub).
    lag_hinge_offset : float
        Radius (m) of the lag hinge; equal to ``hinge_offset`` unless given.
    flap_spring, lag_spring : float
        Root spring stiffnesses (N*m/rad).
    flap_damper, lag_damper : float
        Root damper rates (N*m*s/rad).
    pitch_link_stiffness : float or None
        Torsional stiffness of the pitch link and control system at the blade root (N*m/rad);
        None for a rigid control system.
    precone, delta3 : float
        Precone angle and pitch-flap coupling angle (rad).
    """

    type: str
    hinge_offset: float = 0.0
    lag_hinge_offset: float = 0.0
    flap_spring: float = 0.0
    lag_spring: float = 0.0
    flap_damper: float = 0.0
    lag_damper: float = 0.0
    pitch_link_stiffness: float | None = None
    precone: float = 0.0
    delta3: float = 0.0


@dataclass(frozen=True)
class AirfoilStation:
    """The airfoil used from ``r_over_R`` outboard (to the next station or the tip)."""

    r_over_R: float
    airfoil: object


@dataclass(frozen=True, eq=False)
class RotorSpec:
    """A rotor, in SI units (lengths m, angles rad, rotor speed rad/s).

    Spanwise quantities are :class:`SpanwiseDistribution` in r/R; missing aerodynamic data are None.
    """

    name: str
    num_blades: int
    radius: float
    root_cutout: float
    rotor_speed: float
    hub: HubSpec
    rotation: str = "counterclockwise"
    chord: SpanwiseDistribution | None = None
    twist: SpanwiseDistribution | None = None
    sweep: SpanwiseDistribution | None = None
    quarter_chord_offset: SpanwiseDistribution | None = None
    airfoils: tuple[AirfoilStation, ...] = ()
    blade: BladeProperties | None = None
    lock_number: float | None = None
    description: str = ""
    source: str = field(default="", compare=False)
    control_limits: ControlLimits = field(default_factory=ControlLimits)

    kind = "rotor"

    @property
    def tip_speed(self) -> float:
        """Omega * R (m/s)."""
        return self.rotor_speed * self.radius

    @property
    def disk_area(self) -> float:
        return np.pi * self.radius**2

    @property
    def structural_root(self) -> float:
        """Radius (m) where the elastic blade starts: the hinge, clamp or pivot."""
        return self.hub.hinge_offset

    def equivalent_chord(self) -> float:
        """Thrust-weighted chord 3 * int_0^1 c x**2 dx (m), x = r/R.

        Inboard of the root cutout the chord follows its own form (tables hold their end value,
        linear and polynomial forms extend), so this is N_b c / (pi R) exactly for a constant chord.
        """
        x = np.linspace(0.0, 1.0, 2001)
        return float(3.0 * np.trapezoid(self.chord(x) * x**2, x))

    def reference_scales(self, reference_mass_per_length: float | None = None) -> dict:
        """The nondimensionalization of seed 002 (Murugan & Ganguli 2005, Table 1) for this rotor:
        with ``m0`` the blade's reference mass per length (its ``nondimensional`` block, or the
        argument), ``mass_per_length`` m0 (kg/m), ``stiffness`` m0 Omega^2 R^4 (N m^2), ``force``
        m0 Omega^2 R^2 (N), ``moment`` m0 Omega^2 R^3 (N m), ``polar_inertia_per_length`` m0 R^2
        (kg m^2/m) and ``length`` R (m), at the rotor's own speed."""
        m0 = reference_mass_per_length
        if m0 is None:
            m0 = None if self.blade is None else self.blade.reference_mass_per_length
        if m0 is None:
            raise ValueError(f"rotor '{self.name}' has no reference mass per length (a blade 'nondimensional' "
                             "block); give it")
        omega, radius = self.rotor_speed, self.radius
        force = m0 * omega**2 * radius**2
        return {"mass_per_length": m0, "stiffness": force * radius**2, "force": force, "moment": force * radius,
                "polar_inertia_per_length": m0 * radius**2, "length": radius}

    def solidity(self) -> float:
        """Thrust-weighted solidity N_b c_e / (pi R); equals N_b c / (pi R) for constant chord."""
        return self.num_blades * self.equivalent_chord() / (np.pi * self.radius)

    def airfoil_at(self, r_over_R: float):
        """The airfoil that covers station ``r_over_R``."""
        current = self.airfoils[0].airfoil
        for station in self.airfoils:
            if r_over_R + 1e-12 >= station.r_over_R:
                current = station.airfoil
        return current

    def computed_lock_number(self, density: float = SEA_LEVEL_DENSITY) -> float:
        """gamma = rho a c R**4 / I_b with the chord at 0.75R, the airfoil lift slope at 0.75R and
        the flap inertia about the structural root (hinge or clamp)."""
        lift_slope = airfoil_lift_slope(self.airfoil_at(0.75))
        chord = float(self.chord(0.75))
        inertia = self.blade.flap_inertia(self.structural_root, self.radius)
        return density * lift_slope * chord * self.radius**4 / inertia


def airfoil_lift_slope(airfoil) -> float:
    """Incompressible lift slope (1/rad): analytic value, or the table's slope at the lowest Mach."""
    if airfoil.type == "analytic":
        return airfoil.lift_slope
    step = np.radians(2.0)  # central difference of the lowest-Mach column, interpolated at +-2 deg
    cl = np.interp([-step, step], airfoil.alpha, airfoil.cl[:, 0])
    return float((cl[1] - cl[0]) / (2.0 * step))


def parse_rotor(fields: Fields, name: str) -> RotorSpec:
    num_blades = fields.integer("num_blades", lower=1, upper=12)
    radius = fields.quantity("radius", "m", positive=True, upper=60.0)
    root_cutout = fields.quantity("root_cutout", "m", nonnegative=True, radius=radius)
    if root_cutout >= 0.5 * radius:
        raise fields.error("root_cutout", f"must lie inside half the radius ({0.5 * radius:.4g} m), "
                           f"got {root_cutout:.4g} m")
    if fields.require_one_of("rotor_speed", "tip_speed") == "tip_speed":
        tip_speed = fields.quantity("tip_speed", "m/s", positive=True, upper=400.0,
                                    hint=" (beyond the speed of sound)")
        rotor_speed = tip_speed / radius
    else:
        rotor_speed = fields.quantity("rotor_speed", "rad/s", positive=True, upper=1.0e4)
        if rotor_speed * radius > 400.0:
            raise fields.error("rotor_speed", f"tip speed {rotor_speed * radius:.0f} m/s is supersonic; check "
                               "the units (plain numbers are rad/s; write {value: 383, units: rpm})")
    rotation = fields.text("rotation", "counterclockwise", choices=("counterclockwise", "clockwise"))
    root_r = root_cutout / radius
    hub = _parse_hub(fields.mapping("hub"), radius, root_cutout)
    aero_kwargs = dict(root_r=root_r, radius=radius)
    chord = parse_distribution(fields, "chord", "m", nonnegative=True, upper=0.5 * radius, **aero_kwargs)
    twist = parse_distribution(fields, "twist", "rad", lower=-np.radians(80.0), upper=np.radians(80.0),
                               hint=ANGLE_HINT, **aero_kwargs)
    sweep, offset = _parse_sweep(fields, root_r, radius)
    airfoils = _parse_airfoils(fields, root_r)
    blade_fields = fields.mapping("blade", None)
    blade = None
    if blade_fields is not None:
        blade = parse_blade(blade_fields, radius=radius, rotor_speed=rotor_speed,
                            root_r=hub.hinge_offset / radius)
    lock_number = _check_lock_number(fields, hub, blade, chord, airfoils, radius)
    control_limits = parse_control_limits(fields.mapping("control_limits", None))
    description = fields.text("description", "")
    fields.finish()
    return RotorSpec(
        name, num_blades, radius, root_cutout, rotor_speed, hub, rotation, chord,
        twist if twist is not None else SpanwiseDistribution.constant(0.0, "rad"),
        sweep, offset, airfoils, blade, lock_number, description, fields.context.source, control_limits)


def _parse_hub(fields: Fields, radius: float, root_cutout: float) -> HubSpec:
    hub_type = fields.text("type", choices=HUB_TYPES)
    offset_bounds = dict(nonnegative=True, upper=0.5 * radius, radius=radius)
    if hub_type == "articulated":
        hinge = fields.quantity("hinge_offset", "m", **offset_bounds)
    elif hub_type == "hingeless":
        hinge = fields.quantity("hinge_offset", "m", root_cutout, **offset_bounds)
    else:
        hinge = fields.quantity("hinge_offset", "m", 0.0, **offset_bounds)
    spring = dict(nonnegative=True)
    angle = dict(lower=-np.radians(20.0), upper=np.radians(20.0), hint=ANGLE_HINT)
    hub = HubSpec(
        type=hub_type,
        hinge_offset=hinge,
        lag_hinge_offset=fields.quantity("lag_hinge_offset", "m", hinge, **offset_bounds),
        flap_spring=fields.quantity("flap_spring", "N*m/rad", 0.0, **spring),
        lag_spring=fields.quantity("lag_spring", "N*m/rad", 0.0, **spring),
        flap_damper=fields.quantity("flap_damper", "N*m*s/rad", 0.0, **spring),
        lag_damper=fields.quantity("lag_damper", "N*m*s/rad", 0.0, **spring),
        pitch_link_stiffness=fields.quantity("pitch_link_stiffness", "N*m/rad", None, positive=True),
        precone=fields.quantity("precone", "rad", 0.0, **angle),
        delta3=fields.quantity("delta3", "rad", 0.0, lower=-np.radians(60.0), upper=np.radians(60.0),
                               hint=ANGLE_HINT),
    )
    fields.finish()
    return hub


def _parse_sweep(fields: Fields, root_r: float, radius: float) -> tuple:
    """Sweep angle (rad, positive aft) and the quarter-chord line's chordwise offset aft of the
    pitch axis (m), one given and the other derived: tan(Lambda) = d(x_qc/R)/d(r/R), and a line
    from a sweep starts on the pitch axis at the root cutout. None and None for an unswept blade."""
    if fields.has("sweep") and fields.has("quarter_chord_offset"):
        raise fields.whole_error("give 'sweep' or 'quarter_chord_offset', not both")
    stations = np.linspace(root_r, 1.0, 201)
    if not fields.has("quarter_chord_offset"):
        sweep = parse_distribution(fields, "sweep", "rad", root_r=root_r, lower=-np.radians(60.0),
                                   upper=np.radians(60.0), hint=ANGLE_HINT)
        if sweep is None:
            return None, None
        slope = np.tan(sweep(stations))
        offset = radius * np.concatenate([[0.0], np.cumsum(0.5 * (slope[1:] + slope[:-1]) * np.diff(stations))])
        return sweep, SpanwiseDistribution("table", stations, offset, "m")
    offset = parse_distribution(fields, "quarter_chord_offset", "m", root_r=root_r, radius=radius,
                                lower=-radius, upper=radius)
    slope = np.gradient(offset(stations) / radius, stations)
    if offset.form == "polynomial":
        derivative = np.polynomial.polynomial.polyder(offset.coefficients / radius)
        slope = np.polynomial.polynomial.polyval(stations - offset.about, derivative)
    sweep = np.arctan(slope)
    if np.max(np.abs(sweep)) > np.radians(60.0):
        raise fields.error("quarter_chord_offset", "implies sweep beyond 60 deg")
    return SpanwiseDistribution("table", stations, sweep, "rad"), offset


def _parse_airfoils(fields: Fields, root_r: float) -> tuple[AirfoilStation, ...]:
    if fields.has("airfoil") and fields.has("airfoils"):
        raise fields.whole_error("give 'airfoil' (one for the whole blade) or 'airfoils', not both")
    if fields.has("airfoil"):
        return (AirfoilStation(0.0, fields.reference("airfoil", "airfoil")),)
    stations = []
    for entry in fields.mapping_list("airfoils", []):
        stations.append(AirfoilStation(entry.number("r_over_R", nonnegative=True, upper=1.0),
                                       entry.reference("airfoil", "airfoil")))
        entry.finish()
    if stations:
        r = [s.r_over_R for s in stations]
        if any(b <= a for a, b in zip(r, r[1:])):
            raise fields.error("airfoils", "stations must be listed root to tip with r_over_R increasing")
        if r[0] > root_r + 1e-9:
            raise fields.error("airfoils", f"the first airfoil must start at or inboard of the root "
                               f"cutout (r/R = {root_r:.4g}), got {r[0]:.4g}")
    return tuple(stations)


def _check_lock_number(fields, hub, blade, chord, airfoils, radius) -> float | None:
    """Compare a stated Lock number with gamma computed from the rotor's own data."""
    if not fields.has("lock_number"):
        return None
    raw = fields.raw("lock_number")
    sub = fields.mapping("lock_number") if isinstance(raw, dict) else None
    if sub is None:
        stated, density, tolerance = fields.number("lock_number", positive=True, upper=30.0), SEA_LEVEL_DENSITY, LOCK_NUMBER_TOLERANCE
    else:
        stated = sub.number("value", positive=True, upper=30.0)
        density = sub.quantity("density", "kg/m**3", SEA_LEVEL_DENSITY, positive=True)
        tolerance = sub.number("tolerance", LOCK_NUMBER_TOLERANCE, positive=True, upper=1.0)
        sub.finish()
    missing = [name for name, value in (("blade", blade), ("chord", chord), ("airfoil", airfoils or None))
               if value is None]
    if missing or blade.form == "sections":
        reason = "needs " + ", ".join(missing) if missing else "cannot be checked for a blade given by sections"
        raise fields.error("lock_number", reason)
    probe = RotorSpec("", 1, radius, 0.0, 1.0, hub, chord=chord, airfoils=airfoils, blade=blade)
    computed = probe.computed_lock_number(density)
    if abs(computed - stated) > tolerance * stated:
        raise fields.error(
            "lock_number", f"stated {stated:g}, but the blade data give {computed:.3f} "
            f"(rho = {density:g} kg/m**3, flap inertia about r = {hub.hinge_offset:.4g} m); "
            f"the tolerance is {100 * tolerance:g} %")
    return stated
