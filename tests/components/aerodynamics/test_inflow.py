"""Inflow models against momentum theory and the classical wake-skew results."""

import numpy as np
import pytest

from mdo_rotor.components.aerodynamics import inflow
from mdo_rotor.components.aerodynamics.inflow_comps import InflowStatesComp
from mdo_rotor.utils.testing import run_component


def solved(model, inputs, **options):
    """The inflow states of ``InflowStatesComp`` solved by Newton at the given loading."""
    import openmdao.api as om

    problem = run_component(InflowStatesComp(model=model, **options), inputs)
    problem.model.nonlinear_solver = om.NewtonSolver(solve_subsystems=False, atol=1e-14, rtol=1e-14, iprint=-1,
                                                     maxiter=50)
    problem.model.linear_solver = om.DirectSolver()
    problem.setup()
    for name, value in inputs.items():
        problem.set_val(name, value)
    problem.run_model()
    return [problem.get_val(name)[0] for name in ("inflow_0", "inflow_sin", "inflow_cos")]


def test_uniform_inflow_hover_and_high_speed():
    """Glauert: hover lambda = sqrt(CT/2); at high advance ratio lambda_i -> CT/(2 mu)
    (Johnson, Rotorcraft Aeromechanics, section 4.1); no gradients."""
    hover = solved("uniform", {"CT": 0.008, "advance_ratio": 0.0, "normal_flow_ratio": 0.0})
    assert hover == pytest.approx([np.sqrt(0.004), 0.0, 0.0], rel=1e-10, abs=1e-14)
    induced, _, _ = solved("uniform", {"CT": 0.008, "advance_ratio": 0.4, "normal_flow_ratio": 0.4 * np.tan(0.05)},
                           induced_factor=1.15)
    lam = induced + 0.4 * np.tan(0.05)
    assert induced == pytest.approx(1.15 * 0.008 / (2 * np.sqrt(0.4**2 + lam**2)), rel=1e-10)
    assert induced == pytest.approx(1.15 * 0.008 / 0.8, rel=0.02)


def test_pitt_peters_reduces_to_glauert_and_coleman():
    """Steady Pitt-Peters with thrust only: lambda_0 = CT/(2 V_T), the Glauert inflow, and the
    longitudinal gradient lambda_c = (15 pi/32) tan(chi/2) lambda_0, Coleman-Feingold-Stempin's
    value (Peters & HaQuang, JAHS 33(4), 1988)."""
    lam0, lam_s, lam_c = solved("pitt_peters", {"CT": 0.006, "C_roll": 0.0, "C_pitch": 0.0, "advance_ratio": 0.2,
                                                "normal_flow_ratio": 0.2 * np.tan(0.03)})
    total = lam0 + 0.2 * np.tan(0.03)
    chi = np.arctan2(0.2, total)
    assert lam0 == pytest.approx(0.006 / (2 * np.hypot(0.2, total)), rel=1e-10)
    assert lam_c == pytest.approx(15 * np.pi / 32 * np.tan(chi / 2) * lam0, rel=1e-10)
    assert abs(lam_s) < 1e-14


def test_pitt_peters_hover_moment_gains():
    """In hover (chi = 0) the moment gains are 2/V: lambda_s = 2 C_roll / V, lambda_c = 2 C_pitch / V."""
    gain = inflow.pitt_peters_gain(0.0, 0.05, 0.05)
    assert gain[1, 1] == pytest.approx(2.0 / 0.1) and gain[2, 2] == pytest.approx(2.0 / 0.1)
    assert gain[0, 0] == pytest.approx(0.5 / 0.05)


def test_drees_linear_inflow():
    """Drees: k_x = 4/3 (1 - cos chi - 1.8 mu^2)/sin chi, k_y = -2 mu (Johnson, Rotorcraft
    Aeromechanics, Table 11.1), the gradients of the linear model's states; the hover limit has
    no gradient."""
    mu, lam = 0.3, 0.04
    chi = np.arctan2(mu, lam)
    k_x, k_y = inflow.drees_coefficients(mu, lam)
    assert k_x == pytest.approx(4 / 3 * (1 - np.cos(chi) - 1.8 * mu**2) / np.sin(chi), rel=1e-12)
    assert k_y == -0.6
    assert inflow.drees_coefficients(0.0, 0.05) == (pytest.approx(0.0), 0.0)
    lam0, lam_s, lam_c = solved("linear", {"CT": 0.006, "advance_ratio": mu, "normal_flow_ratio": mu * np.tan(0.02)})
    k_x, k_y = inflow.drees_coefficients(mu, lam0 + mu * np.tan(0.02))
    assert lam_c == pytest.approx(k_x * lam0, rel=1e-12) and lam_s == pytest.approx(k_y * lam0, rel=1e-12)


@pytest.mark.parametrize("ct", [0.008, 0.0, -0.008])
def test_momentum_residual_in_hover_is_sign_correct_and_regular_at_zero_thrust(ct):
    """Momentum theory in hover, T = 2 rho A v |v| (Johnson, Rotorcraft Aeromechanics, 2013,
    section 4.1; for a negative thrust the induced flow reverses, section 4.1.3's windmill
    branch): lambda_i = sign(CT) sqrt(|CT|/2). In the form 2 lambda_i sqrt(mu^2 + lambda^2) - CT
    the slopes stay finite at zero thrust: dR/dCT = -1 and dR/dlambda_i = 4 |lambda_i|, where
    Glauert's divided form has d(lambda_i)/dCT = 1/(2 |lambda_i|), unbounded."""
    lam = np.sign(ct) * np.sqrt(abs(ct) / 2.0)
    assert inflow.momentum_residual(lam, lam, 0.0, ct) == pytest.approx(0.0, abs=1e-16)
    h = 1e-30
    d_lambda = np.imag(inflow.momentum_residual(lam + 1j * h, lam + 1j * h, 0.0, ct)) / h
    d_ct = np.imag(inflow.momentum_residual(lam, lam, 0.0, ct + 1j * h)) / h
    assert d_lambda == pytest.approx(4.0 * abs(lam), abs=1e-14)
    assert d_ct == pytest.approx(-1.0)


def test_momentum_residual_has_glauerts_root_in_forward_flight():
    """Away from zero mass flow the regular form has the root of Glauert's
    lambda_i = CT/(2 sqrt(mu^2 + lambda^2)) (Johnson, section 5.1), here solved by bisection."""
    from scipy.optimize import brentq

    mu, normal, ct = 0.3, -0.02, 0.007
    induced = brentq(lambda v: v - ct / (2 * np.hypot(mu, normal + v)), 1e-6, 1.0, xtol=1e-15)
    assert inflow.momentum_residual(induced, normal + induced, mu, ct) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("mu", [0.0, 0.2])
def test_wake_skew_of_a_negative_thrust_is_its_mirror_image(mu):
    """A rotor with negative thrust is the mirror image in the disk plane of one with positive
    thrust: its wake goes up, skewed by atan(mu/|lambda|); in hover there is no skew (and Drees'
    k_x = 4/3 (1 - cos chi - 1.8 mu^2)/sin chi, Johnson, Table 11.1, is that of the mirror rotor)
    instead of chi = 180 deg, where k_x has a pole."""
    lam = -0.03
    assert inflow.wake_skew(mu, lam, mean_induced=lam) == pytest.approx(np.arctan2(mu, -lam), abs=1e-15)
    assert inflow.drees_coefficients(mu, lam, lam) == pytest.approx(inflow.drees_coefficients(mu, -lam, -lam))
    if mu == 0.0:
        assert inflow.drees_coefficients(mu, lam, lam)[0] == 0.0
    # positive thrust with the flow up through the disk (autorotation): the skew beyond 90 deg, as before
    assert inflow.wake_skew(mu, lam, mean_induced=0.01) == pytest.approx(np.arctan2(mu, lam))
