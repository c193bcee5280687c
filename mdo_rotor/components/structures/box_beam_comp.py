"""Single-cell thin-walled box beam as an OpenMDAO component, vectorized over stations."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import IsotropicMaterial, OrthotropicMaterial
from ...utils import stationwise
from . import laminate, sections

# Outputs common to the box-beam components: name -> (units, description).
SECTION_OUTPUTS = {
    "EA": ("N", "axial stiffness"),
    "EI_flap": ("N*m**2", "flapwise bending stiffness about the tension centre"),
    "EI_lag": ("N*m**2", "lagwise bending stiffness about the tension centre"),
    "EI_flap_lag": ("N*m**2", "flap-lag product stiffness"),
    "GJ": ("N*m**2", "torsional stiffness"),
    "extension_twist": ("N*m", "extension-twist coupling stiffness"),
    "flap_twist": ("N*m**2", "flap bending-twist coupling stiffness"),
    "lag_twist": ("N*m**2", "lag bending-twist coupling stiffness"),
    "mass_per_length": ("kg/m", "mass per unit span, walls plus non-structural mass"),
    "shear_center_y": ("m", "chordwise shear-centre position from the box centre, positive forward"),
    "shear_center_z": ("m", "flapwise shear-centre position from the box centre, positive up"),
    "tension_center_offset": ("m", "tension centre forward of the shear centre"),
    "cg_offset": ("m", "centre of gravity forward of the shear centre"),
    "polar_inertia_per_length": ("kg*m**2/m", "polar mass moment of inertia about the shear centre"),
}
MASS_OUTPUTS = ("mass_per_length", "cg_offset", "polar_inertia_per_length")


def output_values(props: dict) -> dict:
    """Component outputs from :func:`sections.section_properties` results."""
    values = {key: props[key] for key in SECTION_OUTPUTS if key in props}
    values["tension_center_offset"] = props["tension_center_y"] - props["shear_center_y"]
    values["cg_offset"] = props["cg_y"] - props["shear_center_y"]
    return values


class BoxBeamComp(om.ExplicitComponent):
    """Stiffness, couplings, mass and centres of thin-walled rectangular box beams.

    Closed-section membrane theory (Berdichevsky, Armanios & Badir 1992; see
    ``thin_walled``) with walls from classical lamination theory. An orthotropic ply
    ``material`` makes the walls laminates with inputs ``ply_thickness`` and ``ply_angles``
    (one layup per wall, ``num_plies`` plies, angles in each wall's contour frame, outer to inner);
    an isotropic ``material`` takes ``wall_thickness`` per wall. Walls are ordered
    ``top, right, bottom, left`` (``left`` is the forward web). Partials by station-wise complex step.

    With one station per beam element it is a section model of a trimmed rotor
    (``TrimmedRotorGroup(structure=...)``): its outputs named in ``ELEMENT_OUTPUTS`` feed the modes
    and the loads (offsets forward of the shear centre, the elastic axis).
    """

    ELEMENT_OUTPUTS = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length", "cg_offset",
                       "tension_center_offset")

    def initialize(self):
        self.options.declare("num_stations", types=int, default=1, lower=1, desc="spanwise stations")
        self.options.declare("material", types=(IsotropicMaterial, OrthotropicMaterial), recordable=False,
                             desc="wall material: isotropic sheet or orthotropic ply")
        self.options.declare("num_plies", types=int, default=26, lower=1, desc="plies per wall (laminates)")

    @property
    def laminated(self) -> bool:
        return isinstance(self.options["material"], OrthotropicMaterial)

    @property
    def num_plies(self) -> int:
        return self.options["num_plies"]

    def setup(self):
        n = self.options["num_stations"]
        self.add_input("width", val=np.full(n, 0.1), units="m", desc="outer chordwise width")
        self.add_input("height", val=np.full(n, 0.05), units="m", desc="outer flapwise height")
        self.add_input("nonstructural_mass", val=np.zeros(n), units="kg/m",
                       desc="non-structural mass per length at the box centre")
        if self.laminated:
            self.add_input("ply_thickness", val=np.full(n, 1.27e-4), units="m", desc="ply thickness")
            self.add_input("ply_angles", val=np.zeros((n, 4, self.num_plies)), units="rad",
                           desc="ply angles per station, wall (top, right, bottom, left) and ply")
        else:
            self.add_input("wall_thickness", val=np.full((n, 4), 2e-3), units="m",
                           desc="wall thickness per station and wall (top, right, bottom, left)")
        for name, (units, desc) in SECTION_OUTPUTS.items():
            self.add_output(name, val=np.zeros(n), units=units, desc=desc)

    def setup_partials(self):
        n = self.options["num_stations"]
        sizes = self._input_sizes()
        for of in SECTION_OUTPUTS:
            wrt = {name: size for name, size in sizes.items() if self._depends(of, name)}
            stationwise.declare_block_partials(self, {of: 1}, wrt, n)

    @staticmethod
    def _depends(of: str, wrt: str) -> bool:
        """Stiffness ignores the non-structural mass; mass per length ignores ply angles."""
        if wrt == "nonstructural_mass":
            return of in MASS_OUTPUTS
        return not (of == "mass_per_length" and wrt == "ply_angles")

    def _input_sizes(self) -> dict:
        sizes = {"width": 1, "height": 1, "nonstructural_mass": 1}
        if self.laminated:
            sizes.update(ply_thickness=1, ply_angles=4 * self.num_plies)
        else:
            sizes.update(wall_thickness=4)
        return sizes

    def evaluate(self, values: dict) -> dict:
        """The kernel on a dict of input arrays (complex-step safe)."""
        material = self.options["material"]
        if self.laminated:
            q = laminate.ply_stiffness(material.E1, material.E2, material.G12, material.nu12)
            A = sections.laminate_wall_A(q, values["ply_angles"], values["ply_thickness"])
            thickness = np.repeat((values["ply_thickness"] * self.num_plies)[:, None], 4, axis=1)
        else:
            thickness = values["wall_thickness"]
            A = sections.isotropic_wall_A(np.full(thickness.shape, material.E),
                                          np.full(thickness.shape, material.nu), thickness)
        density = np.full(thickness.shape, material.density)
        props = sections.box_beam_properties(values["width"], values["height"], thickness, A, density,
                                             values["nonstructural_mass"])
        return output_values(props)

    def compute(self, inputs, outputs):
        results = self.evaluate({name: inputs[name] for name in self._input_sizes()})
        for name, value in results.items():
            outputs[name] = value

    def compute_partials(self, inputs, partials):
        blocks = stationwise.complex_step_blocks(
            self.evaluate, {name: inputs[name] for name in self._input_sizes()},
            list(SECTION_OUTPUTS), self.options["num_stations"])
        for (of, wrt), value in blocks.items():
            if self._depends(of, wrt):
                partials[of, wrt] = value
