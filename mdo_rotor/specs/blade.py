"""Spanwise structural and inertial properties of a rotor blade.

Three forms, under a rotor's ``blade:`` field:

1. ``uniform:`` block, one constant per property::

       blade:
         uniform: {EI_flap: ..., EI_lag: ..., GJ: ..., EA: ..., mass_per_length: ...,
                   polar_inertia_per_length: ...}

2. one spanwise distribution per property (any form of :mod:`.distribution`, e.g.
   ``EI_flap: {units: lbf*ft**2, table: [[0.1, 10277], [1.0, 10277]]}``);

3. ``sections:``, a cross-section per station (``[{r_over_R: 0.2, section: NAME_OR_INLINE}, ...]``),
   whose stiffness and mass the structures discipline computes. ``scale_with_chord: true`` scales a
   two-cell section's dimensions and wall thicknesses with the local chord (seed 001, Eq. 19).

Properties: ``EI_flap`` (bending in the flapwise plane, i.e. about the chordwise axis),
``EI_lag``, ``GJ`` (N*m**2), ``EA`` (N; optional, inextensible when absent), ``mass_per_length``
(kg/m), ``polar_inertia_per_length`` (kg*m**2/m, about the elastic axis) or instead
``polar_radius_of_gyration`` (m), and the chordwise offsets ``cg_offset``,
``tension_center_offset`` and ``aerodynamic_center_offset`` (m, positive forward of the elastic
axis; default 0).

``rigid: true`` declares a rigid blade (the thesis' rotors): no stiffness is given, only mass
and inertia, and the blade moves only about its hinges.

``nondimensional: {reference_mass_per_length: m0}`` makes the values of forms 1 and 2
nondimensional as in seed 002, Table 1: stiffness over m0*Omega**2*R**4, EA over m0*Omega**2*R**2,
mass over m0, polar inertia over m0*R**2 (radius of gyration and offsets over R), with the rotor's
own radius and rotor speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .distribution import SpanwiseDistribution, parse_distribution
from .reader import MISSING, Fields

STIFFNESS_PROPERTIES = ("EI_flap", "EI_lag", "GJ")
OFFSET_PROPERTIES = ("cg_offset", "tension_center_offset", "aerodynamic_center_offset")


@dataclass(frozen=True)
class SectionStation:
    """A cross-section placed at a blade station.

    Attributes
    ----------
    r_over_R : float
    section : BoxBeamSection or TwoCellBoxSection
    scale : float or None
        Geometric scale of the section (all lengths); None to follow the local chord when the
        blade's ``scale_with_chord`` is set, otherwise 1.
    nonstructural_mass : float
        Mass per length added at the station (kg/m), beyond the section's own.
    """

    r_over_R: float
    section: object
    scale: float | None = None
    nonstructural_mass: float = 0.0


@dataclass(frozen=True, eq=False)
class BladeProperties:
    """Spanwise blade properties in SI units; each is a :class:`SpanwiseDistribution` in r/R.

    ``sections`` is set instead of the stiffness and mass distributions when the blade is given
    by cross-sections.
    """

    form: str  # "uniform", "distributions" or "sections"
    EI_flap: SpanwiseDistribution | None = None
    EI_lag: SpanwiseDistribution | None = None
    GJ: SpanwiseDistribution | None = None
    EA: SpanwiseDistribution | None = None
    mass_per_length: SpanwiseDistribution | None = None
    polar_inertia_per_length: SpanwiseDistribution | None = None
    cg_offset: SpanwiseDistribution | None = None
    tension_center_offset: SpanwiseDistribution | None = None
    aerodynamic_center_offset: SpanwiseDistribution | None = None
    sections: tuple[SectionStation, ...] = ()
    scale_with_chord: bool = False
    rigid: bool = False
    reference_mass_per_length: float | None = None      # m0 (kg/m) of a nondimensional definition

    def blade_mass(self, r_start: float, radius: float, num_points: int = 2001) -> float:
        """Mass (kg) of one blade from ``r_start`` (m) to the tip, from ``mass_per_length``."""
        r = np.linspace(r_start, radius, num_points)
        return float(np.trapezoid(self.mass_per_length(r / radius), r))

    def flap_inertia(self, hinge: float, radius: float, num_points: int = 2001) -> float:
        """Mass moment of inertia (kg*m**2) about a flap hinge at ``hinge`` (m)."""
        r = np.linspace(hinge, radius, num_points)
        return float(np.trapezoid(self.mass_per_length(r / radius) * (r - hinge) ** 2, r))


def parse_blade(fields: Fields, *, radius: float, rotor_speed: float, root_r: float) -> BladeProperties:
    """Read a rotor's ``blade`` mapping; ``root_r`` is r/R of the structural root."""
    if fields.has("sections"):
        blade = _parse_sections(fields, root_r)
        fields.finish()
        return blade

    rigid = fields.flag("rigid", False)
    scales = _scales(fields, radius, rotor_speed)
    uniform = fields.has("uniform")
    source = fields.mapping("uniform") if uniform else fields

    def read(key, units, required=True, **bounds):
        # Nondimensional values are plain numbers; the scaling below gives them their units.
        distribution = parse_distribution(
            source, key, None if scales else units, root_r=root_r,
            radius=None if scales else radius, default=MISSING if required else None, **bounds)
        if distribution is None:
            return None
        if uniform and distribution.form != "constant":
            raise source.error(key, "a 'uniform' block takes one constant value per property")
        return _scaled(distribution, scales.get(key, 1.0), units) if scales else distribution

    if rigid:
        given = [key for key in STIFFNESS_PROPERTIES + ("EA",) if source.has(key)]
        if given:
            raise source.error(given[0], "a rigid blade takes no stiffness; remove it or 'rigid: true'")
        values = {}
    else:
        values = {key: read(key, "N*m**2", positive=True) for key in STIFFNESS_PROPERTIES}
        values["EA"] = read("EA", "N", required=False, positive=True)
    values["mass_per_length"] = read("mass_per_length", "kg/m", positive=True)
    has_inertia, has_gyration = source.has("polar_inertia_per_length"), source.has("polar_radius_of_gyration")
    if has_inertia and has_gyration or not (has_inertia or has_gyration or rigid):
        raise source.whole_error(
            "give exactly one of 'polar_inertia_per_length' and 'polar_radius_of_gyration'")
    if not (has_inertia or has_gyration):
        values["polar_inertia_per_length"] = None
    elif has_inertia:
        values["polar_inertia_per_length"] = read("polar_inertia_per_length", "kg*m**2/m", positive=True)
    else:
        gyration = read("polar_radius_of_gyration", "m", positive=True)
        mass = values["mass_per_length"]
        values["polar_inertia_per_length"] = _product_of(mass, gyration, power=2)
    for key in OFFSET_PROPERTIES:
        values[key] = read(key, "m", required=False) or SpanwiseDistribution.constant(0.0, "m")
    if uniform:
        source.finish()
    fields.finish()
    return BladeProperties("uniform" if uniform else "distributions", rigid=rigid,
                           reference_mass_per_length=scales.get("mass_per_length"), **values)



def _scales(fields: Fields, radius: float, rotor_speed: float) -> dict:
    """Factors that turn seed-002-style nondimensional properties into SI (empty when SI)."""
    block = fields.mapping("nondimensional", None)
    if block is None:
        return {}
    m0 = block.quantity("reference_mass_per_length", "kg/m", positive=True)
    block.finish()
    stiffness = m0 * rotor_speed**2 * radius**4
    return {
        "EI_flap": stiffness, "EI_lag": stiffness, "GJ": stiffness,
        "EA": m0 * rotor_speed**2 * radius**2,
        "mass_per_length": m0,
        "polar_inertia_per_length": m0 * radius**2,
        "polar_radius_of_gyration": radius,
        **{key: radius for key in OFFSET_PROPERTIES},
    }


def _scaled(distribution: SpanwiseDistribution, factor: float, units: str | None) -> SpanwiseDistribution:
    if factor == 1.0:
        return distribution
    coefficients = None if distribution.coefficients is None else distribution.coefficients * factor
    return SpanwiseDistribution(distribution.form, distribution.r_over_R, distribution.values * factor,
                                units, distribution.about, coefficients)


def _product_of(mass: SpanwiseDistribution, gyration: SpanwiseDistribution, power: int) -> SpanwiseDistribution:
    """mass * gyration**power as a table on the union of both distributions' stations."""
    if mass.form == "constant" and gyration.form == "constant":
        return SpanwiseDistribution.constant(mass.values[0] * gyration.values[0] ** power, "kg*m**2/m")
    stations = np.unique(np.concatenate([mass.r_over_R, gyration.r_over_R, np.linspace(
        min(mass.r_over_R.min(), gyration.r_over_R.min()), 1.0, 101)]))
    return SpanwiseDistribution("table", stations, mass(stations) * gyration(stations) ** power,
                                "kg*m**2/m")


def _parse_sections(fields: Fields, root_r: float) -> BladeProperties:
    scale_with_chord = fields.flag("scale_with_chord", False)
    stations = []
    for entry in fields.mapping_list("sections"):
        station = SectionStation(
            r_over_R=entry.number("r_over_R", nonnegative=True, upper=1.0),
            section=entry.reference("section", "section"),
            scale=entry.number("scale", None, positive=True),
            nonstructural_mass=entry.quantity("nonstructural_mass", "kg/m", 0.0, nonnegative=True),
        )
        entry.finish()
        if scale_with_chord and station.section.type != "two_cell_box":
            raise entry.error("section", "scale_with_chord needs two-cell sections, which carry a chord")
        stations.append(station)
    r = np.array([s.r_over_R for s in stations])
    if np.any(np.diff(r) <= 0.0):
        raise fields.error("sections", "stations must be listed root to tip with r_over_R increasing")
    if len(r) > 1 and (r[0] > root_r + 1e-9 or r[-1] < 1.0 - 1e-9):
        raise fields.error("sections", f"stations must cover the blade from r/R = {root_r:.4g} to 1 "
                           f"(they cover {r[0]:.4g} to {r[-1]:.4g})")
    return BladeProperties("sections", sections=tuple(stations), scale_with_chord=scale_with_chord)
