"""A swept blade's sections referred to the straight pitch axis: the offset ``d`` of the
quarter-chord line (the lifting line of seed 001 Eq. 29) carries each section, box and masses
alike, aft of the axis the beam bends and twists about.

The beam stays straight along the pitch axis (``beam_fe``); each section is moved aft by ``d``
from where the section model puts it (its own elastic axis on the pitch axis), so its centre of
gravity, tension centre and aerodynamic centre lie ``d`` further aft, and its polar inertia about
the axis grows by the parallel-axis terms:

    e_g' = e_g - d,    e_A' = e_A - d,    I_p' = I_p + m (d^2 - 2 e_g d),

with ``e_g``, ``e_A`` forward of the section's elastic axis and ``I_p`` about it (so that
``I_p' = I_cg + m e_g'^2``). Those offsets couple flap and torsion in the modes (inertia, the
propeller moment, the centrifugal force on the offset mass, the tension at the offset tension
centre) and, through the aerodynamic centre, in the airloads (``periodic_response.aero_loads``).
This is CAMRAD's description of a swept blade: sectional offsets from a straight elastic axis.
``d`` is the quarter-chord line's offset exactly when the section's elastic axis is at its
quarter chord (seed 001 study C's box, symmetric about 25 % chord); otherwise the quarter chord
lies ``d - ac_offset`` aft of the axis (``periodic_response.aero_loads``). What the description
leaves out is the curved beam itself, the bending and torsion of the swept outboard part about
its own inclined axes, a second-order effect while the tip offset is small against the span.
Only ``LiftingLineSweepComp`` gives ``d`` with the sweep; with another sweep parameterization the
offsets stay the rotor file's.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec
from ...utils.stationwise import linear_interpolation_matrix

# The properties a sweep offsets: units and descriptions (those of the modes' inputs).
PROPERTY_UNITS = {"cg_offset": ("m", "centre of gravity forward of the elastic axis"),
                  "tension_center_offset": ("m", "tension centre forward of the elastic axis"),
                  "polar_inertia_per_length": ("kg*m**2/m", "polar mass moment of inertia about the elastic axis")}
OFFSET_PROPERTIES = tuple(PROPERTY_UNITS)


def about_pitch_axis(properties: dict, offset) -> dict:
    """The offset properties of ``properties`` (the section model's, per element) for sections
    whose quarter chord lies ``offset`` (m, per element) aft of the pitch axis; those of
    :data:`OFFSET_PROPERTIES` that ``properties`` has."""
    d = np.asarray(offset)
    out = {}
    if "cg_offset" in properties:
        out["cg_offset"] = properties["cg_offset"] - d
    if "tension_center_offset" in properties:
        out["tension_center_offset"] = properties["tension_center_offset"] - d
    if "polar_inertia_per_length" in properties:
        out["polar_inertia_per_length"] = (properties["polar_inertia_per_length"]
                                           + properties["mass_per_length"] * (d**2 - 2.0 * properties["cg_offset"] * d))
    return out


def element_offsets(rotor: RotorSpec, element_r_over_R) -> np.ndarray:
    """The rotor file's quarter-chord offset (m, aft) at the beam elements; zero unswept."""
    x = np.asarray(element_r_over_R, dtype=float)
    if rotor.quarter_chord_offset is None:
        return np.zeros_like(x)
    return np.asarray(rotor.quarter_chord_offset(x), dtype=float) * np.ones_like(x)


class SweptSectionComp(om.ExplicitComponent):
    """The element offsets and polar inertia about the pitch axis (:func:`about_pitch_axis`) from
    those of the section models (inputs ``section_<property>``, ``mass_per_length``) and the
    quarter-chord offset ``quarter_chord_offset`` (m, aft) at the aerodynamic stations
    ``r_over_R``, interpolated linearly to the element midpoints ``element_r_over_R`` (and
    extrapolated linearly beyond the end stations). Outputs ``cg_offset``,
    ``tension_center_offset`` and ``polar_inertia_per_length`` (those of ``properties``);
    analytic partials (element by element, and through the interpolation for the offset)."""

    def initialize(self):
        self.options.declare("r_over_R", types=np.ndarray, desc="aerodynamic stations of the offset input")
        self.options.declare("element_r_over_R", types=np.ndarray, desc="element midpoints")
        self.options.declare("properties", types=tuple, default=OFFSET_PROPERTIES, desc="properties to refer")
        self.options.declare("offset", types=np.ndarray, default=None, allow_none=True,
                             desc="default quarter-chord offset at the stations (m)")

    def setup(self):
        stations, elements = self.options["r_over_R"], self.options["element_r_over_R"]
        unknown = set(self.options["properties"]) - set(OFFSET_PROPERTIES)
        if unknown:
            raise ValueError(f"{self.msginfo}: {sorted(unknown)} are not offset properties {OFFSET_PROPERTIES}")
        self.map = linear_interpolation_matrix(stations, elements)
        self.map_rows, self.map_cols = np.nonzero(self.map)
        n = len(elements)
        offset = self.options["offset"]
        self.add_input("quarter_chord_offset", val=np.zeros(len(stations)) if offset is None else offset, units="m",
                       desc="quarter-chord line aft of the pitch axis at the aerodynamic stations")
        self.add_input("mass_per_length", val=np.ones(n), units="kg/m", desc="mass per length of every element")
        rows = np.arange(n)
        needs_cg = "polar_inertia_per_length" in self.options["properties"]
        inputs = set(self.options["properties"]) | ({"cg_offset"} if needs_cg else set())
        for name in OFFSET_PROPERTIES:
            if name in inputs:
                units, desc = PROPERTY_UNITS[name]
                self.add_input(f"section_{name}", val=np.zeros(n), units=units,
                               desc=f"{desc}, of the section model (about its own elastic axis)")
        for name in self.options["properties"]:
            units, desc = PROPERTY_UNITS[name]
            self.add_output(name, val=np.zeros(n), units=units, desc=f"{desc}, about the pitch axis")
            self.declare_partials(name, f"section_{name}", rows=rows, cols=rows, val=1.0)
            if name == "polar_inertia_per_length":
                self.declare_partials(name, "quarter_chord_offset", rows=self.map_rows, cols=self.map_cols)
            else:                                                   # e' = e - d: constant
                self.declare_partials(name, "quarter_chord_offset", rows=self.map_rows, cols=self.map_cols,
                                      val=-self.map[self.map_rows, self.map_cols])
        if needs_cg:
            self.declare_partials("polar_inertia_per_length", ["mass_per_length", "section_cg_offset"],
                                  rows=rows, cols=rows)

    def _values(self, inputs):
        return {name[len("section_"):] if name.startswith("section_") else name: inputs[name] for name in inputs}

    def compute(self, inputs, outputs):
        values = self._values(inputs)
        referred = about_pitch_axis(values, self.map @ inputs["quarter_chord_offset"])
        for name in self.options["properties"]:
            outputs[name] = referred[name]

    def compute_partials(self, inputs, partials):
        if "polar_inertia_per_length" not in self.options["properties"]:
            return
        d = self.map @ inputs["quarter_chord_offset"]
        rows, cols = self.map_rows, self.map_cols
        m, e = inputs["mass_per_length"], inputs["section_cg_offset"]
        name = "polar_inertia_per_length"
        partials[name, "quarter_chord_offset"] = (m * (2.0 * d - 2.0 * e))[rows] * self.map[rows, cols]
        partials[name, "mass_per_length"] = d**2 - 2.0 * e * d
        partials[name, "section_cg_offset"] = -2.0 * m * d
