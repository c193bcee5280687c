"""Aeroelastic stability of the trimmed blade (FloquetStabilityComp in TrimmedRotorGroup): the
flapping blade against closed-form and published Floquet results, Floquet against the
constant-coefficient eigenanalysis, seed 002's baseline lag damping, derivatives."""

import dataclasses

import numpy as np
import openmdao.api as om
import pytest
import scipy.integrate

from mdo_rotor.components.dynamics import floquet
from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import HubSpec, load
from mdo_rotor.utils import classical_rotor as classical  # the narrow-blade Lock-8 rotor

GAMMA = classical.LOCK


@pytest.fixture(scope="module")
def flapping_blade():
    """A rigid blade flapping about the rotor centre (teetering hub: flap only, no hinge offset,
    flap frequency 1/rev), Lock number 8, linear lift, narrow blades (c/R = 0.01), prescribed
    uniform inflow, fixed controls."""
    rotor = dataclasses.replace(classical.articulated_rigid_rotor(), hub=HubSpec("teetering"))
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, trim={}, inflow="prescribed", num_radial=40,
                                                           num_azimuth=24, vibratory=False, tip_loss_factor=1.0,
                                                           stability=True), promotes=["*"])
    problem.setup()
    return problem


def exponent(problem):
    return complex(problem.get_val("real_part_per_rev")[0], problem.get_val("frequency_per_rev")[0])


def test_hover_flap_root(flapping_blade):
    """beta'' + (gamma/8) beta' + beta = 0 (the hover flap equation, Johnson, Helicopter Theory,
    1980, chapter 5): lambda = -gamma/16 +- i sqrt(1 - (gamma/16)^2), -0.5 +- 0.866i per rev,
    from the constant-coefficient eigenanalysis."""
    classical.run_fixed_controls(flapping_blade, np.radians(6.0), 0.0, 0.0, 0.02, 0.0)
    assert flapping_blade.model.rotor.stability.time_invariant
    root = exponent(flapping_blade)
    assert root.real == pytest.approx(-GAMMA / 16, abs=0.006)
    assert root.imag == pytest.approx(np.sqrt(1 - (GAMMA / 16) ** 2), abs=0.002)
    assert flapping_blade.get_val("damping_ratio")[0] == pytest.approx(GAMMA / 16, abs=0.006)


def reverse_flow_free_exponent(mu):
    """Floquet exponent of the flapping equation of Peters & Hohenemser (JAHS 16(2), 1971) with
    Johnson's aerodynamic coefficients (Helicopter Theory, 1980, chapter 5: uniform inflow,
    reverse flow neglected), integrated here independently by DOP853:
    beta'' + gamma (1/8 + mu/6 sin psi) beta' + [1 + gamma (mu/6 cos psi + mu^2/8 sin 2 psi)] beta = 0.
    The frequency is taken on the branch of the hover root."""
    def rate(psi, y):
        damping = GAMMA * (1 / 8 + mu / 6 * np.sin(psi))
        stiffness = 1 + GAMMA * (mu / 6 * np.cos(psi) + mu**2 / 8 * np.sin(2 * psi))
        return [y[1], -damping * y[1] - stiffness * y[0], y[3], -damping * y[3] - stiffness * y[2]]
    end = scipy.integrate.solve_ivp(rate, (0, 2 * np.pi), [1, 0, 0, 1], method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
    multiplier = np.linalg.eigvals(np.array([[end[0], end[2]], [end[1], end[3]]])).astype(complex)
    value = np.log(multiplier[0]) / (2 * np.pi)
    branches = np.concatenate([value.imag + np.arange(-2, 3), -value.imag + np.arange(-2, 3)])
    hover = np.sqrt(1 - (GAMMA / 16) ** 2)
    return complex(value.real, branches[np.argmin(np.abs(branches - hover))])


@pytest.mark.parametrize("mu", [0.2, 0.3, 0.4])
def test_forward_flight_flap_exponents(flapping_blade, mu):
    """While the roots stay complex the real part stays -gamma/16 at every advance ratio
    (Peters & Hohenemser 1971; Liouville: the real parts sum to the mean damping -gamma/8) and
    the frequency falls with mu as in the reverse-flow-free equation (0.857, 0.849, 0.840 per
    rev at mu = 0.2, 0.3, 0.4 for gamma = 8). Floquet transition matrix here."""
    classical.run_fixed_controls(flapping_blade, np.radians(6.0), 0.0, 0.0, 0.02, mu)
    assert not flapping_blade.model.rotor.stability.time_invariant
    root, expected = exponent(flapping_blade), reverse_flow_free_exponent(mu)
    assert expected.real == pytest.approx(-GAMMA / 16, abs=1e-9)
    assert root.real == pytest.approx(-GAMMA / 16, abs=0.006)
    assert root.imag == pytest.approx(expected.imag, abs=0.005)


def test_exponent_derivatives_against_closed_form(flapping_blade):
    """Total derivatives through the Floquet component (finite-difference partials) and the
    Newton-solved response: in hover d(sigma)/d(rho) = -gamma/(16 rho) and
    d(omega)/d(rho) = -(gamma/16)^2/(omega rho), with gamma proportional to rho."""
    classical.run_fixed_controls(flapping_blade, np.radians(6.0), 0.0, 0.0, 0.02, 0.0)
    totals = flapping_blade.compute_totals(["real_part_per_rev", "frequency_per_rev"], ["density"])
    omega = np.sqrt(1 - (GAMMA / 16) ** 2)
    assert totals["real_part_per_rev", "density"][0, 0] == pytest.approx(-GAMMA / 16 / classical.RHO, rel=0.02)
    assert totals["frequency_per_rev", "density"][0, 0] == pytest.approx(
        -(GAMMA / 16) ** 2 / (omega * classical.RHO), rel=0.02)


def stability_system(problem):
    """The periodic state matrix A(psi) of the trimmed problem's stability component."""
    comp = problem.model.rotor.stability
    values = {name.rsplit(".", 1)[-1]: meta["val"] for name, meta in comp.list_inputs(out_stream=None)}
    return comp.equations.perturbation_system(values, values)[0]


def trimmed(rotor, speed, shaft_angle, ct_sigma, rotor_speed=None, density=1.225, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, stability=True, **options), promotes=["*"])
    problem.setup()
    problem.set_val("flight_speed", speed)
    problem.set_val("shaft_angle", np.radians(shaft_angle))
    problem.set_val("CT_sigma_target", ct_sigma)
    problem.set_val("density", density)
    if rotor_speed is not None:
        problem.set_val("rotor_speed", rotor_speed)
    problem.run_model()
    return problem


@pytest.mark.parametrize("case", ["seed002_hover", "proprotor_cruise"])
def test_floquet_equals_constant_coefficient_analysis(case):
    """In hover and in axial flight the linearized system is time-invariant: the transition-matrix
    route (forced) gives the eigenvalues of A, with the frequencies of the elastic modes well
    above 1/rev (the integer per rev resolved). The lag states decaying faster than 2/rev have
    multipliers below exp(-4 pi) ~ 1e-6, which round-off blurs in any transition matrix; they are
    left out of the comparison."""
    if case == "seed002_hover":
        problem = trimmed(load("murugan2005_rotor"), 0.0, 0.0, 0.07, num_modes=6, inflow="linear", unsteady=True)
    else:        # seed 001 study C cruise: 400 kt axial, 375 rpm, 20,000 ft (rho = 0.6531 kg/m^3)
        problem = trimmed(load("chattopadhyay_proprotor"), 205.8, -90.0, 0.08, rotor_speed=375 * np.pi / 30,
                          density=0.6531, num_modes=6, trim={"collective": "CT_sigma"}, inflow="uniform")
    A = stability_system(problem)
    assert floquet.is_time_invariant(A)
    assert problem.model.rotor.stability.time_invariant
    resolved = lambda values: np.sort_complex(values[values.real > -2.0])
    eigenvalues = resolved(floquet.constant_coefficient_exponents(A[0])[0])
    integrated = resolved(floquet.characteristic_exponents(A, integrate_always=True)[0])
    assert eigenvalues.size >= 12 and eigenvalues.imag.max() > 5.0
    assert np.abs(integrated - eigenvalues).max() < 1e-8 * np.abs(eigenvalues).max()


@pytest.mark.parametrize("unsteady", [False, True])
def test_seed002_baseline_lag_damping(unsteady):
    """Seed 002 (Murugan & Ganguli 2005) baseline at mu = 0.3, 4 flap + 4 lag + 2 torsion modes:
    the first lag mode's percent damping -alpha/omega (their Eq. 4) is 0.61 (the intercept of
    their lag-damping response surface). This model: 0.48 % quasi-steady, 0.46 % with the
    attached-flow lag states (wind-tunnel trim to CT/sigma = 0.07 at 4 deg forward shaft tilt
    instead of their propulsive trim; Drees inflow; no structural damping, as assumed)."""
    rotor = load("murugan2005_rotor")
    problem = trimmed(rotor, 0.3 * rotor.tip_speed, -4.0, 0.07, mode_counts={"flap": 4, "lag": 4, "torsion": 2},
                      inflow="linear", unsteady=unsteady)
    types = problem.model.rotor.mode_types
    first_lag = types.index("lag")
    sigma, omega = problem.get_val("real_part_per_rev")[first_lag], problem.get_val("frequency_per_rev")[first_lag]
    assert omega == pytest.approx(problem.get_val("frequencies_per_rev")[first_lag], abs=0.01)   # 0.74/rev
    assert -100 * sigma / omega == pytest.approx(0.61, rel=0.3)
    ratios = problem.get_val("damping_ratio")
    lag = [ratios[k] for k, kind in enumerate(types) if kind == "lag"]
    assert problem.get_val("lag_damping_ratio")[0] == pytest.approx(min(lag))
    assert problem.get_val("least_damping_ratio")[0] == pytest.approx(ratios.min())
    # the K-S minima lie below the least damping, by at most ln(modes)/rho
    for ks, least, count in (("damping_ratio_ks", ratios.min(), len(ratios)), ("lag_damping_ratio_ks", min(lag), 4)):
        value = problem.get_val(ks).item()
        assert least - np.log(count) / 1.0e4 <= value <= least
