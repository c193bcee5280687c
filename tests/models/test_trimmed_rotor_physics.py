"""The trimmed-rotor analysis against closed-form rotor theory.

Reference: W. Johnson, Helicopter Theory, Princeton University Press, 1980, sections 5.3-5.5
(articulated rigid blade, no hinge offset, flap frequency 1/rev, uniform inflow, linear lift,
first-harmonic flapping, theta_1s multiplying sin psi). Derivation of the harmonic balance:
docs/validation/response.md.
"""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.utils.classical_rotor import (
    CASES,
    LIFT_SLOPE,
    LOCK,
    OMEGA,
    RADIUS,
    articulated_rigid_rotor,
    classical,
)
from mdo_rotor.utils.classical_rotor import run_fixed_controls as run


@pytest.fixture(scope="module")
def fixed_controls():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=articulated_rigid_rotor(), trim={}, inflow="prescribed",
                                                           tip_loss_factor=1.0,
                                                           num_radial=40, num_azimuth=24, vibratory=False),
                                  promotes=["*"])
    problem.setup()
    return problem


@pytest.mark.parametrize("theta_0, theta_1c, theta_1s, inflow, mu, thrust_tolerance", CASES)
def test_thrust_and_flapping_match_closed_form(fixed_controls, theta_0, theta_1c, theta_1s, inflow, mu,
                                               thrust_tolerance):
    """Thrust within 1 % and flapping within 0.0025 rad (0.14 deg) of the classical values.

    The differences are those of the closed form's approximations: small inflow angles (up to
    0.1 rad at mid-span here), small flapping (the model tilts the lift with the blade to second
    order: the thrust is corrected for the mean cos(beta) of the coning here), first-harmonic flapping only (the model resolves every harmonic
    to 11/rev), no lag motion (the model's lag hinge, at 2.5/rev, couples weakly). At mu = 0.3
    with 5 deg of longitudinal cyclic the retreating blade's reverse-flow circle carries 13 deg
    of pitch: the closed form continues lift formally through it, the section model reverses it,
    and the thrusts differ by 4 %."""
    angles = np.radians([theta_0, theta_1c, theta_1s])
    ct_sigma, flapping = run(fixed_controls, *angles, inflow, mu)
    expected_ct, expected_flapping = classical(*angles, inflow, mu)
    # The shaft thrust is the blade lift times cos(beta); the linear theory takes cos(beta) = 1.
    b0, b1c, b1s = expected_flapping
    coning = 1.0 - 0.5 * (b0**2 + 0.5 * (b1c**2 + b1s**2))
    assert ct_sigma == pytest.approx(expected_ct * coning, rel=thrust_tolerance)
    assert flapping == pytest.approx(expected_flapping, abs=0.0025)


def test_cyclic_feathering_equivalence_in_hover(fixed_controls):
    """In hover a rigid articulated rotor with nu = 1 tilts its disk exactly with the cyclic:
    beta_1c = -theta_1s and beta_1s = theta_1c (Johnson, section 5.4, feathering-flapping
    equivalence), to the 1-2 % of the inflow-angle nonlinearity at lambda = 0.04."""
    _, flapping = run(fixed_controls, np.radians(6.0), np.radians(2.0), np.radians(-3.0), 0.04, 0.0)
    assert flapping[1] == pytest.approx(np.radians(3.0), rel=0.02)
    assert flapping[2] == pytest.approx(np.radians(2.0), rel=0.02)


def test_lag_response_to_coriolis_and_inplane_airloads_in_hover():
    """Rigid flap-lag blade in hover, lag frequency 0.5/rev. Given the flapping, the lag equation
    (lead positive, over I Omega^2) is zeta'' + nu^2 zeta = 2 beta beta' + gamma M_zeta with the
    in-plane airload moment M_zeta = -1/2 int x (U_P U_T theta - U_P^2) dx, U_T = x,
    U_P = lambda + x beta' (Johnson, Helicopter Theory, sections 5.2 and 12.1: the Coriolis
    moment of flapping leads the blade). Its mean and sin psi harmonics:

        nu^2 zeta_0 = -gamma/2 [lambda theta_0/3 + <beta' theta>/4 - lambda^2/2 - (b_1c^2 + b_1s^2)/8]
        (nu^2 - 1) zeta_1s = -2 b_0 b_1c - gamma/2 [lambda theta_1s/3 - b_1c theta_0/4 + 2 lambda b_1c/3]

    A Coriolis term of the wrong sign would flip zeta_1s here."""
    import dataclasses

    rotor = articulated_rigid_rotor()
    inertia = rotor.blade.mass_per_length(0.5) * RADIUS**3 / 3
    nu = 0.5
    rotor = dataclasses.replace(rotor, hub=dataclasses.replace(rotor.hub, lag_spring=nu**2 * inertia * OMEGA**2))
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, trim={}, inflow="prescribed", num_radial=40, tip_loss_factor=1.0,
                                                           num_azimuth=24, vibratory=False), promotes=["*"])
    problem.setup()
    theta_0, theta_1c, theta_1s, inflow = np.radians(6.0), 0.0, np.radians(-3.0), 0.04
    _, (b0, b1c, b1s) = run(problem, theta_0, theta_1c, theta_1s, inflow, 0.0)
    q = problem.get_val("modal_coordinates")
    zeta = q[:, 1] * problem.get_val("mode_shapes")[1, 3]          # lag mode slope at the hinge
    psi = 2 * np.pi * np.arange(24) / 24
    mean_beta_rate_theta = 0.5 * (-b1c * theta_1s + b1s * theta_1c)
    zeta_0 = -LOCK / 2 * (inflow * theta_0 / 3 + mean_beta_rate_theta / 4 - inflow**2 / 2 - (b1c**2 + b1s**2) / 8) / nu**2
    zeta_1s = (-2 * b0 * b1c - LOCK / 2 * (inflow * theta_1s / 3 - b1c * theta_0 / 4 + 2 * inflow * b1c / 3)) / (nu**2 - 1)
    assert zeta.mean() == pytest.approx(zeta_0, rel=0.03)
    assert 2 * np.mean(zeta * np.sin(psi)) == pytest.approx(zeta_1s, rel=0.05)


@pytest.mark.parametrize("tip_loss_factor", [1.0, 0.97])
def test_hover_thrust_with_tip_loss(tip_loss_factor):
    """Hover, uniform inflow, no lift outboard of B R: CT/(sigma a) = theta B^3/6 - lambda B^2/4
    (Johnson, Helicopter Theory, 1980, section 2.6.1)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=articulated_rigid_rotor(), trim={}, inflow="prescribed",
                                                           num_radial=40, tip_loss_factor=tip_loss_factor,
                                                           vibratory=False), promotes=["*"])
    problem.setup()
    theta, inflow, B = np.radians(8.0), 0.05, tip_loss_factor
    ct_sigma, flapping = run(problem, theta, 0.0, 0.0, inflow, 0.0)
    coning = 1.0 - 0.5 * flapping[0] ** 2
    assert ct_sigma == pytest.approx(LIFT_SLOPE * (theta * B**3 / 6 - inflow * B**2 / 4) * coning, rel=0.01)


def test_attached_flow_lag_states_follow_jones_function_in_hover():
    """Hover with cyclic pitch: each station's circulatory angle varies at 1/rev about a steady
    mean, and the lag states answer with R. T. Jones' approximation of Theodorsen's function,
    X_i = A_i i k / (i k + b_i beta^2) alpha_qs at 1/rev, with k = Omega c/(2 U) (Leishman,
    Principles of Helicopter Aerodynamics, 2006, Eq. 8.105); the steady part leaves (almost) no lag."""
    from mdo_rotor.components.aerodynamics.unsteady import A_COEFFICIENTS, B_COEFFICIENTS

    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=articulated_rigid_rotor(), trim={}, inflow="prescribed",
                                                           num_radial=8, num_azimuth=24, vibratory=False,
                                                           tip_loss_factor=1.0, unsteady=True), promotes=["*"])
    problem.setup()
    run(problem, np.radians(6.0), np.radians(1.0), np.radians(-2.0), 0.04, 0.0)
    comp = problem.model.rotor.coupled.response
    coordinates = comp._coordinates(problem.get_val("modal_coordinates"))
    _, point, scalars = comp._point_values(comp._inputs, coordinates, comp._outputs)
    flow = comp._loads({**point, **scalars})
    shape = comp.grid.shape
    alpha, velocity, mach = (flow[name].reshape(shape) for name in ("alpha_qs", "velocity", "mach"))
    psi = 2 * np.pi * np.arange(24) / 24
    first = lambda x: 2 * np.mean(x * np.exp(-1j * psi)[:, None], axis=0)            # 1/rev complex amplitude
    chord = comp.chord_grid(comp._inputs)[0]
    k = OMEGA * chord / (2 * velocity.mean(axis=0))
    for i, (a, b) in enumerate(zip(A_COEFFICIENTS, B_COEFFICIENTS)):
        states = problem.get_val(f"lag_state_{i + 1}")
        beta2 = 1 - mach.mean(axis=0) ** 2
        expected = a * 1j * k / (1j * k + b * beta2) * first(alpha)
        assert first(states) == pytest.approx(expected, rel=0.01)
        # the steady angle leaves only the second-order lag of the 1/rev velocity variation
        assert np.abs(states.mean(axis=0)).max() < 0.02 * np.abs(first(states)).max()
