"""Planform parameterizations: seed 001's equations at their printed reference values, analytic
partials by complex step, and feeding a trimmed rotor and a BEMT rotor through the groups."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.components.planform import parameterizations as kernels
from mdo_rotor.components.planform.parameterization_comps import (
    LiftingLineSweepComp,
    PiecewiseLinearComp,
    PolynomialDistributionComp,
    PowerTwistComp,
    TaperedChordComp,
)
from mdo_rotor.models.rotor_performance import RotorPerformanceGroup
from mdo_rotor.models.trimmed_rotor import TrimmedRotorGroup
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials

X = np.linspace(0.1, 0.95, 7)


def test_proprotor_reference_chord_and_twist_match_the_rotor_file():
    """Seed 001 Table 6 reference coefficients in Eqs. 27-28 reproduce the built-in proprotor's
    chord (c/R) and twist (deg), which the data file gives by the same table."""
    rotor = load("chattopadhyay_proprotor")
    chord, _ = kernels.polynomial(X, [0.121, -0.152, -0.487, -0.461], about=0.75, scale=rotor.radius)
    twist, _ = kernels.polynomial(X, np.radians([0.204, -36.82, 7.43, -17.79]), about=0.75)
    assert chord == pytest.approx(rotor.chord(X), rel=1e-12)
    assert twist == pytest.approx(rotor.twist(X), abs=1e-12)


def test_proprotor_lifting_line_gives_eq_31_sweep():
    """Eq. 31: Lambda = atan(eps1 + 2 eps2 y), Table 6's reference eps = (0.0349, 0.0707): 2.0 deg
    at the root, 9.9 deg at the tip (atan(0.1763) = 10.0 deg, the |eps| <= tan 15 deg bound not
    reached), as the rotor file's quarter-chord line gives (which the file's reader interpolates in its
    tabulation at 201 stations, to 1e-7)."""
    sweep, _ = kernels.lifting_line_sweep(np.array([0.0, 1.0]), [0.0349, 0.0707])
    assert np.degrees(sweep) == pytest.approx([np.degrees(np.arctan(0.0349)), np.degrees(np.arctan(0.1763))])
    rotor = load("chattopadhyay_proprotor")
    assert kernels.lifting_line_sweep(X, [0.0349, 0.0707])[0] == pytest.approx(rotor.sweep(X), rel=1e-6)


def test_tapered_chord_limits():
    """Eq. 20: p = 0 is the linear taper of Eq. 7; lambda = alpha = p = 1 a triangle closing at
    the tip, c = c_r (1 - x); the reference alpha = p = 0.01 is rectangular to 0.2 % at 0.95R."""
    linear, _ = kernels.tapered_chord(X, 0.5, 0.6, 0.01, 0.0)
    assert linear == pytest.approx(0.5 * (1 - 0.4 * X))
    triangle, _ = kernels.tapered_chord(X, 0.5, 1.0, 1.0, 1.0)
    assert triangle == pytest.approx(0.5 * (1 - X))
    reference, _ = kernels.tapered_chord(X, 0.45, 1.0, 0.01, 0.01)
    assert reference == pytest.approx(0.45, rel=2e-3)


def test_power_twist_limits():
    """Eq. 21 as printed: delta = 1 is linear from theta_r to tau theta_r; the Study B reference
    (theta_r = 30 deg, tau = -1/3) gives 30 - 40 r/R deg, as the rotor file states."""
    twist, _ = kernels.power_twist(X, np.radians(30.0), -1.0 / 3.0, 1.0)
    assert np.degrees(twist) == pytest.approx(30.0 - 40.0 * X)
    rotor = load("chattopadhyay_gbh_study_b_rotor")
    assert twist == pytest.approx(rotor.twist(X), abs=1e-12)


def test_piecewise_linear_reproduces_a_line_and_interpolates():
    matrix = kernels.piecewise_linear(X, np.array([0.2, 0.5, 1.0]))
    assert matrix @ (3.0 - 2.0 * np.array([0.2, 0.5, 1.0])) == pytest.approx(3.0 - 2.0 * X)


@pytest.mark.parametrize("comp, values", [
    (PolynomialDistributionComp(field="chord", degree=3, about=0.75, scale=7.62), {"coefficients": [0.12, -0.15, -0.5, -0.4]}),
    (PolynomialDistributionComp(field="twist", degree=2), {"coefficients": [0.2, -0.3, 0.1]}),
    (TaperedChordComp(), {"root": 0.45, "taper_ratio": 0.7, "tip_length": 0.3, "tip_shape": 0.6}),
    (PowerTwistComp(field="twist"), {"root": 0.5, "tip_ratio": -0.4, "exponent": 1.7}),
    (LiftingLineSweepComp(field="sweep"), {"coefficients": [0.03, 0.07]}),
    (LiftingLineSweepComp(field="sweep", radius=3.81), {"coefficients": [0.03, 0.07]}),     # and its line
    (PiecewiseLinearComp(field="twist", control_points=np.array([0.2, 0.6, 1.0])), {"control_values": [0.3, 0.0, -0.2]}),
])
def test_partials(comp, values):
    comp.options["r_over_R"] = X
    comp.options["values"] = values
    comp.options["element_r_over_R"] = np.array([0.05, 0.5, 0.97])      # element_chord for a chord
    check_partials(comp, {}, atol=1e-10, rtol=1e-10)


def test_lifting_line_offset_is_eq_29_and_the_rotor_files_line():
    """The quarter-chord line x/R = eps_1 y + eps_2 y^2 (Eq. 29) at Table 6's reference eps, in
    metres: at the tip (0.0349 + 0.0707) R = 1.32 ft (the digest's tip offset), and the rotor
    file's quarter_chord_offset at every station."""
    rotor = load("chattopadhyay_proprotor")
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("line", LiftingLineSweepComp(field="sweep", r_over_R=np.append(X, 1.0),
                                                             radius=rotor.radius,
                                                             values={"coefficients": [0.0349, 0.0707]}))
    problem.setup()
    problem.run_model()
    offset = problem.get_val("line.quarter_chord_offset", units="ft")
    assert offset[-1] == pytest.approx(0.1056 * 12.5, rel=1e-12)
    assert problem.get_val("line.quarter_chord_offset")[:-1] == pytest.approx(rotor.quarter_chord_offset(X), rel=1e-12)


def test_solidity_is_eq_8_of_the_three_proprotor_designs():
    """Eq. 8 taken literally (c_e = (1/R) int_{0.0365R}^R c dr) on Table 6's chord coefficients gives
    Table 5's mean chords 1.48, 2.07, 2.52 ft and solidities N c_e/(pi R) = 0.113, 0.158, 0.193
    (the digest's 1.481, 2.068, 2.520 ft at 40 annuli, midpoint rule); constant partials."""
    from mdo_rotor.components.planform.solidity_comp import SolidityComp, annulus_midpoints

    rotor = load("chattopadhyay_proprotor")
    x, _ = annulus_midpoints(rotor, 40)
    designs = {"reference": ([0.121, -0.152, -0.487, -0.461], 1.481, 0.113),
               "min_sum_beta": ([0.165, -0.158, -0.416, -0.372], 2.068, 0.158),
               "ks": ([0.185, -0.096, -0.213, -0.451], 2.520, 0.193)}
    for coefficients, mean_chord, solidity in designs.values():
        problem = om.Problem(reports=False)
        problem.model.add_subsystem("chord", PolynomialDistributionComp(
            field="chord", r_over_R=x, degree=3, about=0.75, scale=rotor.radius,
            values={"coefficients": np.array(coefficients)}), promotes=["*"])
        problem.model.add_subsystem("solidity", SolidityComp(rotor=rotor, num_annuli=40), promotes=["*"])
        problem.setup(force_alloc_complex=True)
        problem.run_model()
        assert problem.get_val("mean_chord", units="ft")[0] == pytest.approx(mean_chord, abs=6e-4)
        assert problem.get_val("solidity")[0] == pytest.approx(solidity, abs=6e-4)
    check_partials(SolidityComp(rotor=rotor, num_annuli=7), {}, atol=1e-12, rtol=1e-12)


def test_wrong_field_and_parameter_are_named():
    comp = TaperedChordComp(field="twist", r_over_R=X)
    with pytest.raises(ValueError, match="describes the chord, not the twist"):
        check_partials(comp, {})
    with pytest.raises(ValueError, match="unknown parameters"):
        check_partials(PowerTwistComp(field="twist", r_over_R=X, values={"slope": 1.0}), {})
    with pytest.raises(ValueError, match="no reference field to fit"):
        check_partials(PowerTwistComp(field="twist", r_over_R=X), {})
    with pytest.raises(ValueError, match="not one of"):
        problem = om.Problem(reports=False)
        problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=load("chattopadhyay_proprotor"),
                                                                   planform={"camber": TaperedChordComp()}))
        problem.setup()


def table6_planform(rotor) -> dict:
    """Seed 001's proprotor reference design (Table 6) by Eqs. 27-31: cubic chord (c/R) and twist
    about 0.75R, quadratic quarter-chord line."""
    return {"chord": PolynomialDistributionComp(degree=3, about=0.75, scale=rotor.radius,
                                                values={"coefficients": [0.121, -0.152, -0.487, -0.461]}),
            "twist": PolynomialDistributionComp(degree=3, about=0.75,
                                                values={"coefficients": np.radians([0.204, -36.82, 7.43, -17.79])}),
            "sweep": LiftingLineSweepComp(values={"coefficients": [0.0349, 0.0707]})}


def test_parameterized_proprotor_hover_matches_its_rotor_file_and_totals():
    """The proprotor in hover by BEMT with its chord, twist and sweep from Eqs. 27-31 at Table 6's
    reference coefficients: the same thrust and power as the rotor file's planform, and total
    derivatives of the figure of merit and thrust with respect to the 10 coefficients."""
    rotor = load("chattopadhyay_proprotor")
    planform = table6_planform(rotor)
    results = []
    for options in ({}, {"planform": planform}):
        problem = om.Problem(reports=False)
        problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=rotor, num_radial=12, **options),
                                    promotes=["*"])
        if options:
            for name in ("chord_coefficients", "twist_coefficients", "sweep_coefficients"):
                problem.model.add_design_var(name)
            problem.model.add_objective("figure_of_merit")
            problem.model.add_constraint("thrust", lower=0.0)
        problem.setup()
        problem.set_val("collective", np.radians(8.0))
        problem.set_val("rotor_speed", rotor.rotor_speed)
        problem.set_val("axial_speed", 0.0)
        problem.set_val("density", 1.225)
        problem.set_val("speed_of_sound", 340.3)
        problem.run_model()
        results.append((problem.get_val("thrust")[0], problem.get_val("power")[0]))
    assert results[1] == pytest.approx(results[0], rel=1e-9)      # the inflow solve's tolerance
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=1e-5)


def test_unset_parameters_start_from_the_rotor_file():
    """Parameterizations given no values start from the rotor file's planform by least squares:
    seed 002's constant chord and linear twist are reproduced exactly by a taper and by Eq. 21 and
    by a polynomial, so the analysis starts from the file's blade; the group's components are its
    own (a second group refuses them)."""
    rotor = load("murugan2005_rotor")
    planform = {"chord": TaperedChordComp(), "twist": PowerTwistComp()}
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_modes=2, num_radial=5, planform=planform),
                                promotes=["*"])
    problem.setup()
    problem.final_setup()
    x = planform["chord"].options["r_over_R"]
    assert problem.get_val("chord_root")[0] == pytest.approx(float(rotor.chord(0.0)), rel=1e-12)
    assert problem.get_val("chord_taper_ratio")[0] == pytest.approx(1.0, abs=1e-12)
    problem.run_model()
    assert problem.get_val("chord") == pytest.approx(rotor.chord(x), rel=1e-12)
    assert problem.get_val("twist") == pytest.approx(rotor.twist(x), rel=1e-12)
    assert problem.get_val("element_chord") == pytest.approx(np.full(10, float(rotor.chord(0.5))), rel=1e-12)
    other = om.Problem(reports=False)
    other.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_modes=2, num_radial=5, planform=planform))
    with pytest.raises(ValueError, match="already belongs to another analysis group"):
        other.setup()


def test_tapered_blade_trims_with_the_parameterized_chord():
    """Seed 002's rotor with a tapered chord (Eq. 7, taper 0.6) and a linear twist given by its
    rate: the trimmed rotor meets its CT/sigma with the parameterized planform in the graph, the
    twist rate reproduces the file's -8 deg (so only the chord changes the trim), and the totals
    of power and collective with respect to the taper ratio and twist rate match differences."""
    rotor = load("murugan2005_rotor")
    planform = {"chord": TaperedChordComp(values={"root": float(rotor.chord(0.0)), "taper_ratio": 0.6}),
                "twist": PolynomialDistributionComp(degree=1, values={"coefficients": [float(rotor.twist(0.0)),
                                                                                      np.radians(-8.0)]})}
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", TrimmedRotorGroup(rotor=rotor, num_azimuth=20, num_radial=5, num_elements=4,
                                                           mode_counts={"flap": 2, "lag": 1, "torsion": 1},
                                                           planform=planform), promotes=["*"])
    problem.model.add_design_var("chord_taper_ratio")
    problem.model.add_design_var("twist_coefficients", indices=[1])
    problem.model.add_objective("power")
    problem.model.add_constraint("collective", upper=1.0)
    problem.setup()
    problem.set_val("flight_speed", 0.3 * rotor.tip_speed)
    problem.set_val("shaft_angle", np.radians(-4.0))
    problem.set_val("CT_sigma_target", 0.07)
    problem.run_model()
    x = problem.model.rotor.planform.chord_parameterization.options["r_over_R"]
    assert problem.get_val("chord") == pytest.approx(rotor.chord(0.0) * (1 - 0.4 * x))
    assert problem.get_val("twist") == pytest.approx(rotor.twist(x))
    assert problem.get_val("CT_sigma")[0] == pytest.approx(0.07, rel=1e-8)
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=2e-4)


def test_proprotor_cruise_efficiency_totals_with_respect_to_the_planform():
    """Seed 001 Study C's cruise (axial flight, 375 rpm; at 100 m/s here, below the 400-kt case's
    helical Mach number, with a collective that thrusts): the totals of the propulsive efficiency
    and the power with respect to the cubic chord and twist coefficients and the lifting line
    match central differences, and the efficiency T V / P lies between 0 and 1."""
    rotor = load("chattopadhyay_proprotor")
    planform = table6_planform(rotor)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=rotor, num_radial=12, planform=planform),
                                promotes=["*"])
    for name in ("chord_coefficients", "twist_coefficients", "sweep_coefficients"):
        problem.model.add_design_var(name)
    problem.model.add_objective("propulsive_efficiency")
    problem.model.add_constraint("power", lower=0.0)
    problem.setup()
    problem.set_val("collective", np.radians(45.0))          # thrusting (below about 42 deg it windmills)
    problem.set_val("rotor_speed", 375.0 * np.pi / 30.0)
    problem.set_val("axial_speed", 100.0)
    problem.set_val("density", 1.225)
    problem.set_val("speed_of_sound", 340.3)
    problem.run_model()
    assert 0.0 < problem.get_val("propulsive_efficiency")[0] < 1.0
    data = problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=1e-5)


def test_trimmed_bemt_with_a_parameterized_planform_starts_from_its_planform():
    """Hover trimmed to Study C's C_P/sigma = 0.0131 with the Table 6 planform from Eqs. 27-31:
    the bracketing guess evaluates the parameterizations (which have not run before the first
    guess) and the trim meets the same collective as the rotor file's planform, without warnings."""
    import warnings

    rotor = load("chattopadhyay_proprotor")
    collectives = []
    for options in ({}, {"planform": table6_planform(rotor)}):
        problem = om.Problem(reports=False)
        problem.model.add_subsystem("rotor", RotorPerformanceGroup(rotor=rotor, num_radial=12, trim_to="CP_sigma",
                                                                   **options), promotes=["*"])
        problem.setup()
        for name, value in (("rotor_speed", rotor.rotor_speed), ("axial_speed", 0.0), ("density", 1.225),
                            ("speed_of_sound", 340.3), ("CP_sigma_target", 0.0131)):
            problem.set_val(name, value)
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            problem.run_model()
        collectives.append(problem.get_val("collective")[0])
        iterations = problem.model.rotor.nonlinear_solver._iter_count
    assert collectives[1] == pytest.approx(collectives[0], rel=1e-8)
    assert iterations <= 3


def test_every_parameterization_is_a_distribution_with_a_kernel_and_a_fit():
    """The _DistributionComp base declares the interface (kernel, fit); each parameterization of
    the table in docs/theory/blade_design.md implements both, and the base alone does not."""
    from mdo_rotor.components.planform.parameterization_comps import PARAMETERIZATIONS, _DistributionComp

    for cls in PARAMETERIZATIONS:
        assert issubclass(cls, _DistributionComp)
        assert cls.kernel is not _DistributionComp.kernel and cls.fit is not _DistributionComp.fit
    with pytest.raises(NotImplementedError):
        _DistributionComp().kernel(X, {})
