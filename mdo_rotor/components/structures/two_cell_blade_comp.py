"""Seed 001's two-cell spar along the blade, scaled with the local chord (Study B and C)."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import openmdao.api as om

from ...specs import IsotropicMaterial, TwoCellBoxSection
from ...utils import stationwise
from ..dynamics.blade_modes_comp import PROPERTY_UNITS
from .blade_properties_comp import ChordScaledSection, segment_overlap
from .two_cell_box_comp import CORNER_OUTPUTS, NUM_CORNERS, TwoCellBoxComp

KERNEL_INPUTS = {"chord": 1, "member_thickness": 5}


class TwoCellBladeComp(ChordScaledSection, om.ExplicitComponent):
    """Element properties of an isotropic two-cell box (``TwoCellBoxComp``'s section, outer
    dimensions fixed fractions of the chord) at every element, its wall thicknesses scaled with
    the local chord from their root values, ``t_i = t_ir c/c_r`` (Chattopadhyay and McCarthy,
    Eq. 19), and nonstructural masses per length at the chordwise stations ``mass_x_over_c`` per
    segment (``num_segments`` equal segments from the structural root to the tip; Eq. 22's
    w_c and w_t).

    Inputs: ``element_chord`` (m, at the element midpoints), ``chord_root`` (m, c_r), ``member_thickness_root``
    (m: front, middle, rear web, top, bottom at c_r) and ``nonstructural_mass`` (kg/m, segments x
    mass stations). Outputs per element: the seven element properties (offsets forward of the
    shear centre, the elastic axis), ``EA`` (N), ``structural_area`` (m^2),
    ``shear_center_x_over_c``, ``cg_offset_over_c`` (seed 001's x_e), ``aerodynamic_center_offset``
    (the quarter chord forward of the shear centre, m) and the six wall corners about the tension
    centre, ``corner_y`` and ``corner_z`` (elements x 6, m; for ``CornerStressComp``). Partials by
    element-wise complex step of the section
    kernel, chained to the chord stations, the root chord and the segments.
    """

    PROVIDES_AREA = True
    ELEMENT_OUTPUTS = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length", "cg_offset",
                       "tension_center_offset")
    OUTPUTS: ClassVar[dict] = {**{name: None for name in ELEMENT_OUTPUTS},
               "EA": ("N", "axial stiffness"),
               "structural_area": ("m**2", "structural (wall) area"),
               "shear_center_x_over_c": (None, "shear centre aft of the leading edge over chord"),
               "cg_offset_over_c": (None, "centre of gravity forward of the shear centre over chord (x_e)"),
               "aerodynamic_center_offset": ("m", "quarter chord forward of the shear centre")}

    def initialize(self):
        self.declare_chord_options(self.options)
        self.options.declare("material", types=IsotropicMaterial, recordable=False, desc="wall material")
        self.options.declare("web_x_over_c", types=tuple, desc="front, middle, rear web stations over chord")
        self.options.declare("web_height_over_c", types=tuple, desc="outer web heights over chord")
        self.options.declare("mass_x_over_c", types=tuple, default=(), desc="nonstructural mass stations over chord")
        self.options.declare("num_segments", types=int, default=10, lower=1, desc="segments of nonstructural mass")
        self.options.declare("values", types=dict, default={}, desc="input defaults (SI)")

    @classmethod
    def from_section(cls, section: TwoCellBoxSection, root_chord: float, num_segments: int = 10, **options):
        """A spar of a section spec's geometry, material and masses, its reference thicknesses
        (at the section's chord) scaled to the root chord ``root_chord`` (m) as input defaults."""
        names = ("front_web", "middle_web", "rear_web", "top", "bottom")
        scale = root_chord / section.chord
        masses = [m.mass_per_length for m in section.nonstructural_masses]
        values = {"chord_root": root_chord,
                  "member_thickness_root": np.array([section.thickness[name] for name in names]) * scale,
                  "nonstructural_mass": np.tile(masses, (num_segments, 1)) if masses else np.zeros((num_segments, 0))}
        return cls(material=section.material, web_x_over_c=tuple(section.web_x_over_c),
                   web_height_over_c=tuple(section.web_height_over_c),
                   mass_x_over_c=tuple(m.x_over_c for m in section.nonstructural_masses),
                   num_segments=num_segments, values=values, **options)

    def setup(self):
        self.add_element_chord()
        rotor, n = self.options["rotor"], self.options["num_elements"]
        segments, masses = self.options["num_segments"], len(self.options["mass_x_over_c"])
        self.overlap = segment_overlap(rotor, n, segments)
        self.section = TwoCellBoxComp(num_stations=n, material=self.options["material"],
                                      web_x_over_c=self.options["web_x_over_c"],
                                      web_height_over_c=self.options["web_height_over_c"],
                                      mass_x_over_c=self.options["mass_x_over_c"])
        values = self.options["values"]
        self.add_input("chord_root", val=values.get("chord_root", float(rotor.chord(0.0))), units="m",
                       desc="root chord c_r of the root thicknesses")
        self.add_input("member_thickness_root", val=values.get("member_thickness_root", np.full(5, 1e-3)), units="m",
                       desc="front, middle, rear web, top and bottom thickness at the root chord")
        self.kernel_inputs = dict(KERNEL_INPUTS)
        if masses:
            self.add_input("nonstructural_mass", val=values.get("nonstructural_mass", np.zeros((segments, masses))),
                           units="kg/m", desc="nonstructural masses per length, per segment and mass station")
            self.kernel_inputs["nonstructural_mass"] = masses
        for name, meta in self.OUTPUTS.items():
            units, desc = meta or (PROPERTY_UNITS[name][0], f"{PROPERTY_UNITS[name][1]} of every element")
            self.add_output(name, val=np.zeros(n), units=units, desc=desc)
        for name, (units, desc) in CORNER_OUTPUTS.items():
            self.add_output(name, val=np.zeros((n, NUM_CORNERS)), units=units, desc=desc)
        self.declare_partials([*self.OUTPUTS, *CORNER_OUTPUTS], list(self._design_inputs()))

    def _design_inputs(self):
        names = ["element_chord", "chord_root", "member_thickness_root"]
        return names + (["nonstructural_mass"] if "nonstructural_mass" in self.kernel_inputs else [])

    def _kernel_values(self, inputs):
        chord = inputs["element_chord"]
        values = {"chord": chord, "member_thickness": np.outer(chord / inputs["chord_root"][0],
                                                              inputs["member_thickness_root"])}
        if "nonstructural_mass" in self.kernel_inputs:
            values["nonstructural_mass"] = self.overlap @ inputs["nonstructural_mass"]
        return values

    def _evaluate(self, values):
        props = self.section.evaluate(values)
        shear_center = props["shear_center_x_over_c"]
        chord = values["chord"]
        tension = props["tension_center_x_over_c"]
        return {"EI_flap": props["EI_flap"], "EI_lag": props["EI_lag"], "GJ": props["GJ"],
                "mass_per_length": props["mass_per_length"], "polar_inertia_per_length": props["polar_inertia_per_length"],
                "cg_offset": props["cg_offset"], "tension_center_offset": (shear_center - tension) * chord,
                "EA": props["EA"], "structural_area": props["area"], "shear_center_x_over_c": shear_center,
                "cg_offset_over_c": props["cg_offset_over_c"],
                "aerodynamic_center_offset": (shear_center - 0.25) * chord,
                "corner_y": props["corner_y"], "corner_z": props["corner_z"]}

    def compute(self, inputs, outputs):
        for name, value in self._evaluate(self._kernel_values(inputs)).items():
            outputs[name] = value

    def compute_partials(self, inputs, partials):
        n = self.options["num_elements"]
        values = self._kernel_values(inputs)
        names = [*self.OUTPUTS, *CORNER_OUTPUTS]
        blocks = stationwise.complex_step_blocks(self._evaluate, values, names, n)
        chord, c_r, t_root = values["chord"], inputs["chord_root"][0], inputs["member_thickness_root"]
        for name in names:
            size = NUM_CORNERS if name in CORNER_OUTPUTS else 1               # values per element
            d_chord = blocks[name, "chord"].reshape(n, size)
            d_thickness = blocks[name, "member_thickness"].reshape(n, size, 5)
            # t_e = t_root c_e / c_r
            via_thickness = d_thickness @ t_root / c_r                             # (elements, size)
            partials[name, "element_chord"] = ((d_chord + via_thickness)[:, :, None]
                                               * np.eye(n)[:, None, :]).reshape(n * size, -1)
            partials[name, "chord_root"] = (-via_thickness * (chord / c_r)[:, None]).ravel()
            partials[name, "member_thickness_root"] = (d_thickness * (chord / c_r)[:, None, None]).reshape(n * size, 5)
            if "nonstructural_mass" in self.kernel_inputs:
                d_mass = blocks[name, "nonstructural_mass"].reshape(n, size, -1)          # (elements, size, masses)
                partials[name, "nonstructural_mass"] = np.einsum("ekm,es->eksm", d_mass,
                                                                 self.overlap).reshape(n * size, -1)
