"""TrimmedRotorGroup: trim, hub-load harmonics, force-summation consistency, autorotation with free
rotor speed, total derivatives through the converged trim, and bad input."""

import dataclasses

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import load


def trimmed(rotor, speed, shaft_angle=0.0, ct_sigma=None, setup_only=False, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, **options), promotes=["*"])
    problem.setup()
    problem.set_val("flight_speed", speed)
    problem.set_val("shaft_angle", shaft_angle) if "shaft_angle" not in options.get("trim", {}) else None
    if ct_sigma is not None:
        problem.set_val("CT_sigma_target", ct_sigma)
    if not setup_only:
        problem.run_model()
    return problem


@pytest.fixture(scope="module")
def seed002():
    """Seed 002's rotor (Murugan & Ganguli 2005, Table 1) at mu = 0.3, CT/sigma = 0.07, trimmed to
    zero first-harmonic flapping with the shaft 4 deg forward."""
    rotor = load("murugan2005_rotor")
    return trimmed(rotor, 0.3 * rotor.tip_speed, np.radians(-4.0), ct_sigma=0.07,
                   mode_counts={"flap": 4, "lag": 4, "torsion": 2})


def test_seed002_trims_to_its_thrust_with_zero_cyclic_flapping(seed002):
    assert seed002.get_val("CT_sigma")[0] == pytest.approx(0.07, rel=1e-9)
    assert np.abs(seed002.get_val("flapping")[1:]).max() < 1e-10
    # The first lag, flap and torsion frequencies of the rotating blade, Table 3 of the paper.
    per_rev = seed002.get_val("frequencies_per_rev")
    assert per_rev[[0, 4, 8]] == pytest.approx([1.146, 0.742, 4.554], rel=0.005)


def test_fixed_frame_hub_loads_are_blade_passage_harmonics(seed002):
    """Identical blades: the hub sees only multiples of N_b/rev (here 0, 4 and 8)."""
    harmonics = seed002.get_val("hub_loads_nrev")
    scale = seed002.get_val("thrust")[0]
    others = [n for n in range(harmonics.shape[0]) if n % 4]
    assert np.abs(harmonics[others]).max() < 1e-10 * scale
    assert harmonics[4, 2] > 1e-3 * scale                        # a 4/rev vertical shear exists


def test_hub_mean_loads_match_the_performance_outputs(seed002):
    means = seed002.get_val("hub_loads_nrev")[0]
    # the performance outputs are Newton's last linear update, the harmonics a fresh evaluation
    assert means[2] == pytest.approx(seed002.get_val("thrust")[0], rel=1e-9)
    assert means[0] == pytest.approx(seed002.get_val("H_force")[0], rel=1e-8, abs=1e-6)
    assert -means[5] == pytest.approx(seed002.get_val("torque")[0], rel=1e-9)


def test_force_summation_agrees_with_the_hinge_conditions():
    """The thesis' rigid articulated rotor: the moments about the flap and lag hinges, which carry
    no springs, come out of the force summation near zero (to the second order in the blade
    angles that the moderate-deflection modal equations neglect): below 0.5 % of a blade's
    aerodynamic flap moment and 2 % of its share of the shaft torque."""
    rotor = load("schank2008_helicopter_main_rotor")
    problem = trimmed(rotor, 0.25 * rotor.tip_speed, np.radians(-3.0), ct_sigma=0.08, num_azimuth=30)
    root = problem.get_val("root_loads")
    flap_scale = problem.get_val("thrust")[0] / rotor.num_blades * rotor.radius / 2
    torque_share = problem.get_val("torque")[0] / rotor.num_blades
    assert np.abs(root[:, 4]).max() < 0.005 * flap_scale
    assert np.abs(root[:, 5]).max() < 0.02 * torque_share


@pytest.fixture(scope="module")
def naca_rotor():
    return load("schank2008_naca_gyroplane_rotor")


def autorotation_shaft_angle(rotor, collective, mu=0.29):
    """Step 1 of the thesis' wind-tunnel correlation (section 4.3.1): at the test's 550 rpm, the
    shaft angle and the one (roll-axis) cyclic for zero torque and zero rolling moment."""
    problem = trimmed(rotor, mu * rotor.tip_speed, trim={"cyclic_sin": "roll_moment", "shaft_angle": "torque"},
                      setup_only=True)
    problem.set_val("collective", np.radians(collective))
    problem.set_val("shaft_angle", np.radians(5.0))
    problem.run_model()
    return problem.get_val("shaft_angle")[0]


@pytest.mark.parametrize("factor", [0.8, 1.2])
def test_autorotation_trim_finds_the_rotor_speed_from_20_percent_away(naca_rotor, factor):
    """Step 2: the shaft fixed at the step-1 angle, rotor speed and cyclic trimmed for zero mean
    torque and rolling moment from 440 and 660 rpm converge to the test's 550 rpm (thesis
    Figs. 25-28: monotonic convergence from +-20 %)."""
    rotor = naca_rotor
    alpha = autorotation_shaft_angle(rotor, 2.0)
    problem = trimmed(rotor, 0.29 * rotor.tip_speed, trim={"cyclic_sin": "roll_moment", "rotor_speed": "torque"},
                      setup_only=True)
    problem.set_val("collective", np.radians(2.0))
    problem.set_val("shaft_angle", alpha)
    problem.set_val("rotor_speed", factor * rotor.rotor_speed)
    problem.run_model()
    assert problem.get_val("rotor_speed", units="rpm")[0] == pytest.approx(550.0, rel=1e-6)
    assert abs(problem.get_val("torque")[0]) < 1e-9 * problem.get_val("thrust")[0] * rotor.radius


def test_autorotation_shaft_angle_rises_with_collective(naca_rotor):
    """Thesis Fig. 21 and the NACA test: above the lowest collectives, more collective needs more
    aft shaft tilt to autorotate at the same rotor speed (mu = 0.15). At the lowest collectives the
    profile power dominates and the trend reverses (energy balance mu alpha = CT/(2 mu) + CP_0/CT,
    Johnson, Helicopter Theory, section 5.6, has its minimum at small thrust)."""
    angles = [autorotation_shaft_angle(naca_rotor, c, mu=0.15) for c in (1.0, 2.0, 3.0, 4.0)]
    assert angles[0] > np.radians(10.0) and np.all(np.diff(angles) > 0.0)


def test_autorotation_has_no_solution_above_the_collective_limit(naca_rotor):
    """The thesis: at 6 deg collective and mu = 0.275 the trim fails to converge, the collective
    lying above the autorotation limit (section 4.3.1; Fig. 18's theta_max)."""
    with pytest.raises(om.AnalysisError, match="failed to converge"):
        autorotation_shaft_angle(naca_rotor, 6.0, mu=0.29)


def test_total_derivatives_through_the_trim():
    """check_totals on a reduced model: hub loads, power, the trimmed collective and the envelope
    margins with respect to the element stiffnesses and masses, the flight speed and the shaft
    angle (finite differences as the reference: the modes come from an eigensolver)."""
    rotor = load("murugan2005_rotor")
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=20, num_radial=5, num_elements=4,
                                                           mode_counts={"flap": 2, "lag": 1, "torsion": 1}),
                                promotes=["*"])
    for name in ("EI_flap_values", "EI_lag_values", "GJ_values", "mass_per_length_values", "flight_speed",
                 "shaft_angle"):
        problem.model.add_design_var(name)
    problem.model.add_objective("power")
    problem.model.add_constraint("hub_loads_nrev", indices=[4 * 6 + 2, 4 * 6 + 4], flat_indices=True, upper=1e6)
    problem.model.add_constraint("root_loads_nrev", indices=[6 + 4], flat_indices=True, upper=1e6)
    problem.model.add_constraint("collective", upper=1.0)
    problem.model.add_constraint("envelope_margins", lower=0.0)      # the controls' margins to their limits
    problem.setup()
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def test_total_derivatives_with_respect_to_the_planform():
    """check_totals of thrust, power, the trimmed collective, the 4/rev hub loads and the vacuum
    frequencies with respect to the chord, twist, sweep and quarter-chord offset at every
    aerodynamic station, through the airloads, the inertial loads (twist), the beam (twist, and the
    sections' offsets about the pitch axis) and the trim; a swept, tapered starting planform so no
    term vanishes."""
    rotor = load("murugan2005_rotor")
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=20, num_radial=4, num_elements=4,
                                                           mode_counts={"flap": 2, "lag": 1, "torsion": 1}),
                                promotes=["*"])
    for name in ("chord", "twist", "sweep", "quarter_chord_offset"):
        problem.model.add_design_var(name)
    problem.model.add_objective("power")
    problem.model.add_constraint("thrust", upper=1e6)
    problem.model.add_constraint("collective", upper=1.0)
    problem.model.add_constraint("hub_loads_nrev", indices=[4 * 6 + 2, 4 * 6 + 3], flat_indices=True, upper=1e6)
    problem.model.add_constraint("frequencies_per_rev", upper=1e3)
    problem.setup()
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
    x = np.linspace(0.3, 0.9, 4)
    problem.set_val("chord", rotor.chord(0.75) * (1.2 - 0.4 * x))
    problem.set_val("sweep", np.radians([0.0, 2.0, 5.0, 15.0]))
    problem.set_val("quarter_chord_offset", rotor.radius * np.array([0.0, 0.005, 0.015, 0.04]))
    problem.set_val("twist", np.radians(4.0 - 10.0 * x + 3.0 * x**2))
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def test_non_convergence_is_an_analysis_error():
    """A thrust beyond what the blade can lift within the collective bounds: Newton gives up with
    OpenMDAO's AnalysisError, which drivers record as a failed case."""
    rotor = load("murugan2005_rotor")
    problem = trimmed(rotor, 0.3 * rotor.tip_speed, np.radians(-4.0), ct_sigma=0.07, setup_only=True,
                      num_modes=4, newton_maxiter=4)
    problem.set_val("CT_sigma_target", 0.6)
    with pytest.raises(om.AnalysisError, match="failed to converge"):
        problem.run_model()


def test_bad_definitions_are_named():
    rotor = load("murugan2005_rotor")
    with pytest.raises(ValueError, match="no blade properties"):
        trimmed(dataclasses.replace(rotor, blade=None), 50.0, setup_only=True)
    with pytest.raises(ValueError, match="chord and an airfoil"):
        trimmed(dataclasses.replace(rotor, airfoils=()), 50.0, setup_only=True, num_modes=2)
    heli = load("schank2008_helicopter_main_rotor")
    no_offset = dataclasses.replace(heli, hub=dataclasses.replace(heli.hub, hinge_offset=0.0, lag_hinge_offset=0.0))
    with pytest.raises(ValueError, match="lag mode has no stiffness"):
        trimmed(no_offset, 50.0, ct_sigma=0.07)


def test_elastic_rotor_autorotates_with_free_rotor_speed_and_its_totals():
    """Seed 002's elastic rotor: the shaft angle for zero torque at its own speed (fixed
    collective, cyclics to zero flapping), then the rotor speed for zero torque at that shaft
    angle from 20 % below returns the rotor's own speed; the modes are recomputed inside Newton
    and the totals through that trim match central differences."""
    rotor = load("murugan2005_rotor")
    small = dict(num_modes=4, num_elements=6, num_radial=6, num_azimuth=12, vibratory=False)
    cyclic = {"cyclic_cos": "flap_sin", "cyclic_sin": "flap_cos"}
    step1 = trimmed(rotor, 0.3 * rotor.tip_speed, trim={**cyclic, "shaft_angle": "torque"}, setup_only=True, **small)
    step1.set_val("collective", np.radians(3.0))
    step1.run_model()
    alpha = step1.get_val("shaft_angle")[0]
    assert 0.0 < alpha < np.radians(10.0)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, trim={**cyclic, "rotor_speed": "torque"}, **small),
                                promotes=["*"])
    problem.model.add_design_var("collective")
    problem.model.add_design_var("EI_lag_values")
    problem.model.add_objective("thrust")
    problem.model.add_constraint("rotor_speed", lower=0.0)
    problem.setup()
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("collective", np.radians(3.0))
    problem.set_val("shaft_angle", alpha)
    problem.set_val("rotor_speed", 0.8 * rotor.rotor_speed)
    problem.run_model()
    assert problem.get_val("rotor_speed")[0] == pytest.approx(rotor.rotor_speed, rel=1e-6)
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-5, rtol=5e-4)


def test_camber_actuation_reaches_the_hub_loads():
    """Seed 003's design variables: a 3/rev camber actuation of an outboard segment
    (CamberActuationComp in the group, on the analysis' grid) changes the 4/rev hub loads of
    the HART II rotor trimmed to 3,100 N, their phasors by an amount proportional to the (small)
    amplitude, and a zero amplitude leaves them as without camber."""
    from mdo_rotor.components.aerodynamics.camber_actuation_comp import CamberActuationComp

    rotor = load("kumar2010_hart2_rotor")
    trim = {"collective": "thrust", "cyclic_cos": "pitch_moment", "cyclic_sin": "roll_moment"}

    def hub_4p(amplitude, camber=True):
        problem = om.Problem(reports=False)
        actuation = CamberActuationComp(segment_edges=[0.7, 0.9], harmonics=[3]) if camber else None
        problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, trim=trim, num_modes=6, camber=camber,
                                                               camber_actuation=actuation), promotes=["*"])
        problem.setup()
        problem.set_val("flight_speed", 0.25 * rotor.tip_speed)
        problem.set_val("shaft_angle", np.radians(-5.0))
        problem.set_val("thrust_target", 3100.0)
        if camber:
            problem.set_val("amplitude", amplitude)
        problem.run_model()
        return problem.get_val("hub_loads_cos")[4] + 1j * problem.get_val("hub_loads_sin")[4]

    plain = hub_4p(0.0, camber=False)
    assert hub_4p(0.0) == pytest.approx(plain, rel=1e-9)
    small, double = hub_4p(2.0) - plain, hub_4p(4.0) - plain        # the 4/rev phasors' changes
    assert np.abs(small[2]) > 0.01 * np.abs(plain[2])
    assert double == pytest.approx(2.0 * small, rel=0.05, abs=1e-3 * np.abs(plain).max())
