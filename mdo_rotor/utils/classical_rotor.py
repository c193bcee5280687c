"""Johnson's articulated rigid rotor (Helicopter Theory, Princeton University Press, 1980,
sections 5.3-5.5: no hinge offset, flap frequency 1/rev, uniform inflow, linear lift, first-harmonic
flapping, theta_1s multiplying sin psi) and its closed-form thrust and flapping: a reference case
of the trimmed-rotor analysis, shared by its tests and by tools/response_validation.py (which
prints the table of docs/validation/response.md)."""

from __future__ import annotations

import numpy as np

from ..specs import AnalyticAirfoil, BladeProperties, HubSpec, RotorSpec, SpanwiseDistribution
from ..specs.rotor import AirfoilStation

LIFT_SLOPE, LOCK, SIGMA, RADIUS, OMEGA, RHO = 5.7, 8.0, 0.08, 5.0, 40.0, 1.225
# Many narrow blades: the classical theory is the narrow-strip limit without the pitch-rate and
# apparent-mass terms of the sectional model, which scale with chord over radius (c/R = 0.01 here).
BLADES = 24
LAG_FREQUENCY = 2.5
# Linear lift, no drag; the stall angle only places the 360-degree blend far from the angles met.
LINEAR = AnalyticAirfoil("linear", lift_slope=LIFT_SLOPE, cd0=1e-12, stall_angle=np.radians(40.0),
                         compressibility="none")


def classical(theta_0, theta_1c, theta_1s, inflow, mu):
    """CT/sigma and (beta_0, beta_1c, beta_1s) of Johnson's closed-form solution."""
    a, gamma = LIFT_SLOPE, LOCK
    ct_sigma = a / 2 * (theta_0 * (1 / 3 + mu**2 / 2) + mu * theta_1s / 2 - inflow / 2)
    beta_0 = gamma * (theta_0 * (1 + mu**2) / 8 + mu * theta_1s / 6 - inflow / 6)
    beta_1c = -(8 / 3 * mu * theta_0 + (1 + 1.5 * mu**2) * theta_1s - 2 * mu * inflow) / (1 - mu**2 / 2)
    beta_1s = theta_1c - 4 / 3 * mu * beta_0 / (1 + mu**2 / 2)
    return ct_sigma, np.array([beta_0, beta_1c, beta_1s])


def articulated_rigid_rotor():
    """Rigid blades hinged at the centre, constant chord, no twist, linear lift, Lock 8.
    The lag motion does not enter the classical flapping and thrust (no drag, no Coriolis coupling
    in the first-harmonic theory)."""
    chord = SIGMA * np.pi * RADIUS / BLADES
    mass = RHO * LIFT_SLOPE * chord * RADIUS**4 / LOCK / (RADIUS**3 / 3)      # gamma = rho a c R^4 / I
    blade = BladeProperties("uniform", mass_per_length=SpanwiseDistribution.constant(mass, "kg/m"), rigid=True)
    # A lag spring for a lag frequency of 2.5/rev, clear of the 1/rev to 3/rev forcing: without
    # offset or spring the lag hinge has no stiffness and no steady periodic response.
    hub = HubSpec("articulated", lag_spring=LAG_FREQUENCY**2 * mass * RADIUS**3 / 3 * OMEGA**2)
    return RotorSpec("classical", BLADES, RADIUS, 0.0, OMEGA, hub,
                     chord=SpanwiseDistribution.constant(chord, "m"), twist=SpanwiseDistribution.constant(0.0, "rad"),
                     airfoils=(AirfoilStation(0.0, LINEAR),), blade=blade)



def run_fixed_controls(problem, theta_0, theta_1c, theta_1s, inflow, mu):
    """Run a fixed-control, prescribed-inflow trimmed rotor of :func:`articulated_rigid_rotor`:
    (CT/sigma, flapping (3,) rad)."""
    problem.set_val("collective", theta_0)
    problem.set_val("cyclic_cos", theta_1c)
    problem.set_val("cyclic_sin", theta_1s)
    problem.set_val("inflow_0", inflow)
    problem.set_val("flight_speed", mu * OMEGA * RADIUS)
    problem.set_val("density", RHO)
    problem.set_val("speed_of_sound", 1e6)
    problem.run_model()
    ct_sigma = problem.get_val("thrust")[0] / (RHO * np.pi * RADIUS**2 * (OMEGA * RADIUS) ** 2 * SIGMA)
    return ct_sigma, problem.get_val("flapping")


CASES = [  # theta_0, theta_1c, theta_1s (deg), inflow, advance ratio, thrust tolerance
    (6.0, 0.0, 0.0, 0.04, 0.0, 0.01), (10.0, 0.0, 0.0, 0.06, 0.0, 0.01),
    (6.0, 0.0, 0.0, 0.02, 0.1, 0.01), (6.0, 1.0, -2.0, 0.02, 0.1, 0.01),
    (8.0, 0.0, 0.0, 0.01, 0.2, 0.01), (8.0, 2.0, -4.0, 0.01, 0.2, 0.01),
    (6.0, 0.0, 0.0, 0.0, 0.3, 0.01), (8.0, 1.5, -5.0, 0.02, 0.3, 0.05),
]
