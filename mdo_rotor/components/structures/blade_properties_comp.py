"""The blade's element properties as the outputs of section models: the rotor file's own
(``BladePropertiesComp``), and what every section model of a trimmed rotor shares."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec
from ...utils.stationwise import linear_interpolation_matrix
from ..dynamics import beam_fe
from ..dynamics.blade_modes_comp import PROPERTY_UNITS
from ..planform.parameterization_comps import claim
from .blade_properties import blade_properties
from .swept_sections import OFFSET_PROPERTIES, SweptSectionComp

ELEMENT_PROPERTIES = beam_fe.PROPERTY_NAMES        # what the modes and the loads take, per element
RIGID_PROPERTIES = ("mass_per_length", "cg_offset", "polar_inertia_per_length")


def element_midpoints(rotor, num_elements: int) -> np.ndarray:
    """Midpoint radii (m) of the equal beam elements from the structural root to the tip."""
    return beam_fe.uniform_mesh(rotor.structural_root, rotor.radius, num_elements).midpoints


def file_element_properties(rotor, num_elements: int, names) -> dict:
    """The rotor file's ``names`` at the element midpoints (offsets zero where it gives none)."""
    props = blade_properties(rotor, element_midpoints(rotor, num_elements) / rotor.radius)
    return {name: np.zeros(num_elements) if props.get(name) is None else np.asarray(props[name], dtype=float)
            for name in names}


class BladePropertiesComp(om.ExplicitComponent):
    """The rotor file's blade at the element midpoints as a section model: input
    ``<property>_values`` (one value per element, defaulting to the file's) is output
    ``<property>``, with unit partials. The default section model of the trimmed rotor, so the
    element properties reach the modes through the graph and can be optimized element by element;
    other section models (box beams, the two-cell spar, seed 001's generic stiffness, seed 002's
    uniform blade) replace some or all of its outputs.
    """

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor with blade properties")
        self.options.declare("num_elements", types=int, lower=1, desc="structural elements")
        self.options.declare("properties", types=tuple, default=ELEMENT_PROPERTIES,
                             desc="element properties to output")

    def setup(self):
        rotor, n = self.options["rotor"], self.options["num_elements"]
        unknown = set(self.options["properties"]) - set(PROPERTY_UNITS)
        if unknown:
            raise ValueError(f"{self.msginfo}: unknown element properties {sorted(unknown)}")
        values = file_element_properties(rotor, n, self.options["properties"])
        rows = np.arange(n)
        for name, value in values.items():
            units, desc = PROPERTY_UNITS[name]
            self.add_input(f"{name}_values", val=value, units=units, desc=f"{desc} of every element (design value)")
            self.add_output(name, val=value, units=units, desc=f"{desc} of every element")
            self.declare_partials(name, f"{name}_values", rows=rows, cols=rows, val=1.0)

    def compute(self, inputs, outputs):
        for name in self.options["properties"]:
            outputs[name] = inputs[f"{name}_values"]


class ChordScaledSection:
    """Section models that follow the planform's chord: options ``rotor`` and ``num_elements``
    (set by the trimmed rotor group when left None) and the input ``element_chord`` (m, at the
    element midpoints; the rotor file's chord there by default), which the group connects to the
    chord parameterization (evaluated at the elements) or to :class:`ElementChordComp` (the
    chord at the aerodynamic stations, interpolated)."""

    @staticmethod
    def declare_chord_options(options):
        options.declare("rotor", types=RotorSpec, default=None, allow_none=True, recordable=False,
                        desc="rotor (set by the analysis group)")
        options.declare("num_elements", types=int, default=None, allow_none=True, desc="structural elements")

    def add_element_chord(self):
        """Declare ``element_chord``; returns the element midpoints' r/R."""
        rotor, n = self.options["rotor"], self.options["num_elements"]
        if rotor is None or n is None:
            raise ValueError(f"{self.msginfo}: rotor and num_elements are needed; add it to a trimmed rotor "
                             "group (structure=...) or set them")
        x = element_midpoints(rotor, n) / rotor.radius
        self.add_input("element_chord", val=np.asarray(rotor.chord(x), dtype=float) * np.ones(n), units="m",
                       desc="chord at the element midpoints")
        return x


class ElementChordComp(om.ExplicitComponent):
    """The chord at the beam elements' midpoints (``element_chord``) from the chord at the
    aerodynamic stations, piecewise linear between them and extrapolated linearly (exact for a
    linear taper): what a section model sees when the chord is given station by station."""

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor")
        self.options.declare("num_elements", types=int, lower=1, desc="structural elements")
        self.options.declare("chord_stations", types=np.ndarray, desc="r/R of the chord input")

    def setup(self):
        rotor, stations = self.options["rotor"], self.options["chord_stations"]
        self.map = linear_interpolation_matrix(stations, element_midpoints(rotor, self.options["num_elements"])
                                               / rotor.radius)
        self.add_input("chord", val=np.asarray(rotor.chord(stations), dtype=float) * np.ones(len(stations)),
                       units="m", desc="chord at the aerodynamic stations")
        self.add_output("element_chord", val=np.ones(self.map.shape[0]), units="m",
                        desc="chord at the element midpoints")
        rows, cols = np.nonzero(self.map)
        self.declare_partials("element_chord", "chord", rows=rows, cols=cols, val=self.map[rows, cols])

    def compute(self, inputs, outputs):
        outputs["element_chord"] = self.map @ inputs["chord"]


def segment_overlap(rotor, num_elements: int, num_segments: int) -> np.ndarray:
    """Share (elements, segments) of each element's length in each of ``num_segments`` equal
    segments from the structural root to the tip: segment values (a nonstructural mass per
    length) become element values that keep every segment's total."""
    edges_e = np.linspace(rotor.structural_root, rotor.radius, num_elements + 1)
    edges_s = np.linspace(rotor.structural_root, rotor.radius, num_segments + 1)
    low = np.maximum(edges_e[:-1, None], edges_s[None, :-1])
    high = np.minimum(edges_e[1:, None], edges_s[None, 1:])
    return np.clip(high - low, 0.0, None) / np.diff(edges_e)[:, None]


def add_sections(group, rotor, model, num_elements: int, chord_stations, element_chord_given: bool = False,
                 offset=None) -> tuple:
    """The section models of a trimmed rotor in ``group``: ``model`` (a component with the class
    attribute ``ELEMENT_OUTPUTS``, the element properties it outputs; None for none) and a
    :class:`BladePropertiesComp` for the element properties the modes and the loads need that it
    leaves out (all of them without a model). A model with the options ``rotor`` and
    ``num_elements`` left None gets the rotor's; a chord-scaled model gets ``element_chord`` from
    an :class:`ElementChordComp` on the chord at ``chord_stations`` unless
    ``element_chord_given`` (a chord parameterization gives it).

    The offsets and the polar inertia of the section models are about each section's own
    elastic axis (promoted as ``section_cg_offset`` ...); a :class:`SweptSectionComp` refers them
    to the pitch axis through the input ``quarter_chord_offset`` at ``chord_stations`` (default
    ``offset``, the rotor file's; zero for an unswept blade, where the outputs equal the
    inputs). Returns the names the model outputs (with ``structural_area`` when it gives one)."""
    rigid = rotor.blade.rigid
    needed = RIGID_PROPERTIES if rigid else ELEMENT_PROPERTIES
    referred = tuple(name for name in OFFSET_PROPERTIES if name in needed)
    renamed = [(name, f"section_{name}") for name in referred]
    provided = ()
    if model is not None:
        provided = getattr(model, "ELEMENT_OUTPUTS", None)
        if provided is None:
            raise ValueError(f"structure model {type(model).__name__} does not declare ELEMENT_OUTPUTS, the "
                             "element properties it gives")
        claim(model, group, "structure")
        for name, value in (("rotor", rotor), ("num_elements", num_elements)):
            if name in model.options and model.options[name] is None:
                model.options[name] = value
        if isinstance(model, ChordScaledSection) and not element_chord_given:
            group.add_subsystem("element_chord", ElementChordComp(rotor=rotor, num_elements=num_elements,
                                                                  chord_stations=np.asarray(chord_stations, dtype=float)),
                                promotes=["*"])
        group.add_subsystem("model", model, promotes=[pair for pair in renamed if pair[0] in provided] + ["*"])
        if getattr(model, "PROVIDES_AREA", False):
            provided = (*provided, "structural_area")
    rest = tuple(name for name in needed if name not in provided)
    if not rigid and "polar_inertia_per_length" in rest and \
            blade_properties(rotor, np.array([0.5]))["polar_inertia_per_length"] is None:
        raise ValueError(f"rotor '{rotor.name}' gives no polar inertia, which torsion needs")
    if rest:
        group.add_subsystem("file", BladePropertiesComp(rotor=rotor, num_elements=num_elements, properties=rest),
                            promotes=[pair for pair in renamed if pair[0] in rest] + ["*"])
    group.add_subsystem("pitch_axis", SweptSectionComp(
        r_over_R=np.asarray(chord_stations, dtype=float), element_r_over_R=element_midpoints(rotor, num_elements)
        / rotor.radius, properties=referred, offset=None if offset is None else np.asarray(offset, dtype=float)),
        promotes=["*"])
    return provided
