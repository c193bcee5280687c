"""Sectional aerodynamics, camber morphing and attached-flow lag states."""

import numpy as np
import pytest
from scipy.special import hankel2

from mdo_rotor.components.aerodynamics.camber_actuation_comp import CamberActuationComp
from mdo_rotor.components.aerodynamics.sectional_comps import SectionFlowComp, SectionLoadsComp
from mdo_rotor.components.aerodynamics.unsteady import AttachedFlowLagComp
from mdo_rotor.specs import AnalyticAirfoil, HubSpec, RotorSpec, SpanwiseDistribution, load
from mdo_rotor.specs.rotor import AirfoilStation
from mdo_rotor.utils.spectral import azimuths, derivative_matrix
from mdo_rotor.utils.testing import check_partials, run_component

RNG = np.random.default_rng(2)
THIN = AnalyticAirfoil("thin", lift_slope=2 * np.pi, cd0=0.008, compressibility="none")
THIN_ROTOR = RotorSpec("thin", 4, 2.0, 0.44, 109.0, HubSpec("hingeless"), chord=SpanwiseDistribution.constant(0.121, "m"),
                       airfoils=(AirfoilStation(0.0, THIN),))
X = np.array([0.3, 0.6, 0.9])


def grid_inputs(nn, camber=False):
    shape = (nn, X.size)
    inputs = {"u_t": RNG.uniform(80, 200, shape), "u_p": RNG.uniform(-5, 15, shape),
              "theta": RNG.uniform(0.0, 0.2, shape), "theta_dot": RNG.uniform(-2, 2, shape),
              "speed_of_sound": 340.3}
    if camber:
        inputs.update(camber=RNG.uniform(-1e-3, 1e-3, shape), camber_rate=RNG.uniform(-0.3, 0.3, shape))
    return inputs


def test_spectral_derivative_is_exact_for_resolved_harmonics():
    for n in (9, 10):
        psi = azimuths(n)
        D = derivative_matrix(n)
        for k in range(1, (n - 1) // 2 + 1):
            assert D @ np.sin(k * psi + 0.3) == pytest.approx(k * np.cos(k * psi + 0.3), abs=1e-11)


@pytest.mark.parametrize("camber", [False, True])
def test_section_flow_partials(camber):
    check_partials(SectionFlowComp(num_azimuth=4, rotor=load("kumar2010_hart2_rotor"), r_over_R=X, camber=camber),
                   grid_inputs(4, camber), atol=1e-10, rtol=1e-10)


@pytest.mark.parametrize("unsteady, camber", [(False, False), (True, True)])
def test_section_loads_partials(unsteady, camber):
    shape = (4, X.size)
    inputs = {"alpha_qs": RNG.uniform(-0.2, 0.3, shape), "inflow_angle": RNG.uniform(0, 0.1, shape),
              "velocity": RNG.uniform(80, 200, shape), "mach": RNG.uniform(0.2, 0.6, shape),
              "theta_dot": RNG.uniform(-2, 2, shape), "theta_ddot": RNG.uniform(-50, 50, shape),
              "plunge_acceleration": RNG.uniform(-100, 100, shape), "density": 1.1}
    if unsteady:
        inputs.update(lag_state_1=RNG.uniform(-0.01, 0.01, shape), lag_state_2=RNG.uniform(-0.01, 0.01, shape))
    if camber:
        inputs["camber"] = RNG.uniform(-1e-3, 1e-3, shape)
    check_partials(SectionLoadsComp(num_azimuth=4, rotor=load("kumar2010_hart2_rotor"), r_over_R=X,
                                    unsteady=unsteady, camber=camber), inputs, atol=1e-8, rtol=1e-9)


def test_quasi_steady_lift_with_pitch_rate():
    """Thin airfoil: circulatory lift at the three-quarter chord, cl = 2 pi (alpha + c theta_dot/(2U))."""
    inputs = {"u_t": np.full((1, 3), 150.0), "u_p": np.zeros((1, 3)), "theta": np.full((1, 3), 0.05),
              "theta_dot": np.full((1, 3), 3.0), "speed_of_sound": 340.3}
    flow = run_component(SectionFlowComp(num_azimuth=1, rotor=THIN_ROTOR, r_over_R=X), inputs)
    assert flow.get_val("alpha_qs") == pytest.approx(np.full((1, 3), 0.05 + 0.121 * 3.0 / (2 * 150.0)))


def test_camber_increments_follow_thin_airfoil_theory():
    """Parabolic camber z = 4 delta c x (1 - x): alpha_L0 = -2 delta, so cl rises by 4 pi delta and
    the quarter-chord moment changes by -pi delta (Abbott & von Doenhoff, Theory of Wing Sections,
    sections 4.3-4.4). Seed 003's unit actuation, delta = 3.8e-4, adds 0.00478 to cl."""
    shape = (1, 3)
    base = {"u_t": np.full(shape, 150.0), "u_p": np.full(shape, 5.0), "theta": np.full(shape, 0.06),
            "theta_dot": np.zeros(shape), "speed_of_sound": 340.3, "camber_rate": np.zeros(shape)}
    loads = {}
    for delta in (0.0, 3.8e-4):
        flow = run_component(SectionFlowComp(num_azimuth=1, rotor=THIN_ROTOR, r_over_R=X, camber=True),
                             {**base, "camber": np.full(shape, delta)})
        section = run_component(SectionLoadsComp(num_azimuth=1, rotor=THIN_ROTOR, r_over_R=X, camber=True), {
            "alpha_qs": flow.get_val("alpha_qs"), "inflow_angle": flow.get_val("inflow_angle"),
            "velocity": flow.get_val("velocity"), "mach": flow.get_val("mach"), "camber": np.full(shape, delta)})
        loads[delta] = (section.get_val("cl"), section.get_val("cm"))
    assert loads[3.8e-4][0] - loads[0.0][0] == pytest.approx(np.full(shape, 4 * np.pi * 3.8e-4), rel=1e-9)
    assert 4 * np.pi * 3.8e-4 == pytest.approx(0.00478, abs=5e-6)
    assert loads[3.8e-4][1] - loads[0.0][1] == pytest.approx(np.full(shape, -np.pi * 3.8e-4), rel=1e-9)


def test_camber_actuation_law_and_partials():
    """delta = sum A delta_bar cos(N psi + phase) on each segment; rate = Omega d delta/dpsi."""
    x = np.array([0.25, 0.4, 0.6, 0.85, 0.99])
    comp = CamberActuationComp(num_azimuth=12, r_over_R=x, segment_edges=[0.22, 0.415, 0.61, 0.805, 1.0],
                               harmonics=(2, 3))
    amplitude, phase = RNG.uniform(0.5, 2.0, (4, 2)), RNG.uniform(0, 2 * np.pi, (4, 2))
    problem = check_partials(comp, {"amplitude": amplitude, "phase": phase, "rotor_speed": 109.0}, atol=1e-10, rtol=1e-9)
    psi = azimuths(12)
    segment = 0                                              # r/R = 0.4 lies in the first segment
    expected = 3.8e-4 * sum(amplitude[segment, k] * np.cos(n * psi + phase[segment, k]) for k, n in enumerate((2, 3)))
    assert problem.get_val("camber")[:, 1] == pytest.approx(expected, rel=1e-12)
    rate = -3.8e-4 * 109.0 * sum(amplitude[segment, k] * n * np.sin(n * psi + phase[segment, k]) for k, n in enumerate((2, 3)))
    assert problem.get_val("camber_rate")[:, 1] == pytest.approx(rate, rel=1e-12)


def lag_transfer(k, mach=0.0):
    """Effective-angle transfer function of the two-state model at reduced frequency k = w b/U."""
    beta2 = 1 - mach**2
    return 1 - sum(a * 1j * k / (1j * k + b * beta2) for a, b in zip((0.165, 0.335), (0.0455, 0.3)))


def test_attached_flow_states_against_theodorsen():
    """Harmonic pitching alpha_qs = a sin(w t) at reduced frequency k: the lag states give
    alpha_e/alpha_qs = 1 - sum A_i i k/(i k + b_i), R. T. Jones' approximation of Theodorsen's
    C(k) = H1(k)/(H1(k) + i H0(k)) (Hankel functions of the second kind), which it follows within
    0.02 (Leishman 2006, section 8.6)."""
    rotor = RotorSpec("lb", 4, 2.0, 0.44, 100.0, HubSpec("hingeless"), chord=SpanwiseDistribution.constant(0.2, "m"))
    nn, omega = 15, 100.0
    psi = azimuths(nn)
    for harmonic, speed in ((1, 20.0), (3, 40.0), (5, 30.0)):
        k = harmonic * omega * 0.1 / speed
        alpha = np.tile(0.05 * np.sin(harmonic * psi)[:, None], (1, 2))
        problem = run_component(AttachedFlowLagComp(num_azimuth=nn, rotor=rotor, r_over_R=np.array([0.5, 0.8])), {
            "alpha_qs": alpha, "velocity": np.full((nn, 2), speed), "mach": np.zeros((nn, 2)), "rotor_speed": omega})
        problem.model.comp.solve_nonlinear(problem.model.comp._inputs, problem.model.comp._outputs)
        effective = alpha - problem.get_val("lag_state_1") - problem.get_val("lag_state_2")
        # Complex amplitude of the first column's harmonic.
        coefficient = 2.0 / nn * np.sum(effective[:, 0] * np.exp(-1j * harmonic * psi))
        response = coefficient / (-0.05j)               # sin = Im(e^{i x}) -> coefficient of e^{i x} is -i a/2 * 2
        assert response == pytest.approx(lag_transfer(k), abs=1e-9)
        theodorsen = hankel2(1, k) / (hankel2(1, k) + 1j * hankel2(0, k))
        assert abs(lag_transfer(k) - theodorsen) < 0.02


def test_attached_flow_partials_and_steady_limit():
    rotor = load("kumar2010_hart2_rotor")
    nn = 5
    shape = (nn, X.size)
    inputs = {"alpha_qs": RNG.uniform(-0.1, 0.1, shape), "velocity": RNG.uniform(80, 200, shape),
              "mach": RNG.uniform(0.2, 0.6, shape), "rotor_speed": 109.0,
              "lag_state_1": RNG.uniform(-0.01, 0.01, shape), "lag_state_2": RNG.uniform(-0.01, 0.01, shape)}
    check_partials(AttachedFlowLagComp(num_azimuth=nn, rotor=rotor, r_over_R=X), inputs, atol=1e-9, rtol=1e-9)
    steady = run_component(AttachedFlowLagComp(num_azimuth=nn, rotor=rotor, r_over_R=X), {
        "alpha_qs": np.full(shape, 0.1), "velocity": np.full(shape, 150.0), "mach": np.full(shape, 0.4),
        "rotor_speed": 109.0})
    comp = steady.model.comp
    comp.solve_nonlinear(comp._inputs, comp._outputs)
    assert np.allclose(steady.get_val("lag_state_1"), 0.0, atol=1e-14)


def test_unfused_components_reproduce_the_fused_airloads_of_the_response():
    """The periodic response fuses kinematics, sectional flow and sectional loads into one kernel
    (``periodic_response.aero_loads``, much faster: no grid-sized variables between components).
    For a rigid, undeflected blade the unfused path, SectionFlowComp -> SectionLoadsComp with the
    sectional velocities of the response's docstring (``U_T = Omega r + mu Omega R sin psi``,
    ``U_P = lambda Omega R``), the pitch ``theta_0 + theta_tw + theta_1c cos psi + theta_1s sin
    psi`` and its rate, gives the same normal force, in-plane force and moment at every point."""
    import openmdao.api as om

    from mdo_rotor.components.dynamics import periodic_response as pr

    rotor = load("murugan2005_rotor")
    n_az, x = 12, np.linspace(0.3, 0.95, 5)
    psi = azimuths(n_az)
    s = {"rotor_speed": rotor.rotor_speed, "advance_ratio": 0.3, "normal_flow_ratio": 0.02, "inflow_0": 0.03,
         "inflow_sin": 0.004, "inflow_cos": -0.01, "density": 1.2, "speed_of_sound": 338.0,
         "collective": 0.15, "cyclic_cos": 0.02, "cyclic_sin": -0.07}
    grid = pr.grid_points(psi, x * rotor.radius, np.full(x.size, 0.1), rotor.radius, 0.0)
    planform = {name: pr.over_azimuth(value, n_az) for name, value in pr.planform(rotor, x).items()}
    fields = {name: np.zeros(grid.psi.size) for name, _, _ in pr.AERO_FIELDS}
    fused = pr.aero_loads({**fields, **planform}, s, grid, pr.section_data(rotor, x, n_az), second_order=False)

    P, R = np.meshgrid(psi, x * rotor.radius, indexing="ij")
    omega, tip = s["rotor_speed"], s["rotor_speed"] * rotor.radius
    inflow = s["normal_flow_ratio"] + s["inflow_0"] + P * 0 + (R / rotor.radius) * (
        s["inflow_sin"] * np.sin(P) + s["inflow_cos"] * np.cos(P))
    theta = s["collective"] + rotor.twist(R / rotor.radius) + s["cyclic_cos"] * np.cos(P) + s["cyclic_sin"] * np.sin(P)
    theta_dot = omega * (-s["cyclic_cos"] * np.sin(P) + s["cyclic_sin"] * np.cos(P))
    theta_ddot = omega**2 * (-s["cyclic_cos"] * np.cos(P) - s["cyclic_sin"] * np.sin(P))
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("flow", SectionFlowComp(num_azimuth=n_az, rotor=rotor, r_over_R=x), promotes=["*"])
    problem.model.add_subsystem("loads", SectionLoadsComp(num_azimuth=n_az, rotor=rotor, r_over_R=x), promotes=["*"])
    problem.setup()
    for name, value in {"u_t": omega * R + 0.3 * tip * np.sin(P), "u_p": inflow * tip, "theta": theta,
                        "theta_dot": theta_dot, "theta_ddot": theta_ddot, "plunge_acceleration": 0 * P,
                        "speed_of_sound": s["speed_of_sound"], "density": s["density"]}.items():
        problem.set_val(name, value)
    problem.run_model()
    assert problem.get_val("normal_force").ravel() == pytest.approx(fused["f_z"], rel=1e-12)
    assert -problem.get_val("inplane_force").ravel() == pytest.approx(fused["f_y"], rel=1e-12)
    assert problem.get_val("moment").ravel() == pytest.approx(fused["m_x"], rel=1e-12, abs=1e-12)
