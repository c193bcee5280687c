"""Seed 001's generic-stiffness blade (Chattopadhyay and McCarthy, Study A, Eqs. 7-16)."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import openmdao.api as om

from ...specs import IsotropicMaterial
from ..dynamics.blade_modes_comp import PROPERTY_UNITS
from .blade_properties_comp import ChordScaledSection, segment_overlap


class GenericStiffnessBladeComp(ChordScaledSection, om.ExplicitComponent):
    """Element properties of a blade whose stiffnesses scale with the fourth power of the local
    chord ratio ``cbar = c/c_r`` (Eq. 9: ``EI_flap = EI_flap_r cbar^4``, likewise ``EI_lag``
    and ``GJ``), with the structural area of Eqs. 12-13, ``A = (EI_flap + EI_lag)/(E k^2)``, of a
    radius of gyration ``k = k_r cbar`` (so ``A`` scales with ``cbar^2``; the report leaves k's
    spanwise form out), the walls' mass ``rho A`` (Eq. 11) and a nonstructural mass per length per
    segment (``num_segments`` equal segments from the structural root to the tip; the report's
    nodal values of Eq. 14 taken as segment values) at the elastic axis.

    Inputs: ``element_chord`` (m, at the element midpoints), ``chord_root`` (m, c_r, the name the tapered
    chord promotes its root chord under), ``EI_flap_root``, ``EI_lag_root``, ``GJ_root``
    (N m^2), ``gyration_radius_root`` (m, k_r) and ``nonstructural_mass`` (kg/m per segment).
    Outputs per element: the seven element properties (offsets zero), ``structural_area`` (m^2).
    The polar inertia is the walls' ``rho A k^2`` plus the nonstructural mass's at a radius of
    gyration ``nonstructural_gyration`` times the chord (an assumption: the report gives none).
    Analytic partials.
    """

    PROVIDES_AREA = True
    ELEMENT_OUTPUTS = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length", "cg_offset",
                       "tension_center_offset")
    ROOT_STIFFNESS: ClassVar[dict] = {"EI_flap": "EI_flap_root", "EI_lag": "EI_lag_root", "GJ": "GJ_root"}

    def initialize(self):
        self.declare_chord_options(self.options)
        self.options.declare("material", types=IsotropicMaterial, recordable=False, desc="structural material")
        self.options.declare("num_segments", types=int, default=6, lower=1, desc="segments of nonstructural mass")
        self.options.declare("nonstructural_gyration", types=float, default=0.25, lower=0.0,
                             desc="radius of gyration of the nonstructural mass over the chord")
        self.options.declare("values", types=dict, default={}, desc="input defaults (SI)")

    def setup(self):
        self.add_element_chord()
        n, segments = self.options["num_elements"], self.options["num_segments"]
        self.overlap = segment_overlap(self.options["rotor"], n, segments)
        values = self.options["values"]
        rotor = self.options["rotor"]
        self.add_input("chord_root", val=values.get("chord_root", float(rotor.chord(0.0))), units="m",
                       desc="root chord c_r")
        for name, root in self.ROOT_STIFFNESS.items():
            self.add_input(root, val=values.get(root, 1.0), units="N*m**2", desc=f"{name} at the root chord")
        self.add_input("gyration_radius_root", val=values.get("gyration_radius_root", 0.1), units="m",
                       desc="radius of gyration of the structural section at the root chord, k_r")
        self.add_input("nonstructural_mass", val=values.get("nonstructural_mass", np.zeros(segments)),
                       units="kg/m", desc="nonstructural mass per length of each segment")
        for name in self.ELEMENT_OUTPUTS:
            units, desc = PROPERTY_UNITS[name]
            self.add_output(name, val=np.zeros(n), units=units, desc=f"{desc} of every element")
        self.add_output("structural_area", val=np.zeros(n), units="m**2", desc="structural area of every element")
        rows = np.arange(n)
        diagonal = {"rows": rows, "cols": rows}
        column = {"rows": rows, "cols": np.zeros(n, dtype=int)}
        for name, root in self.ROOT_STIFFNESS.items():
            self.declare_partials(name, "element_chord", **diagonal)
            self.declare_partials(name, ["chord_root", root], **column)
        for name in ("structural_area", "mass_per_length", "polar_inertia_per_length"):
            self.declare_partials(name, "element_chord", **diagonal)
            self.declare_partials(name, ["chord_root", "EI_flap_root", "EI_lag_root", "gyration_radius_root"], **column)
        seg = np.nonzero(self.overlap)
        for name in ("mass_per_length", "polar_inertia_per_length"):
            self.declare_partials(name, "nonstructural_mass", rows=seg[0], cols=seg[1])

    def _evaluate(self, inputs):
        material = self.options["material"]
        chord = inputs["element_chord"]
        ratio = chord / inputs["chord_root"][0]
        k_root = inputs["gyration_radius_root"][0]
        bending = inputs["EI_flap_root"][0] + inputs["EI_lag_root"][0]
        area = bending * ratio**2 / (material.E * k_root**2)
        nonstructural = self.overlap @ inputs["nonstructural_mass"]
        arm = self.options["nonstructural_gyration"] * chord
        return chord, ratio, k_root, bending, area, nonstructural, arm

    def compute(self, inputs, outputs):
        material = self.options["material"]
        _, ratio, k_root, _, area, nonstructural, arm = self._evaluate(inputs)
        for name, root in self.ROOT_STIFFNESS.items():
            outputs[name] = inputs[root][0] * ratio**4
        outputs["structural_area"] = area
        outputs["mass_per_length"] = material.density * area + nonstructural
        outputs["polar_inertia_per_length"] = material.density * area * (k_root * ratio) ** 2 + nonstructural * arm**2
        outputs["cg_offset"] = 0.0
        outputs["tension_center_offset"] = 0.0

    def compute_partials(self, inputs, partials):
        rho = self.options["material"].density
        chord, ratio, k_root, bending, area, nonstructural, arm = self._evaluate(inputs)
        c_r = inputs["chord_root"][0]
        d_ratio_d_chord = 1.0 / c_r                                 # element by element
        d_ratio_d_root = -ratio / c_r
        for name, root in self.ROOT_STIFFNESS.items():
            value = inputs[root][0]
            partials[name, "element_chord"] = 4.0 * value * ratio**3 * d_ratio_d_chord
            partials[name, "chord_root"] = 4.0 * value * ratio**3 * d_ratio_d_root
            partials[name, root] = ratio**4
        # A = B cbar^2 / (E k_r^2); m = rho A + w; I = rho A k_r^2 cbar^2 + w (g c)^2
        d_area = {"ratio": 2.0 * area / ratio, "bending": area / bending, "k": -2.0 * area / k_root}
        inertia = rho * area * (k_root * ratio) ** 2
        d_inertia = {"ratio": 4.0 * inertia / ratio, "bending": inertia / bending, "k": 0.0 * ratio}
        g = self.options["nonstructural_gyration"]
        for name, d, scale in (("structural_area", d_area, 1.0), ("mass_per_length", d_area, rho),
                               ("polar_inertia_per_length", d_inertia, 1.0)):
            partials[name, "element_chord"] = scale * d["ratio"] * d_ratio_d_chord
            partials[name, "chord_root"] = scale * d["ratio"] * d_ratio_d_root
            partials[name, "EI_flap_root"] = scale * d["bending"]
            partials[name, "EI_lag_root"] = scale * d["bending"]
            partials[name, "gyration_radius_root"] = scale * d["k"]
        # the nonstructural mass's polar inertia follows the chord too
        partials["polar_inertia_per_length", "element_chord"] = partials["polar_inertia_per_length", "element_chord"] \
            + 2.0 * nonstructural * g**2 * chord
        seg = np.nonzero(self.overlap)
        partials["mass_per_length", "nonstructural_mass"] = self.overlap[seg]
        partials["polar_inertia_per_length", "nonstructural_mass"] = (self.overlap * (arm**2)[:, None])[seg]
