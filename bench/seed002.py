"""Seed 002's rotor as the benchmarks build it: Murugan & Ganguli (2005), Table 1, uniform blade
of the four nondimensional properties (UniformBladeComp as the section model), 4 flap + 4 lag + 2
torsion modes, 24 azimuths, 10 beam elements and 10 annuli, Drees inflow, at mu = 0.3 and
CT/sigma = 0.07 with the shaft 4 deg forward (wind-tunnel trim to zero first-harmonic flapping)."""

from __future__ import annotations

import numpy as np

from mdo_rotor.api import TrimmedRotorGroup, UniformBladeComp, load

DESIGN = ("EI_flap_nd", "EI_lag_nd", "GJ_nd", "mass_nd")
TABLE_1 = {"EI_flap_nd": 0.0108, "EI_lag_nd": 0.0268, "GJ_nd": 0.00615, "mass_nd": 1.0}
REFERENCE_MASS = load("murugan2005_rotor").reference_scales()["mass_per_length"]   # kg/m, m0 of Table 1
GYRATION_RADIUS = 0.0283       # k_m/R of the rotor file


def add_rotor(model, **options):
    """Add the trimmed rotor (``options`` to TrimmedRotorGroup) to ``model``; returns the rotor spec."""
    rotor = load("murugan2005_rotor")
    blade = UniformBladeComp(num_elements=10, reference_mass=REFERENCE_MASS, radius=rotor.radius,
                             rotor_speed=rotor.rotor_speed, gyration_radius=GYRATION_RADIUS)
    model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=24, num_elements=10, num_radial=10,
                                                   mode_counts={"flap": 4, "lag": 4, "torsion": 2}, inflow="linear",
                                                   structure=blade, **options), promotes=["*"])
    return rotor


def set_condition(problem, rotor) -> None:
    """Table 1's blade properties and the flight condition, on a set-up problem."""
    for name, value in TABLE_1.items():
        problem.set_val(name, value)
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
