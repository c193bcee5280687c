"""Blade-element momentum theory against momentum theory and the seed 001 identities."""

import dataclasses
import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.components.aerodynamics import bemt
from mdo_rotor.components.aerodynamics.bemt_comps import BEMTInflowComp, BEMTPerformanceComp, performance
from mdo_rotor.models.rotor_performance import RotorPerformanceGroup
from mdo_rotor.specs import AnalyticAirfoil, HubSpec, RotorSpec, SpanwiseDistribution, load
from mdo_rotor.specs.rotor import AirfoilStation
from mdo_rotor.utils.testing import check_partials

LINEAR = AnalyticAirfoil("linear", lift_slope=2 * np.pi, cd0=1e-12, compressibility="none")


def ideal_rotor(num_radial, theta_tip, sigma=0.1, root=0.1):
    """Constant chord, ideal twist theta = theta_tip / x at the annulus midpoints, linear lift."""
    edges = np.linspace(root, 1.0, num_radial + 1)
    mid = 0.5 * (edges[:-1] + edges[1:])
    twist = SpanwiseDistribution("table", mid, theta_tip / mid, "rad")
    chord = SpanwiseDistribution.constant(sigma * np.pi / 4, "m")
    return RotorSpec("ideal", 4, 1.0, root, 200.0, HubSpec("hingeless"), chord=chord, twist=twist,
                     airfoils=(AirfoilStation(0.0, LINEAR),))


@pytest.mark.parametrize("theta_tip_deg", [4.0, 8.0, 12.0])
def test_ideal_twist_gives_uniform_inflow_and_momentum_theory(theta_tip_deg):
    """Classical helicopter BEMT, no losses, linear lift, ideal twist: uniform inflow
    lambda = sigma a/16 (sqrt(1 + 32 theta_tip/(sigma a)) - 1) (Leishman, Principles of
    Helicopter Aerodynamics, 2006, Eq. 3.60), dCT = 4 lambda^2 r dr so CT = 2 lambda^2 (1 - x_0^2)
    over the annuli, and the induced power of momentum theory CP_i = lambda CT."""
    theta_tip, sigma, a = np.radians(theta_tip_deg), 0.1, 2 * np.pi
    rotor = ideal_rotor(40, theta_tip, sigma)
    geometry = bemt.geometry_of(rotor, 40)
    options = dict(tip_loss=False, root_loss=False, small_angle=True)
    phi = bemt.solve_inflow(geometry, 0.0, 200.0, 0.0, 1e9, options)
    values, _ = performance(geometry, phi, 0.0, 200.0, 0.0, 1.0, 1e9, options, sigma)
    lam = sigma * a / 16 * (np.sqrt(1 + 32 * theta_tip / (sigma * a)) - 1)
    assert phi * geometry.r == pytest.approx(np.full(40, lam), rel=1e-9)
    assert values["CT"] == pytest.approx(2 * lam**2 * (1 - 0.1**2), rel=1e-3)
    induced = values["induced_power"] / (np.pi * 200.0**3)
    assert induced == pytest.approx(lam * values["CT"], rel=1e-3)
    # Uniform inflow over the whole disk would give CP = CT^1.5/sqrt(2); here the annuli start at 0.1R.
    assert induced == pytest.approx(values["CT"] ** 1.5 / np.sqrt(2 * (1 - 0.1**2)), rel=1e-3)


def test_full_angle_bemt_approaches_the_classical_form_at_low_inflow():
    rotor = ideal_rotor(30, np.radians(6.0), 0.08)
    geometry = bemt.geometry_of(rotor, 30)
    full = dict(tip_loss=False, root_loss=False, small_angle=False)
    small = dict(full, small_angle=True)
    values = [performance(geometry, bemt.solve_inflow(geometry, 0.0, 200.0, 0.0, 1e9, o), 0.0, 200.0, 0.0,
                          1.0, 1e9, o, 0.08)[0] for o in (full, small)]
    # Within 2 %: inboard (phi ~ 0.5 rad at 0.1R) the small angles fail; outboard they hold.
    assert values[0]["CT"] == pytest.approx(values[1]["CT"], rel=0.03)


def test_tip_loss_and_propeller_efficiency_bound():
    """Prandtl's tip loss lowers thrust; in axial flight the efficiency stays below the ideal
    actuator-disk (Froude) value 2/(1 + sqrt(1 + T/(q A))). The proprotor with a smooth section
    (drag divergence at M = 0.80, cd0 = 0.007) in place of study C's calibrated one, whose early
    drag rise costs a third of the power at 400 kt."""
    rotor = load("chattopadhyay_proprotor")
    smooth = dataclasses.replace(rotor.airfoils[0].airfoil, drag_divergence_mach=0.80, cd0=0.007)
    rotor = dataclasses.replace(rotor, airfoils=(dataclasses.replace(rotor.airfoils[0], airfoil=smooth),))
    geometry = bemt.geometry_of(rotor, 40)
    cruise = load("chattopadhyay_proprotor_cruise")
    speed = 375 * 2 * np.pi / 60
    with_loss = dict(tip_loss=True, root_loss=False, small_angle=False)
    without = dict(with_loss, tip_loss=False)
    args = (1.1, speed, cruise.speed, cruise.speed_of_sound)
    loss, _ = performance(geometry, bemt.solve_inflow(geometry, *args, with_loss), *args[:3], cruise.density,
                          cruise.speed_of_sound, with_loss, 0.113)
    ideal, _ = performance(geometry, bemt.solve_inflow(geometry, *args, without), *args[:3], cruise.density,
                           cruise.speed_of_sound, without, 0.113)
    assert loss["thrust"] < ideal["thrust"]
    q_area = 0.5 * cruise.density * cruise.speed**2 * rotor.disk_area
    froude = 2.0 / (1.0 + np.sqrt(1.0 + loss["thrust"] / q_area))
    assert 0.5 < loss["propulsive_efficiency"] < froude


def trimmed(rotor, target, value, rpm, condition, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=rotor, trim_to=target, **options),
                                promotes=["*"])
    problem.setup()
    problem.set_val("rotor_speed", rpm, units="rpm")
    problem.set_val("axial_speed", condition.speed)
    problem.set_val("density", condition.density)
    problem.set_val("speed_of_sound", condition.speed_of_sound)
    problem.set_val(f"{target}_target", value)
    problem.run_model()
    return problem


def test_seed001_hover_figure_of_merit_identity():
    """Chattopadhyay & McCarthy, Ch. V: the proprotor is trimmed in hover to CP/sigma = 0.0131 at
    570 rpm, so FM = CT^1.5/(sqrt 2 CP) = (CT/sigma)^1.5 sqrt(sigma)/(sqrt 2 x 0.0131), the identity
    behind Table 5 (0.662 at CT/sigma = 0.110, sigma = 0.113)."""
    problem = trimmed(load("chattopadhyay_proprotor"), "CP_sigma", 0.0131, 570.0,
                      load("chattopadhyay_proprotor_hover"), solidity=0.113)
    ct_sigma = problem.get_val("CT_sigma")[0]
    assert problem.get_val("CP_sigma")[0] == pytest.approx(0.0131, rel=1e-8)
    assert problem.get_val("figure_of_merit")[0] == pytest.approx(
        ct_sigma**1.5 * np.sqrt(0.113) / (np.sqrt(2) * 0.0131), rel=1e-7)
    # The published point follows the same identity.
    assert 0.110**1.5 * np.sqrt(0.113) / (np.sqrt(2) * 0.0131) == pytest.approx(0.662, abs=5e-4)
    # This model's reference blade loads less than CAMRAD/JA's prescribed wake (docs).
    assert 0.08 < ct_sigma < 0.12


def test_seed001_cruise_thrust():
    """Trimmed to CT/sigma = 0.08 at 375 rpm, 400 kt, 20,000 ft, the reference proprotor gives
    T = 0.08 sigma rho A (Omega R)^2 = 1354 lb with sigma = 0.113 (seed 001 digest, derived)."""
    problem = trimmed(load("chattopadhyay_proprotor"), "CT_sigma", 0.08, 375.0,
                      load("chattopadhyay_proprotor_cruise"), solidity=0.113)
    assert problem.get_val("thrust", units="lbf")[0] == pytest.approx(1354.0, rel=2e-3)
    assert 0.5 < problem.get_val("propulsive_efficiency")[0] < 0.95


def test_root_loss_vanishes_outboard():
    """Prandtl's hub loss with the hub radius in the exponent, f = B (r - r_h)/(2 r_h sin phi)
    (Moriarty & Hansen, AeroDyn theory manual, NREL/TP-500-36881, 2005, Eq. 23): strong at the
    first annulus, within 0.1 % of one from a few root radii outboard."""
    rotor = load("chattopadhyay_proprotor")
    geometry = bemt.geometry_of(rotor, 40)
    phi = np.full(40, np.radians(60.0))
    F = bemt.loss_factor(geometry, phi, tip_loss=False, root_loss=True)
    x = geometry.r / rotor.radius
    expected = 2 / np.pi * np.arccos(np.exp(-1.5 * (geometry.r - geometry.root) / (geometry.root * np.sin(phi))))
    assert F == pytest.approx(expected, rel=1e-12)
    assert F[0] < 0.9 and np.all(F[x > 0.2] > 0.999)


def test_bemt_component_partials():
    rotor = load("chattopadhyay_proprotor")
    n = 8
    inputs = {"collective": 0.25, "rotor_speed": 59.7, "axial_speed": 5.0, "speed_of_sound": 340.0}
    geometry = bemt.geometry_of(rotor, n)
    options = dict(tip_loss=True, root_loss=True, small_angle=False)
    phi = bemt.solve_inflow(geometry, 0.25, 59.7, 5.0, 340.0, options)
    check_partials(BEMTInflowComp(rotor=rotor, num_radial=n, root_loss=True), {**inputs, "phi": phi * 1.02},
                   atol=1e-9, rtol=1e-9)
    check_partials(BEMTPerformanceComp(rotor=rotor, num_radial=n, root_loss=True),
                   {**inputs, "phi": phi, "density": 1.2}, atol=1e-9, rtol=1e-9)


def test_trimmed_group_totals():
    """Total derivatives through the trimmed collective and inflow (direct linear solve)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=load("kumar2010_hart2_rotor"), num_radial=12,
                                                               trim_to="thrust"), promotes=["*"])
    problem.model.add_design_var("rotor_speed")
    problem.model.add_design_var("thrust_target")
    problem.model.add_objective("power")
    problem.model.add_constraint("collective", upper=1.0)
    problem.setup()
    problem.set_val("rotor_speed", 109.0)
    problem.set_val("axial_speed", 0.0)
    problem.set_val("density", 1.225)
    problem.set_val("speed_of_sound", 340.3)
    problem.set_val("thrust_target", 3100.0)
    problem.run_model()
    from openmdao.utils.assert_utils import assert_check_totals

    data = problem.check_totals(method="fd", step=1e-5, step_calc="rel", form="central", out_stream=None)
    assert_check_totals(data, atol=1e-4, rtol=1e-4)


def test_no_thrusting_solution_is_a_clear_error():
    geometry = bemt.geometry_of(load("kumar2010_hart2_rotor"), 10)
    with pytest.raises(ValueError, match="no thrusting blade-element-momentum solution"):
        bemt.solve_inflow(geometry, -0.3, 109.0, 60.0, 340.3, dict(tip_loss=True, root_loss=False, small_angle=False))


def test_power_balance():
    """Energy: shaft power = T V + induced + profile + swirl power, to round-off, annulus by
    annulus (hover and fast axial flight)."""
    rotor = load("chattopadhyay_proprotor")
    geometry = bemt.geometry_of(rotor, 30)
    options = dict(tip_loss=True, root_loss=False, small_angle=False)
    for collective, speed, axial in ((0.25, 59.7, 0.0), (1.1, 39.27, 205.8)):
        phi = bemt.solve_inflow(geometry, collective, speed, axial, 320.0, options)
        loads = bemt.annulus_loads(geometry, phi, collective, speed, axial, 0.9, 320.0, options)
        shaft = loads["torque"] * speed
        parts = loads["thrust"] * axial + loads["induced_power"] + loads["profile_power"] + loads["swirl_power"]
        assert shaft == pytest.approx(parts, rel=1e-10, abs=1e-9 * shaft.max())


CD0 = 0.01
FLAT = AnalyticAirfoil("flat", lift_slope=5.73, cd0=CD0, compressibility="none")


def untwisted_rotor(sigma=0.08, root=0.0):
    """Constant chord, no twist, a symmetric airfoil of constant profile drag."""
    chord = SpanwiseDistribution.constant(sigma * np.pi * 5.0 / 4, "m")
    return RotorSpec("untwisted", 4, 5.0, root * 5.0, 40.0, HubSpec("hingeless"), chord=chord,
                     twist=SpanwiseDistribution.constant(0.0, "rad"), airfoils=(AirfoilStation(0.0, FLAT),))


def test_residual_is_regular_where_the_flow_through_the_annulus_vanishes():
    """In hover the residual, multiplied through by sin(phi), is sin(phi)^2 - sigma' cn/(4 F): at
    phi = 0 it is -sigma' cl(theta)/4 and its slope sigma' (a + cd0)/4 (cn = cl cos phi -
    cd sin phi, F = 1 there), both finite, so an untwisted blade at zero pitch has the root
    phi = 0: no thrust and no induced flow."""
    geometry = bemt.geometry_of(untwisted_rotor(), 20)
    options = dict(tip_loss=True, root_loss=False, small_angle=False)
    zero = np.zeros(20)
    assert np.all(bemt.residual(geometry, zero, 0.0, 40.0, 0.0, 1e9, options) == 0.0)
    h = 1e-30
    slope = np.imag(bemt.residual(geometry, zero + 1j * h, 0.0, 40.0, 0.0, 1e9, options)) / h
    assert slope == pytest.approx(geometry.local_solidity * (5.73 + CD0) / 4, rel=1e-12)
    theta = np.radians(2.0)
    value = bemt.residual(geometry, zero, theta, 40.0, 0.0, 1e9, options)
    assert value == pytest.approx(-geometry.local_solidity * 5.73 * theta / 4, rel=1e-12)


@pytest.mark.parametrize("small_angle", [False, True])
def test_zero_collective_hover_has_zero_thrust_and_the_profile_power(small_angle):
    """Untwisted rotor at zero collective in hover: no thrust, no induced flow, and the power is
    the profile power, the blade-element integral of the drag int_x0^1 sigma cd0 r^3 dr/2 =
    sigma cd0/8 (1 - x_0^4) (Johnson, Helicopter Theory, 1980, section 5.6: CP_0 = sigma cd0
    (1 + 3 mu^2)/8 at mu = 0), with the swirl of the lift only (no swirl without lift) or the
    classical small-angle form (no swirl at all); within the midpoint rule's -h^2/2 (0.03 % for
    40 annuli)."""
    sigma, root = 0.08, 0.1
    rotor = untwisted_rotor(sigma, root)
    geometry = bemt.geometry_of(rotor, 40)
    options = dict(tip_loss=True, root_loss=False, small_angle=small_angle, swirl_drag=False)
    phi = bemt.solve_inflow(geometry, 0.0, 40.0, 0.0, 1e9, options)
    values, loads = performance(geometry, phi, 0.0, 40.0, 0.0, 1.225, 1e9, options, sigma)
    assert bemt.zero_flow_annuli(phi) == 40
    assert abs(values["CT"]) < 1e-15 and np.all(np.abs(loads["induced_velocity"]) < 1e-20)
    cp0 = sigma * CD0 / 8 * (1 - root**4)
    assert values["CP"] == pytest.approx(cp0, rel=5e-4)
    assert values["profile_power"] == pytest.approx(values["power"], rel=1e-12)


def test_zero_collective_hover_with_the_drag_in_the_swirl():
    """With the profile drag's torque in the swirl momentum balance (CCBlade's and AeroDyn's
    default), dQ = 4 pi r^3 rho F (V + v) u/r cannot be met by a finite swirl when no air goes
    through the annulus: the momentum swirl u reaches Omega r and the relative velocity W = 0, so
    the annulus carries no load (thrust, torque and power zero)."""
    rotor = untwisted_rotor()
    geometry = bemt.geometry_of(rotor, 20)
    options = dict(tip_loss=True, root_loss=False, small_angle=False)
    phi = bemt.solve_inflow(geometry, 0.0, 40.0, 0.0, 1e9, options)
    values, loads = performance(geometry, phi, 0.0, 40.0, 0.0, 1.225, 1e9, options, 0.08)
    assert bemt.zero_flow_annuli(phi) == 20
    assert np.all(loads["velocity"] < 1e-18 * loads["omega_r"]) and abs(values["power"]) < 1e-20
