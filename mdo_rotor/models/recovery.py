"""Strain and stress recovery from the beam loads of a trimmed rotor: the section strains at one
node (the thesis' strain constraint, by the recovery theory or its neural-network surrogate) and
the two-cell spar's corner stresses along the blade (seed 001's Eq. 24)."""

from __future__ import annotations

import numpy as np

from ..components.structures.corner_stress_comp import CornerStressComp
from ..components.structures.section_strain_comp import SectionStrainComp
from ..components.structures.two_cell_blade_comp import TwoCellBladeComp
from ..components.structures.two_cell_box_comp import NUM_CORNERS
from ..components.surrogates.strain_ann_comp import StrainANNComp
from ..components.trim.beam_loads_comp import BEAM_LOADS


def add_recovery(group, num_elements: int) -> None:
    """The recovery options of a :class:`TrimmedRotorGroup` ``group``: ``strain_recovery`` at the
    node nearest its station (each azimuth a load case; output ``max_strain`` (azimuths, 7), the
    node's index in ``group.strain_node``) and ``corner_stress`` at the inboard node of every
    element (output ``corner_stress``, (azimuths x elements, 6) Pa: axial force and both bending
    moments with the spar's own stiffnesses and corners, so the centrifugal and the vibratory
    stress of seed 001's Eq. 23 together)."""
    recovery, corners = group.options["strain_recovery"], group.options["corner_stress"]
    if not (recovery or corners):
        return
    if not group.options["beam_loads"]:
        raise ValueError("strain_recovery and corner_stress take the beam loads: set beam_loads=True")
    rotor, n_az, nodes = group.options["rotor"], group.num_azimuth, num_elements + 1
    azimuth = np.arange(n_az)
    if recovery:
        model = recovery.get("model")
        if not isinstance(model, (SectionStrainComp, StrainANNComp)):
            raise ValueError("strain_recovery['model'] must be a SectionStrainComp or a StrainANNComp")
        radii = np.linspace(rotor.structural_root, rotor.radius, nodes) / rotor.radius
        node = int(np.argmin(np.abs(radii - float(recovery.get("r_over_R", radii[0])))))
        group.strain_node = node
        model.options["num_cases"] = n_az
        group.add_subsystem("strain", model, promotes_outputs=["max_strain"])
        for k, name in enumerate(BEAM_LOADS):
            group.connect("beam_loads", f"strain.{name}", src_indices=(azimuth * nodes + node) * 6 + k,
                          flat_src_indices=True)
    if corners:
        model = group.options["structure"]
        if not isinstance(model, TwoCellBladeComp):
            raise ValueError("corner_stress needs the two-cell spar as the structure (TwoCellBladeComp)")
        stations = n_az * num_elements
        group.add_subsystem("stress", CornerStressComp(num_stations=stations, num_corners=NUM_CORNERS,
                                                       E=model.options["material"].E),
                            promotes_outputs=["corner_stress"])
        element = np.tile(np.arange(num_elements), n_az)                          # (azimuth, element)
        node_of = (np.repeat(azimuth, num_elements) * nodes + element) * 6         # inboard node, flat
        for k, name in ((0, "axial_force"), (4, "flap_moment"), (5, "lag_moment")):
            group.connect("beam_loads", f"stress.{name}", src_indices=node_of + k, flat_src_indices=True)
        for name in ("EA", "EI_flap", "EI_lag"):
            group.connect(name, f"stress.{name}", src_indices=element, flat_src_indices=True)
        rows = np.repeat(element[:, None], NUM_CORNERS, axis=1)                    # (stations, corners)
        columns = np.broadcast_to(np.arange(NUM_CORNERS), rows.shape)
        for name in ("corner_y", "corner_z"):
            group.connect(name, f"stress.{name}", src_indices=(rows, columns))

