"""Quadratic response surfaces: exact recovery, statistics against closed forms, fits of recorded DOE runs
with failed cases, the component's partials and optimisation, and the seed's published surfaces."""

import warnings

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.components.surrogates.recorded_cases import (SkippedCaseWarning, UnrecordedFailureWarning,
                                                            fit_recorded_cases)
from mdo_rotor.components.surrogates.response_surface import (QuadraticResponseSurface, basis_matrix,
                                                              coefficient_table, fit_response_surface)
from mdo_rotor.components.surrogates.response_surface_comp import ResponseSurfaceComp
from mdo_rotor.optimization.doe import CaseStatusDOEDriver, CentralCompositeGenerator, central_composite_design
from mdo_rotor.utils.testing import check_partials
from studies.murugan_ganguli_2005.paper import PUBLISHED

# Murugan & Ganguli (2005), Eqs. (15)-(21), from the study's data file: coefficients in the order of the
# equations [b0, b1, b2, b3, b4, b12, b13, b14, b23, b24, b34, b11, b22, b33, b44]; x1..x4 = EI_y, EI_z, GJ, m.
SEED_VIBRATION_SPACE, SEED_STABILITY_SPACE = (
    {name: entry["coefficients"] for name, entry in PUBLISHED["surfaces"][space].items()}
    for space in ("vibration", "stability"))
SEED_NAMES = ["EI_flap_nd", "EI_lag_nd", "GJ_nd", "mass_nd"]
SEED_BASELINE = np.array([0.0108, 0.0268, 0.00615, 1.0])                   # Table 1
# Coding of the seed (text after Eq. 17; digest 002 section 1.5): +-25 % of each stiffness (GJ: 0.0015375, the
# exact 25 % of which the printed 0.0015 is the rounding); mass +-5 % (vibration) and +-25 % (stability).
VIBRATION_HALF_RANGE = np.array([0.0027, 0.0067, 0.0015375, 0.05])
STABILITY_HALF_RANGE = np.array([0.0027, 0.0067, 0.0015375, 0.25])


def seed_surfaces(table, half_range):
    return {name: QuadraticResponseSurface(coefficients, SEED_NAMES, SEED_BASELINE, half_range, name=name)
            for name, coefficients in table.items()}


def quadratic_expression(coefficients, variables):
    """ExecComp text of Eq. (1) written out term by term, ``variables`` the coded variables (expressions)."""
    k = len(variables)
    terms = [f"{coefficients[0]!r}"] + [f"{coefficients[1 + i]!r}*{v}" for i, v in enumerate(variables)]
    pairs = [(i, j) for i in range(k) for j in range(i + 1, k)]
    terms += [f"{coefficients[1 + k + n]!r}*{variables[i]}*{variables[j]}" for n, (i, j) in enumerate(pairs)]
    terms += [f"{coefficients[1 + k + len(pairs) + i]!r}*{v}**2" for i, v in enumerate(variables)]
    return " + ".join(terms)


def record_doe(tmp_path, monkeypatch, model_comp, design_vars, responses, generator, driver_class=CaseStatusDOEDriver):
    """Run a DOE on ``model_comp`` (promoted), design_vars {name: (lower, upper)}; return the recording path."""
    monkeypatch.chdir(tmp_path)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("model", model_comp, promotes=["*"])
    for name, (lower, upper) in design_vars.items():
        problem.model.add_design_var(name, lower=lower, upper=upper)
    for name in responses:
        problem.model.add_constraint(name, upper=1e10)
    problem.driver = driver_class(generator)
    problem.driver.add_recorder(om.SqliteRecorder("cases.sql"))
    problem.setup()
    problem.run_driver()
    problem.cleanup()
    return problem.get_outputs_dir() / "cases.sql"


class FailingQuadratic(om.ExplicitComponent):
    """y = 1 + 2 x1 - 3 x2 + 0.5 x1 x2 + 4 x1^2 + x2^2 (physical); AnalysisError for x1 > fail_above and NaN for
    x2 > nan_above."""

    def initialize(self):
        self.options.declare("fail_above", default=np.inf)
        self.options.declare("nan_above", default=np.inf)

    def setup(self):
        self.add_input("x1", 0.0)
        self.add_input("x2", 0.0)
        self.add_output("y", 0.0)
        self.declare_partials("y", ["x1", "x2"], method="fd")

    def compute(self, inputs, outputs):
        x1, x2 = inputs["x1"][0], inputs["x2"][0]
        if x1 > self.options["fail_above"]:
            raise om.AnalysisError(f"no converged solution at x1 = {x1}")
        value = 1.0 + 2.0 * x1 - 3.0 * x2 + 0.5 * x1 * x2 + 4.0 * x1**2 + x2**2
        outputs["y"] = np.nan if x2 > self.options["nan_above"] else value


FAILING_QUADRATIC = [1.0, 2.0, -3.0, 0.5, 4.0, 1.0]       # its [b0, b1, b2, b12, b11, b22] in physical variables


def test_fit_recovers_an_exact_quadratic_from_a_ccd():
    """Least squares (Myers & Montgomery 1995, ch. 2) reproduces a quadratic exactly when the design determines
    all 15 terms: any random coefficients come back to round-off from the 25-run CCD, with R^2 = 1."""
    rng = np.random.default_rng(0)
    coefficients = rng.normal(size=15)
    center, half_range = np.array([2.0, -1.0, 300.0, 0.01]), np.array([0.5, 2.0, 50.0, 0.002])
    coded = central_composite_design(4, alpha="rotatable", center_points=1)
    y = basis_matrix(coded) @ coefficients
    surface = fit_response_surface(center + half_range * coded, y, SEED_NAMES, center=center, half_range=half_range)
    np.testing.assert_allclose(surface.coefficients, coefficients, rtol=1e-10, atol=1e-12)
    assert surface.statistics.r_squared == pytest.approx(1.0, abs=1e-13)


def test_statistics_of_a_straight_line_against_closed_forms():
    """x = 0, 1, 2, 3 and y = 1, 3, 2, 5: by hand, b = (1.1, 1.1), residuals (-0.1, 0.8, -1.3, 0.6), SSE = 2.7,
    SST = 8.75, R^2 = 1 - 2.7/8.75, R^2_adj = 1 - (2.7/2)/(8.75/3), leverages 1/n + (x - 1.5)^2/5 = (0.7, 0.3,
    0.3, 0.7), PRESS = (0.1/0.3)^2 + (0.8/0.7)^2 + (1.3/0.7)^2 + (0.6/0.3)^2 (Myers & Montgomery, ch. 2)."""
    surface = fit_response_surface(np.arange(4.0), np.array([1.0, 3.0, 2.0, 5.0]), ["x"], model="linear")
    stats = surface.statistics
    np.testing.assert_allclose(surface.coefficients, [1.1, 1.1], rtol=1e-13)
    np.testing.assert_allclose(stats.residuals, [-0.1, 0.8, -1.3, 0.6], atol=1e-13)
    np.testing.assert_allclose(stats.leverage, [0.7, 0.3, 0.3, 0.7], rtol=1e-13)
    press = (0.1 / 0.3) ** 2 + (0.8 / 0.7) ** 2 + (1.3 / 0.7) ** 2 + (0.6 / 0.3) ** 2
    assert stats.r_squared == pytest.approx(1.0 - 2.7 / 8.75, rel=1e-13)
    assert stats.adjusted_r_squared == pytest.approx(1.0 - (2.7 / 2.0) / (8.75 / 3.0), rel=1e-13)
    assert stats.rms_error == pytest.approx(np.sqrt(2.7 / 2.0), rel=1e-13)
    assert stats.press == pytest.approx(press, rel=1e-13)
    assert stats.predicted_r_squared == pytest.approx(1.0 - press / 8.75, rel=1e-12)
    assert stats.loo_rms_error == pytest.approx(np.sqrt(press / 4.0), rel=1e-13)


def test_press_from_the_hat_matrix_equals_explicit_leave_one_out_refits():
    """PRESS residual identity e_(i) = e_i/(1 - h_ii) (Allen, Technometrics 16, 1974; Myers & Montgomery, ch. 2),
    checked against 11 explicit refits without case i on a noisy two-factor CCD with three centre runs."""
    rng = np.random.default_rng(1)
    x = 10.0 + 3.0 * central_composite_design(2, center_points=3)
    y = 2.0 + 0.4 * x[:, 0] - 0.1 * x[:, 1] ** 2 + 0.05 * x[:, 0] * x[:, 1] + rng.normal(scale=0.3, size=len(x))
    surface = fit_response_surface(x, y, ["a", "b"])
    explicit = []
    for i in range(len(x)):
        keep = np.arange(len(x)) != i
        basis = basis_matrix(x[keep])
        coefficients = np.linalg.lstsq(basis, y[keep], rcond=None)[0]
        explicit.append(y[i] - basis_matrix(x[i:i + 1])[0] @ coefficients)
    np.testing.assert_allclose(surface.statistics.loo_residuals, explicit, rtol=1e-9)
    assert surface.statistics.press == pytest.approx(np.sum(np.square(explicit)), rel=1e-9)


def test_centre_of_the_seed_design_has_unit_leverage():
    """Without its centre run the 25-run CCD (k = 4, alpha = 2) has every point on the sphere |z| = 2, so
    sum z_i^2 = 4 repeats the intercept column: the centre run alone fixes b0 (h = 1, it cannot be left out,
    PRESS undefined), and with no centre run the quadratic is not determined (Myers & Montgomery, ch. 7)."""
    coded = central_composite_design(4, alpha=2.0, center_points=1)
    y = np.random.default_rng(2).normal(size=25)
    stats = fit_response_surface(coded, y, SEED_NAMES).statistics
    assert stats.leverage[24] == pytest.approx(1.0, abs=1e-12)
    assert stats.unit_leverage_cases == (24,)
    assert np.isnan(stats.press) and np.isnan(stats.predicted_r_squared)
    assert stats.residuals[24] == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match=r"determine only 14 of the 15 terms; these terms are confounded: 1, "):
        fit_response_surface(central_composite_design(4, alpha=2.0, center_points=0), y[:24], SEED_NAMES)


def test_least_squares_agrees_with_smt_quadratic_polynomial():
    """SMT's QP (Bouhlel et al., Adv. Eng. Softw. 135, 2019) fits the same full quadratic basis by least
    squares: the two predict the same values on noisy data, at points away from the training cases."""
    smt_qp = pytest.importorskip("smt.surrogate_models").QP
    rng = np.random.default_rng(3)
    x = central_composite_design(3, center_points=2) * np.array([1.0, 5.0, 0.1]) + np.array([0.0, 20.0, 1.0])
    y = np.sin(x[:, 0]) + 0.01 * x[:, 1] ** 2 + x[:, 2] * x[:, 0] + rng.normal(scale=0.05, size=len(x))
    surface = fit_response_surface(x, y, ["a", "b", "c"])
    reference = smt_qp(print_global=False)
    reference.set_training_values(x, y[:, None])
    reference.train()
    points = np.array([0.0, 20.0, 1.0]) + rng.uniform(-1.0, 1.0, size=(6, 3)) * np.array([1.0, 5.0, 0.1])
    np.testing.assert_allclose(surface(points), reference.predict_values(points)[:, 0], rtol=1e-8, atol=1e-10)


def test_recorded_doe_run_skips_and_reports_a_failed_case(tmp_path, monkeypatch):
    """A DOE case that raises om.AnalysisError is recorded as failed (case.success False) by CaseStatusDOEDriver;
    the fit skips it, names it in a SkippedCaseWarning and in skipped_cases, and the 10 remaining runs of the
    two-factor CCD (3 centre runs) still give the exact quadratic of FailingQuadratic."""
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(fail_above=1.0), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)},
                      ["y"], CentralCompositeGenerator(center_points=3))
    cases = om.CaseReader(str(path)).get_cases("driver")
    failed = [case.name for case in cases if not case.success]
    assert len(cases) == 11 and len(failed) == 1
    assert cases[5].get_val("x1")[0] == pytest.approx(np.sqrt(2.0))     # the +alpha axial run of x1
    with pytest.warns(SkippedCaseWarning, match=r"1 of 11 recorded cases skipped: .*\|5 \(failed: .*x1 = 1.414"):
        fit = fit_recorded_cases(path, ["x1", "x2"], ["y"], coding="physical")
    assert [case.name for case in fit.skipped_cases] == [cases[5].name] == failed
    assert len(fit.used_cases) == 10 and cases[5].name not in fit.used_cases
    np.testing.assert_allclose(fit["y"].coefficients, FAILING_QUADRATIC, rtol=1e-11, atol=1e-12)
    assert "skipped: 1" in fit.report()


def test_recorded_non_finite_response_is_skipped(tmp_path, monkeypatch):
    """A case that returns NaN without raising is skipped too, with the variable named in the reason."""
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(nan_above=1.0), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)},
                      ["y"], CentralCompositeGenerator(center_points=3))
    with pytest.warns(SkippedCaseWarning, match="non-finite or missing values of y"):
        fit = fit_recorded_cases(path, ["x1", "x2"], ["y"], coding="physical")
    assert len(fit.skipped_cases) == 1
    np.testing.assert_allclose(fit["y"].coefficients, FAILING_QUADRATIC, rtol=1e-11, atol=1e-12)


def test_plain_doe_driver_recording_warns_that_failures_are_invisible(tmp_path, monkeypatch):
    """OpenMDAO 3.45.1's om.DOEDriver records a case that raised AnalysisError as successful with the previous
    case's outputs; a fit of such a recording warns that failures cannot be detected."""
    if "_get_recorder_metadata" in om.DOEDriver.__dict__:
        pytest.skip("this OpenMDAO version's DOEDriver records case status")
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(fail_above=1.0), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)},
                      ["y"], CentralCompositeGenerator(center_points=3), driver_class=om.DOEDriver)
    cases = om.CaseReader(str(path)).get_cases("driver")
    assert cases[5].success and cases[5].get_val("y")[0] == cases[4].get_val("y")[0]     # stale, not failed
    with pytest.warns(UnrecordedFailureWarning, match="CaseStatusDOEDriver"):
        fit_recorded_cases(path, ["x1", "x2"], ["y"], coding="physical")


def test_ccd_and_fit_reproduce_the_published_lag_damping_surface(tmp_path, monkeypatch):
    """Murugan & Ganguli (2005), Eq. (18) in coded variables (stability coding of digest 002, section 1.5), written
    out as an ExecComp of the physical variables: the rotatable 25-run CCD on the +-25 % bounds and a fit coded
    by those bounds return the published 15 coefficients to round-off."""
    coded = [f"(({name} - {float(c)!r})/{float(h)!r})"
             for name, c, h in zip(SEED_NAMES, SEED_BASELINE, STABILITY_HALF_RANGE)]
    model = om.ExecComp("J_s = " + quadratic_expression(SEED_STABILITY_SPACE["J_s"], coded))
    bounds = {name: (c - h, c + h) for name, c, h in zip(SEED_NAMES, SEED_BASELINE, STABILITY_HALF_RANGE)}
    path = record_doe(tmp_path, monkeypatch, model, bounds, ["J_s"], CentralCompositeGenerator(center_points=1))
    fit = fit_recorded_cases(path, SEED_NAMES, ["J_s"], coding="bounds")
    assert len(fit.used_cases) == 25 and not fit.skipped_cases
    np.testing.assert_allclose(fit["J_s"].coefficients, SEED_STABILITY_SPACE["J_s"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(fit["J_s"].center, SEED_BASELINE, rtol=1e-15)
    np.testing.assert_allclose(fit["J_s"].half_range, STABILITY_HALF_RANGE, rtol=1e-12)


def test_latin_hypercube_samples_also_determine_a_quadratic(tmp_path, monkeypatch):
    """OpenMDAO's LatinHypercubeGenerator (pyDOE, seeded) with 12 samples for the 6 terms of a two-factor
    quadratic: the fit returns FailingQuadratic's coefficients (no case fails) exactly."""
    generator = om.LatinHypercubeGenerator(samples=12, criterion="maximin", seed=4)
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)}, ["y"],
                      generator)
    fit = fit_recorded_cases(path, ["x1", "x2"], ["y"], coding="bounds")
    np.testing.assert_allclose(fit["y"].coefficients, FAILING_QUADRATIC, rtol=1e-10, atol=1e-12)


def test_bounds_in_other_units_are_converted_and_units_carry_into_the_component(tmp_path, monkeypatch):
    """area = length^2, length a design variable declared in cm on [0, 100] (the model in m): coded by its bounds,
    length = 0.5 + 0.5 z m and area = 0.25 + 0.5 z + 0.25 z^2 m^2 (expanded by hand); the component declares
    length in m and area in m**2, so 50 cm gives 0.25 m^2."""
    model = om.ExecComp("area = length**2", length={"units": "m"}, area={"units": "m**2"})
    monkeypatch.chdir(tmp_path)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("model", model, promotes=["*"])
    problem.model.add_design_var("length", lower=0.0, upper=100.0, units="cm")
    problem.model.add_objective("area")
    problem.driver = CaseStatusDOEDriver(CentralCompositeGenerator(center_points=1))
    problem.driver.add_recorder(om.SqliteRecorder("cases.sql"))
    problem.setup()
    problem.run_driver()
    problem.cleanup()
    surface = fit_recorded_cases(problem.get_outputs_dir() / "cases.sql", ["length"], ["area"])["area"]
    np.testing.assert_allclose([surface.center[0], surface.half_range[0]], [0.5, 0.5], rtol=1e-15)
    np.testing.assert_allclose(surface.coefficients, [0.25, 0.5, 0.25], rtol=1e-12)
    assert surface.input_units == {"length": "m"} and surface.units == "m**2"
    evaluation = om.Problem(reports=False)
    evaluation.model.add_subsystem("rs", ResponseSurfaceComp(surfaces=[surface]), promotes=["*"])
    evaluation.setup()
    evaluation.set_val("length", 50.0, units="cm")
    evaluation.run_model()
    assert evaluation.get_val("area", units="m**2")[0] == pytest.approx(0.25, rel=1e-12)


def test_response_surface_comp_partials():
    """Analytic partials dy/dx = (b + 2 B z)/h against complex step, with a vector input and two outputs."""
    rng = np.random.default_rng(5)
    first = QuadraticResponseSurface(rng.normal(size=10), [("a", 2), "b"], center=[1.0, -2.0, 30.0],
                                     half_range=[0.5, 2.0, 10.0], name="f")
    second = QuadraticResponseSurface(rng.normal(size=4), ["b", "c"], center=[30.0, 0.0], half_range=[10.0, 1.0],
                                      model="interaction", name="g")
    comp = ResponseSurfaceComp(surfaces=[first, second])
    check_partials(comp, {"a": rng.normal(size=2), "b": 25.0, "c": 0.3})


def test_slsqp_finds_the_analytic_optimum_of_a_fitted_quadratic(tmp_path, monkeypatch):
    """y = 5 + (x - x*)' A (x - x*) with A positive definite has its minimum y = 5 at x* = (1.3, 240); a CCD of
    ExecComp runs, the fit and ScipyOptimizeDriver (SLSQP) on ResponseSurfaceComp find it."""
    model = om.ExecComp("y = 5.0 + 2.0*(p - 1.3)**2 + 0.01*(p - 1.3)*(q - 240.0) + 0.0004*(q - 240.0)**2")
    path = record_doe(tmp_path, monkeypatch, model, {"p": (1.0, 3.0), "q": (100.0, 300.0)}, ["y"],
                      CentralCompositeGenerator(center_points=2))
    fit = fit_recorded_cases(path, ["p", "q"], ["y"])
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rs", ResponseSurfaceComp(surfaces=fit), promotes=["*"])
    problem.model.add_design_var("p", lower=1.0, upper=3.0)
    problem.model.add_design_var("q", lower=100.0, upper=300.0, ref=100.0)
    problem.model.add_objective("y")
    problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-12, disp=False)
    problem.setup()
    problem.run_driver()
    assert problem.get_val("p")[0] == pytest.approx(1.3, rel=1e-6)
    assert problem.get_val("q")[0] == pytest.approx(240.0, rel=1e-6)
    assert problem.get_val("y")[0] == pytest.approx(5.0, rel=1e-10)


def test_published_surfaces_at_the_baseline_give_their_intercepts():
    """Murugan & Ganguli (2005), Eqs. (15)-(21) at the Table 1 baseline (coded 0): the intercepts 0.2094, 3.2547,
    0.8693 (vibration space) and 0.61 (lag damping), 0.0713, 1.4804, 0.6657 (stability space)."""
    intercepts = {"vibration": (0.2094, 3.2547, 0.8693), "stability": (0.61, 0.0713, 1.4804, 0.6657)}
    for space, table, half_range in (("vibration", SEED_VIBRATION_SPACE, VIBRATION_HALF_RANGE),
                                     ("stability", SEED_STABILITY_SPACE, STABILITY_HALF_RANGE)):
        surfaces = seed_surfaces(table, half_range)
        values = [surfaces[name](SEED_BASELINE) for name in table]
        np.testing.assert_allclose(values, intercepts[space], rtol=1e-14)


def test_published_lag_damping_at_the_unconstrained_optimum():
    """Eq. (18) at the vertex z = (-1, 1, -1, -1), the seed's unconstrained optimum EI_y = 0.0081, EI_z = 0.0335,
    GJ = 0.0046, m = 0.75: summed by hand, 0.61 + 0.0983 + 0.125 + 0.0442 + 0.1858 + 0.0013 + 0.0163 + 0.045
    + 0.035 + 0.0337 + 0.0338 + 0.0092 + 0.0079 + 0.0117 - 0.0171 = 1.2401 (digest 002, section 8). The same
    surface recoded to physical variables gives the same value."""
    surface = seed_surfaces(SEED_STABILITY_SPACE, STABILITY_HALF_RANGE)["J_s"]
    vertex = SEED_BASELINE + STABILITY_HALF_RANGE * np.array([-1.0, 1.0, -1.0, -1.0])
    assert surface(vertex) == pytest.approx(1.2401, abs=1e-12)
    assert surface.recoded()(vertex) == pytest.approx(1.2401, abs=1e-11)


def optimise_seed_stability(c):
    """Maximise Eq. (18) within the +-25 % box (SLSQP from the baseline), subject to Eqs. (19)-(21) <= (1 + c)
    times their baseline values (Eq. 14), or unconstrained for c None."""
    surfaces = seed_surfaces(SEED_STABILITY_SPACE, STABILITY_HALF_RANGE)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("rs", ResponseSurfaceComp(surfaces=surfaces), promotes=["*"])
    for name, center, half in zip(SEED_NAMES, SEED_BASELINE, STABILITY_HALF_RANGE):
        problem.model.add_design_var(name, lower=center - half, upper=center + half, ref=half)
    problem.model.add_objective("J_s", scaler=-1.0)
    if c is not None:
        for name in ("J_v", "J_d1", "J_d2"):
            baseline = SEED_STABILITY_SPACE[name][0]
            problem.model.add_constraint(name, upper=(1.0 + c) * baseline, ref=baseline)
    problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-10, maxiter=200, disp=False)
    problem.setup()
    problem.run_driver()
    return np.array([problem.get_val(name)[0] for name in SEED_NAMES])


def test_slsqp_on_the_published_surfaces_finds_the_unconstrained_stability_optimum():
    """Murugan & Ganguli (2005), stability enhancement, unconstrained: EI_y = 0.0081, EI_z = 0.0335, GJ = 0.0046,
    m = 0.75, a vertex of the +-25 % box."""
    np.testing.assert_allclose(optimise_seed_stability(None), [0.0081, 0.0335, 0.0046125, 0.75], rtol=1e-8)


@pytest.mark.parametrize("c, published", [(0.10, [0.0081, 0.0335, 0.0050, 1.1728]),
                                          (0.15, [0.0081, 0.0335, 0.0049, 1.1616]),
                                          (0.20, [0.0081, 0.0335, 0.0048, 1.1508]),
                                          (0.25, [0.0081, 0.0335, 0.0047, 1.1405])])
def test_slsqp_on_the_published_surfaces_reproduces_table_5(c, published):
    """Murugan & Ganguli (2005), Table 5 optimal [EI_y, EI_z, GJ, m] for c = 10-25 %, printed to 4 decimals: GJ
    within half a printed digit (5e-5) and m within 2e-4 (digest 002, section 8.2). The c = 5 % row is left out:
    it is slightly infeasible for the printed surfaces (J_d2 +6.8 %, digest section 5.2)."""
    found = optimise_seed_stability(c)
    assert found[:2] == pytest.approx(published[:2], abs=1e-6)
    assert found[2] == pytest.approx(published[2], abs=5e-5)
    assert found[3] == pytest.approx(published[3], abs=2e-4)


def test_coefficient_table_has_the_seed_layout():
    """Columns in the order of the seed's Eqs. (15)-(21): b0, b1-b4, b12, b13, b14, b23, b24, b34, b11-b44."""
    table = coefficient_table(seed_surfaces(SEED_STABILITY_SPACE, STABILITY_HALF_RANGE).values())
    header = table.splitlines()[0]
    assert header == ("| response | b0 | b1 | b2 | b3 | b4 | b12 | b13 | b14 | b23 | b24 | b34 | b11 | b22 | b33 "
                      "| b44 |")
    assert table.splitlines()[2].startswith("| J_s | 0.61 | -0.0983 | 0.125 |")


def test_bad_input_gives_clear_errors(tmp_path, monkeypatch):
    coded = central_composite_design(4, center_points=1)
    with pytest.raises(ValueError, match="10 usable cases are too few for the 15 terms"):
        fit_response_surface(coded[:10], np.ones(10), SEED_NAMES)
    with pytest.raises(ValueError, match="has 15 coefficients, got shape"):
        QuadraticResponseSurface(np.zeros(14), SEED_NAMES)
    with pytest.raises(ValueError, match="x and y must be finite"):
        fit_response_surface(coded, np.full(25, np.nan), SEED_NAMES)
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)}, ["y"],
                      CentralCompositeGenerator(center_points=1))
    with pytest.raises(ValueError, match=r"'x3' is not recorded in the 'driver' cases; recorded variables: "
                                         r"\['x1', 'x2', 'y'\]"):
        fit_recorded_cases(path, ["x1", "x3"], ["y"])
    with pytest.raises(ValueError, match="input 'y' is not a design variable of the recording"):
        fit_recorded_cases(path, ["y"], ["x1"], coding="bounds")
    with pytest.raises(ValueError, match="the recording has no 'problem' cases"):
        fit_recorded_cases(path, ["x1", "x2"], ["y"], case_source="problem")
    with pytest.raises(ValueError, match="variables named more than once among inputs and responses: \\['y'\\]"):
        fit_recorded_cases(path, ["x1", "y"], ["y"])
    with pytest.raises(FileNotFoundError, match="does not exist"):
        fit_recorded_cases(tmp_path / "missing.sql", ["x1"], ["y"])
    problem = om.Problem(reports=False)
    surface = QuadraticResponseSurface(np.zeros(3), ["x"], name="g[0]")
    problem.model.add_subsystem("rs", ResponseSurfaceComp(surfaces=[surface]))
    with pytest.raises(ValueError, match="output name 'g\\[0\\]' is not a valid variable name"):
        problem.setup()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit_recorded_cases(path, ["x1", "x2"], ["y"])       # nothing skipped: no warning


def test_too_few_successful_cases_is_a_clear_error(tmp_path, monkeypatch):
    """Six of the nine runs of a two-factor CCD fail (x1 > -0.5): three cases cannot determine six terms."""
    path = record_doe(tmp_path, monkeypatch, FailingQuadratic(fail_above=-0.5), {"x1": (-1.0, 1.0), "x2": (-1.0, 1.0)},
                      ["y"], CentralCompositeGenerator(center_points=1))
    with pytest.warns(SkippedCaseWarning, match="6 of 9 recorded cases skipped"):
        with pytest.raises(ValueError, match="response surface 'y': 3 usable cases are too few for the 6 terms"):
            fit_recorded_cases(path, ["x1", "x2"], ["y"])
