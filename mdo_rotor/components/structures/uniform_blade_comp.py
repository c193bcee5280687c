"""A uniform blade from nondimensional stiffness and mass: seed 002's design variables."""

from __future__ import annotations

import numpy as np
import openmdao.api as om


class UniformBladeComp(om.ExplicitComponent):
    """Element properties of a uniform blade from the nondimensional design variables of
    Murugan & Ganguli (2005, Table 1):

        EI_flap = EI_flap_nd m0 Omega^2 R^4,  EI_lag = EI_lag_nd m0 Omega^2 R^4,
        GJ = GJ_nd m0 Omega^2 R^4,            mass_per_length = mass_nd m0,

    and the polar inertia ``mass_per_length (k_m R)^2`` of a fixed radius of gyration ``k_m/R``
    (the Lock number changes with the mass). ``m0`` (kg/m), ``radius`` (m) and ``rotor_speed``
    (rad/s) are the reference values of the nondimensionalization, fixed options. Analytic
    partials.
    """

    ELEMENT_OUTPUTS = ("EI_flap", "EI_lag", "GJ", "mass_per_length", "polar_inertia_per_length")

    def initialize(self):
        self.options.declare("num_elements", types=int, lower=1, desc="structural elements")
        self.options.declare("reference_mass", types=float, desc="m0 (kg/m)")
        self.options.declare("radius", types=float, desc="R (m)")
        self.options.declare("rotor_speed", types=float, desc="Omega (rad/s) of the nondimensionalization")
        self.options.declare("gyration_radius", types=float, default=0.0, desc="k_m/R")

    def setup(self):
        n = self.options["num_elements"]
        m0, R, omega = self.options["reference_mass"], self.options["radius"], self.options["rotor_speed"]
        self.stiffness_scale = m0 * omega**2 * R**4
        self.mass_scale = m0
        self.inertia_scale = m0 * (self.options["gyration_radius"] * R) ** 2
        for name, desc in (("EI_flap_nd", "flap stiffness over m0 Omega^2 R^4"), ("EI_lag_nd", "lag stiffness, same"),
                           ("GJ_nd", "torsional stiffness, same"), ("mass_nd", "mass per length over m0")):
            self.add_input(name, val=1.0, desc=desc)
        for name, units in (("EI_flap", "N*m**2"), ("EI_lag", "N*m**2"), ("GJ", "N*m**2"),
                            ("mass_per_length", "kg/m"), ("polar_inertia_per_length", "kg*m**2/m")):
            self.add_output(name, val=np.ones(n), units=units, desc=f"{name} of every element")
        rows, cols = np.arange(n), np.zeros(n, dtype=int)
        for out, inp, scale in (("EI_flap", "EI_flap_nd", self.stiffness_scale), ("EI_lag", "EI_lag_nd", self.stiffness_scale),
                                ("GJ", "GJ_nd", self.stiffness_scale), ("mass_per_length", "mass_nd", self.mass_scale),
                                ("polar_inertia_per_length", "mass_nd", self.inertia_scale)):
            self.declare_partials(out, inp, rows=rows, cols=cols, val=np.full(n, scale))

    def compute(self, inputs, outputs):
        ones = np.ones(self.options["num_elements"])
        outputs["EI_flap"] = inputs["EI_flap_nd"][0] * self.stiffness_scale * ones
        outputs["EI_lag"] = inputs["EI_lag_nd"][0] * self.stiffness_scale * ones
        outputs["GJ"] = inputs["GJ_nd"][0] * self.stiffness_scale * ones
        outputs["mass_per_length"] = inputs["mass_nd"][0] * self.mass_scale * ones
        outputs["polar_inertia_per_length"] = inputs["mass_nd"][0] * self.inertia_scale * ones
