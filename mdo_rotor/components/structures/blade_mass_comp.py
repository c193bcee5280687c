"""Mass properties of the blade from its element masses: weight, the rotor's polar (autorotational)
inertia and the centrifugal force and stress along the span."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ...specs import RotorSpec


class BladeMassComp(om.ExplicitComponent):
    """Mass properties of a blade of ``num_elements`` equal elements from the structural root
    ``e`` to the tip ``R``, element masses per length ``m_j`` constant over each element
    ``[r_j, r_j+1]``:

    - ``blade_mass`` (kg): ``sum_j m_j (r_j+1 - r_j)``;
    - ``rotor_polar_inertia`` (kg m^2): all blades about the shaft,
      ``N_b sum_j m_j (r_j+1^3 - r_j^3)/3``;
    - ``blade_inertia_about_root`` (kg m^2): one blade about its structural root,
      ``sum_j m_j ((r_j+1 - e)^3 - (r_j - e)^3)/3``, seed 001's autorotational inertia (Eq. 15,
      ``sum_i W_i y_i^2`` with ``y_i`` from the blade root; in lb ft^2 with the weight in lb);
    - ``centrifugal_force`` (N, per element at its inboard node):
      ``Omega^2 sum_{k>=j} m_k (r_k+1^2 - r_k^2)/2``, and ``root_centrifugal_force``;
    - with ``stress``, from the input ``structural_area`` (m^2): ``centrifugal_stress`` (Pa, the
      force over each element's area, Eq. 16 of seed 001 with the sum outboard of the station)
      and ``root_centrifugal_stress``.

    The precone's cosine is neglected (the blade lies in the plane of rotation). Exact for the
    element-wise constant mass; analytic partials.
    """

    def initialize(self):
        self.options.declare("rotor", types=RotorSpec, recordable=False, desc="rotor: radius, root, blades")
        self.options.declare("num_elements", types=int, lower=1, desc="structural elements")
        self.options.declare("stress", types=bool, default=False, desc="centrifugal stress from structural_area")

    def setup(self):
        rotor, n = self.options["rotor"], self.options["num_elements"]
        nodes = np.linspace(rotor.structural_root, rotor.radius, n + 1)
        self.length = np.diff(nodes)
        self.second = rotor.num_blades * np.diff(nodes**3) / 3.0
        self.second_about_root = np.diff((nodes - rotor.structural_root) ** 3) / 3.0
        self.first = np.diff(nodes**2) / 2.0
        self.outboard = np.triu(np.ones((n, n)))                  # element j's force: elements k >= j
        self.add_input("mass_per_length", val=np.ones(n), units="kg/m", desc="element mass per length")
        self.add_input("rotor_speed", val=rotor.rotor_speed, units="rad/s", desc="rotor speed")
        self.add_output("blade_mass", val=1.0, units="kg", desc="mass of one blade")
        self.add_output("rotor_polar_inertia", val=1.0, units="kg*m**2",
                        desc="polar moment of inertia of all blades about the shaft")
        self.add_output("blade_inertia_about_root", val=1.0, units="kg*m**2",
                        desc="moment of inertia of one blade about its structural root")
        self.add_output("centrifugal_force", val=np.ones(n), units="N", desc="centrifugal force at each element's root")
        self.add_output("root_centrifugal_force", val=1.0, units="N", desc="centrifugal force at the blade root")
        self.declare_partials("blade_mass", "mass_per_length", val=self.length[None, :])
        self.declare_partials("rotor_polar_inertia", "mass_per_length", val=self.second[None, :])
        self.declare_partials("blade_inertia_about_root", "mass_per_length", val=self.second_about_root[None, :])
        self.declare_partials(["centrifugal_force", "root_centrifugal_force"], ["mass_per_length", "rotor_speed"])
        if self.options["stress"]:
            self.add_input("structural_area", val=np.ones(n), units="m**2", desc="structural area of each element")
            self.add_output("centrifugal_stress", val=np.ones(n), units="Pa", desc="centrifugal stress of each element")
            self.add_output("root_centrifugal_stress", val=1.0, units="Pa", desc="centrifugal stress at the root")
            self.declare_partials(["centrifugal_stress", "root_centrifugal_stress"],
                                  ["mass_per_length", "rotor_speed", "structural_area"])

    def compute(self, inputs, outputs):
        m, omega = inputs["mass_per_length"], inputs["rotor_speed"][0]
        outputs["blade_mass"] = m @ self.length
        outputs["rotor_polar_inertia"] = m @ self.second
        outputs["blade_inertia_about_root"] = m @ self.second_about_root
        force = omega**2 * self.outboard @ (m * self.first)
        outputs["centrifugal_force"] = force
        outputs["root_centrifugal_force"] = force[0]
        if self.options["stress"]:
            stress = force / inputs["structural_area"]
            outputs["centrifugal_stress"] = stress
            outputs["root_centrifugal_stress"] = stress[0]

    def compute_partials(self, inputs, partials):
        m, omega = inputs["mass_per_length"], inputs["rotor_speed"][0]
        d_force_d_m = omega**2 * self.outboard * self.first[None, :]
        force = omega**2 * self.outboard @ (m * self.first)
        d_force_d_omega = 2.0 * force / omega
        partials["centrifugal_force", "mass_per_length"] = d_force_d_m
        partials["centrifugal_force", "rotor_speed"] = d_force_d_omega[:, None]
        partials["root_centrifugal_force", "mass_per_length"] = d_force_d_m[0]
        partials["root_centrifugal_force", "rotor_speed"] = d_force_d_omega[0]
        if self.options["stress"]:
            area = inputs["structural_area"]
            partials["centrifugal_stress", "mass_per_length"] = d_force_d_m / area[:, None]
            partials["centrifugal_stress", "rotor_speed"] = (d_force_d_omega / area)[:, None]
            partials["centrifugal_stress", "structural_area"] = np.diag(-force / area**2)
            partials["root_centrifugal_stress", "mass_per_length"] = d_force_d_m[0] / area[0]
            partials["root_centrifugal_stress", "rotor_speed"] = d_force_d_omega[0] / area[0]
            row = np.zeros(area.size)
            row[0] = -force[0] / area[0] ** 2
            partials["root_centrifugal_stress", "structural_area"] = row
