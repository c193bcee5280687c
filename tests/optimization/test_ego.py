"""EGO driver (seed 003's kriging + expected-improvement step and gradient polish): the published global minima of
standard multimodal test functions within a stated budget, the EI and probability-of-feasibility closed forms
against hand computations and SMT's own EI, constraints, failed runs, recording, reproducibility, bad input."""

import math
import re

import numpy as np
import openmdao.api as om
import pytest
from openmdao.core.analysis_error import AnalysisError
from smt.applications import EGO

from mdo_rotor.components.surrogates.smt_adapter import SMTSurrogate
from mdo_rotor.optimization.ego import (EGODriver, InfillCriterion, expected_improvement, leave_one_out_errors,
                                        probability_of_feasibility)

from active_inequality import quadratic_with_inequalities, reported_violation

BRANIN = "y = (x2 - 5.1/(4*pi**2)*x1**2 + 5/pi*x1 - 6)**2 + 10*(1 - 1/(8*pi))*cos(x1) + 10"
# Branin-Hoo on [-5, 10] x [0, 15]: three global minima f* = 0.397887 (Dixon & Szego, Towards Global Optimisation 2,
# North-Holland 1978; also a test case of Jones, Schonlau & Welch, J. Global Optim. 13, 1998). Exactly 5/(4 pi): at
# (pi, 2.275) the square vanishes and 10 (1 - 1/(8 pi)) cos(pi) + 10 = 10/(8 pi).
BRANIN_MIN = 5.0 / (4.0 * np.pi)
BRANIN_MINIMIZERS = np.array([[-np.pi, 12.275], [np.pi, 2.275], [9.42478, 2.475]])
# Six-hump camel back on [-3, 3] x [-2, 2]: f* = -1.0316 at (0.0898, -0.7126) and (-0.0898, 0.7126)
# (Dixon & Szego 1978; Molga & Smutnicki, "Test functions for optimization needs", 2005); to eight digits
# -1.0316285, the value at the stationary point (0.08984201, -0.71265640)
CAMEL_MIN = -1.0316285
CAMEL_MINIMIZERS = np.array([[0.0898, -0.7126], [-0.0898, 0.7126]])
# Forrester function (6x - 2)^2 sin(12x - 4) on [0, 1]: global minimum -6.02074 at x = 0.75725 (Forrester, Sobester &
# Keane, Engineering Design via Surrogate Modelling, Wiley 2008), a local one near x = 0.143
FORRESTER_MIN, FORRESTER_ARGMIN = -6.020740, 0.757249
BUDGET_2D = {"n_initial": 10, "max_infill": 30}            # at most 40 true runs before the polish


def phi(z):
    """Standard normal density, by hand."""
    return math.exp(-0.5 * z * z) / math.sqrt(2.0 * math.pi)


def big_phi(z):
    """Standard normal distribution function, by hand (erf)."""
    return 0.5 * (1.0 + math.erf(z / math.sqrt(2.0)))


def problem_2d(expression, box, seed=0, constraint=None, **options):
    """Problem with design variables x1, x2 in ``box`` ((lo1, hi1), (lo2, hi2)) and objective ``expression``."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp(expression), promotes=["*"])
    if constraint is not None:
        problem.model.add_subsystem("g", om.ExecComp(constraint[0]), promotes=["*"])
        problem.model.add_constraint("g", **constraint[1])
    for name, (lower, upper) in zip(("x1", "x2"), box):
        problem.model.add_design_var(name, lower=lower, upper=upper)
    problem.model.add_objective("y")
    problem.driver = EGODriver(seed=seed, **options)
    problem.setup()
    return problem


def branin_problem(seed=0, **options):
    return problem_2d(BRANIN, ((-5.0, 10.0), (0.0, 15.0)), seed, **{**BUDGET_2D, **options})


def nearest_distance(entry, minimizers):
    return float(np.min(np.linalg.norm(minimizers - np.array([entry.x["x1"][0], entry.x["x2"][0]]), axis=1)))


class Forrester(om.ExplicitComponent):
    """Forrester et al. (2008) 1-D test function; raises AnalysisError below ``fail_below`` and above
    ``fail_above``."""

    def initialize(self):
        self.options.declare("fail_below", default=-1.0)
        self.options.declare("fail_above", default=2.0)

    def setup(self):
        self.add_input("x", val=0.5)
        self.add_output("f")
        self.declare_partials("f", "x")

    def compute(self, inputs, outputs):
        x = inputs["x"]
        if not self.options["fail_below"] <= x[0] <= self.options["fail_above"]:
            raise AnalysisError(f"no solution at x = {x[0]:.4f}")
        outputs["f"] = (6 * x - 2) ** 2 * np.sin(12 * x - 4)

    def compute_partials(self, inputs, partials):
        x = inputs["x"]
        partials["f", "x"] = 12 * (6 * x - 2) * np.sin(12 * x - 4) + 12 * (6 * x - 2) ** 2 * np.cos(12 * x - 4)


def forrester_problem(seed=0, fail_below=-1.0, fail_above=2.0, scaler=None, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("forrester", Forrester(fail_below=fail_below, fail_above=fail_above), promotes=["*"])
    problem.model.add_design_var("x", lower=0.0, upper=1.0)
    if scaler is None:
        problem.model.add_objective("f")
    else:                                    # maximise -f through a negative scaler
        problem.model.add_subsystem("negate", om.ExecComp("h = -f"), promotes=["*"])
        problem.model.add_objective("h", scaler=scaler)
    problem.driver = EGODriver(seed=seed, **{"n_initial": 5, "max_infill": 15, **options})
    problem.setup()
    return problem


@pytest.fixture(scope="module")
def branin_run(tmp_path_factory):
    """One recorded EGO run on Branin with the 40-evaluation budget (seed 0)."""
    directory = tmp_path_factory.mktemp("ego_branin")
    problem = branin_problem(seed=0)
    problem.driver.add_recorder(om.SqliteRecorder(str(directory / "cases.sql")))
    problem.run_driver()
    problem.cleanup()
    return problem, om.CaseReader(str(directory / "cases.sql"))


# -- closed forms ----------------------------------------------------------------------------------------------


def test_expected_improvement_matches_hand_computation():
    """EI = (f_min - y) Phi(z) + s phi(z), z = (f_min - y)/s (Jones et al. 1998), by hand:
    y = 1, s = 1, f_min = 0: z = -1, EI = -Phi(-1) + phi(1) = -0.158655 + 0.241971 = 0.083315;
    y = 0, s = 2, f_min = 1: z = 0.5, EI = Phi(0.5) + 2 phi(0.5) = 0.691462 + 0.704131 = 1.395593.
    With s = 0 the improvement is certain: max(f_min - y, 0). The slopes are dEI/dy = -Phi(z), dEI/ds = phi(z)."""
    ei, d_mean, d_std = expected_improvement([1.0, 0.0], [1.0, 2.0], 0.0)
    assert ei[0] == pytest.approx(-big_phi(-1.0) + phi(1.0), rel=1e-12)
    assert ei[0] == pytest.approx(0.083315, abs=1e-6)
    ei, d_mean, d_std = expected_improvement(0.0, 2.0, 1.0)
    assert ei == pytest.approx(big_phi(0.5) + 2.0 * phi(0.5), rel=1e-12)
    assert ei == pytest.approx(1.395593, abs=1e-6)
    assert d_mean == pytest.approx(-big_phi(0.5), rel=1e-12) and d_std == pytest.approx(phi(0.5), rel=1e-12)
    ei, _, d_std = expected_improvement([-1.0, 1.0], [0.0, 0.0], 0.0)
    np.testing.assert_array_equal(ei, [1.0, 0.0])
    np.testing.assert_array_equal(d_std, [0.0, 0.0])


def test_probability_of_feasibility_matches_hand_computation():
    """P[-1 <= G <= 1] for G ~ N(0, 1) is Phi(1) - Phi(-1) = 0.682689; P[G <= 0] = 1/2; one-sided lower
    P[G >= 1] for N(0, 2^2) = 1 - Phi(0.5) = 0.308538; deterministic (s = 0): 1 inside, 0 outside."""
    pf, _, _ = probability_of_feasibility([0.0, 0.0, 0.0], [1.0, 1.0, 2.0], [-1.0, -np.inf, 1.0], [1.0, 0.0, np.inf])
    np.testing.assert_allclose(pf, [big_phi(1.0) - big_phi(-1.0), 0.5, 1.0 - big_phi(0.5)], rtol=1e-12)
    assert pf[0] == pytest.approx(0.682689, abs=1e-6)
    pf, _, _ = probability_of_feasibility([0.5, 2.0], [0.0, 0.0], 0.0, 1.0)
    np.testing.assert_array_equal(pf, [1.0, 0.0])
    # slopes of Phi((u - m)/s) - Phi((l - m)/s): d/dm = (phi(z_l) - phi(z_u))/s, d/ds = (z_l phi(z_l) - z_u phi(z_u))/s
    _, d_mean, d_std = probability_of_feasibility(0.3, 1.5, -1.0, 1.0)
    z_l, z_u = (-1.0 - 0.3) / 1.5, (1.0 - 0.3) / 1.5
    assert d_mean == pytest.approx((phi(z_l) - phi(z_u)) / 1.5, rel=1e-12)
    assert d_std == pytest.approx((z_l * phi(z_l) - z_u * phi(z_u)) / 1.5, rel=1e-12)


def test_expected_improvement_of_a_kriging_matches_smt_ego():
    """The criterion of a fitted kriging agrees with SMT's independent implementation (smt.applications.EGO.EI,
    f_min = least training value) on the Forrester function's 5-point sample."""
    x = np.linspace(0.05, 0.95, 5)[:, None]
    y = ((6 * x - 2) ** 2 * np.sin(12 * x - 4)).ravel()
    surrogate = SMTSurrogate("KRG")
    surrogate.train(x, y)
    smt_ego = EGO(n_iter=1)
    smt_ego.gpr = surrogate.trained_models[0]
    points = np.linspace(0.0, 1.0, 41)[:, None]
    ours = InfillCriterion(surrogate, float(y.min()))(points)
    assert ours.max() > 0.1                                      # a non-trivial comparison
    np.testing.assert_allclose(ours, smt_ego.EI(points).ravel(), rtol=1e-10, atol=1e-14)


def test_infill_criterion_gradient_matches_central_differences():
    """The analytic gradient of EI x PF that drives L-BFGS-B against central differences of the criterion, at
    points where both factors are informative (EI > 0, 0 < PF < 1)."""
    rng = np.random.default_rng(2)
    u = rng.random((10, 2))
    objective, constraint = SMTSurrogate("KRG"), SMTSurrogate("KRG")
    objective.train(u, np.sin(5 * u[:, 0]) + np.cos(4 * u[:, 1]))
    constraint.train(u, np.cos(6 * u[:, 0]) + np.sin(5 * u[:, 1]))
    criterion = InfillCriterion(objective, 0.0, [(constraint, -0.5, 0.8)])
    step, checked = 1e-6, 0
    for point in rng.random((6, 2)):
        value, gradient = criterion(point[None, :], gradient=True)
        if value[0] < 1e-6:
            continue
        central = [(criterion((point + step * e)[None, :]) - criterion((point - step * e)[None, :]))[0] / (2 * step)
                   for e in np.eye(2)]
        np.testing.assert_allclose(gradient[0], central, rtol=1e-5, atol=1e-7 * value[0])
        checked += 1
    assert checked >= 3


def test_leave_one_out_errors_vanish_for_a_function_in_the_trend():
    """Kriging with a linear trend reproduces a plane from any subset of points, so every leave-one-out error is
    zero; with the default constant trend the errors of a plane are not zero (a check that the point is left out)."""
    rng = np.random.default_rng(4)
    x = rng.random((10, 2))
    y = 3.0 * x[:, 0] - 2.0 * x[:, 1] + 1.0
    np.testing.assert_allclose(leave_one_out_errors(x, y, {"poly": "linear"}), 0.0, atol=1e-8)
    assert np.max(np.abs(leave_one_out_errors(x, y))) > 1e-6
    with pytest.raises(ValueError, match="n >= 3"):
        leave_one_out_errors(x[:2], y[:2])


# -- global minima within the budget ---------------------------------------------------------------------------


def test_branin_global_minimum_within_40_evaluations(branin_run):
    """EGO alone (<= 40 true runs: 10 LHS + at most 30 infills) lands in a global basin of Branin, within 0.025 of
    f* = 5/(4 pi) = 0.397887 (0.01 % of the function's range on the box, 0.4 .. 308) and 0.1 of a minimiser; the
    SLSQP polish then reaches f* to 1e-8 and a minimiser to 1e-3 (Dixon & Szego 1978)."""
    problem, _ = branin_run
    history = problem.driver.history
    assert len(history.in_phase("initial")) == 10
    assert len(history.in_phase("initial", "infill")) <= 40
    ego_best = history.surrogate_best
    assert ego_best.objective - BRANIN_MIN < 0.025
    assert nearest_distance(ego_best, BRANIN_MINIMIZERS) < 0.1
    assert history.best.objective == pytest.approx(BRANIN_MIN, abs=1e-8)
    assert nearest_distance(history.best, BRANIN_MINIMIZERS) < 1e-3
    assert problem.get_val("y")[0] == pytest.approx(history.best.objective, rel=1e-12)    # model left at the best
    assert problem.driver.result.success


def test_branin_history_validation_and_stop(branin_run):
    """Per evaluation: point, objective, criterion (infills only), and a best-so-far that is the running minimum;
    the stop is stated; leave-one-out validation of the final kriging over all EGO points is reported."""
    problem, _ = branin_run
    history = problem.driver.history
    objectives = np.array([entry.objective for entry in history.evaluations])
    np.testing.assert_array_equal([entry.best_objective for entry in history.evaluations],
                                  np.minimum.accumulate(objectives))
    infills = history.in_phase("infill")
    assert infills and all(entry.expected_improvement > 0 for entry in infills)
    assert all(np.isnan(entry.expected_improvement) for entry in history.in_phase("initial", "polish"))
    assert re.match(r"(ei_rtol|max_infill|x_tol): ", history.stop_reason)
    validation = history.validation
    assert validation.num_points == len(history.in_phase("initial", "infill"))
    assert validation.data_range == pytest.approx(np.ptp(objectives[: validation.num_points]), rel=1e-12)
    assert 0.0 < validation.relative_rmse < 0.05 and validation.max_abs_error >= validation.rmse
    assert "leave-one-out" in history.summary() and "polished best: objective 0.39788" in history.summary()


def test_branin_runs_are_recorded_with_criterion_and_best(branin_run):
    """Every true run is a driver case named by its phase; an infill's msg carries its criterion and the best so
    far, equal to the history's."""
    problem, reader = branin_run
    history = problem.driver.history
    cases = reader.get_cases("driver")
    assert len(cases) == len(history.evaluations)
    for case, entry in zip(cases, history.evaluations):
        assert case.name.endswith(f"EGODriver_{entry.phase}|{entry.index}") and case.success
        assert case.get_val("y")[0] == pytest.approx(entry.objective, rel=1e-12)
        if entry.phase == "infill":
            values = dict(item.split("=") for item in case.msg.split("; "))
            assert float(values["expected_improvement"]) == pytest.approx(entry.expected_improvement, rel=1e-5)
            assert float(values["best_objective"]) == pytest.approx(entry.best_objective, rel=1e-9)


def test_six_hump_camel_global_minimum_within_40_evaluations():
    """Six-hump camel back (six local minima, two global, f* = -1.0316; Dixon & Szego 1978): EGO within 0.02 of
    f* and 0.05 of a global minimiser in <= 40 runs; polished to f* within 1e-6."""
    problem = problem_2d("y = (4 - 2.1*x1**2 + x1**4/3)*x1**2 + x1*x2 + (-4 + 4*x2**2)*x2**2",
                         ((-3.0, 3.0), (-2.0, 2.0)), seed=1, **BUDGET_2D)
    problem.run_driver()
    history = problem.driver.history
    assert len(history.in_phase("initial", "infill")) <= 40
    assert history.surrogate_best.objective - CAMEL_MIN < 0.02
    assert nearest_distance(history.surrogate_best, CAMEL_MINIMIZERS) < 0.05
    assert history.best.objective == pytest.approx(CAMEL_MIN, abs=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(10))
def test_branin_global_minimum_for_ten_seeds(seed):
    """Robustness of the budget claim: every seed's EGO (<= 40 runs) is within 0.05 of f* and 0.2 of a minimiser,
    and the polish reaches f* to 1e-6."""
    problem = branin_problem(seed=seed)
    problem.run_driver()
    history = problem.driver.history
    assert len(history.in_phase("initial", "infill")) <= 40
    assert history.surrogate_best.objective - BRANIN_MIN < 0.05
    assert nearest_distance(history.surrogate_best, BRANIN_MINIMIZERS) < 0.2
    assert history.best.objective == pytest.approx(BRANIN_MIN, abs=1e-6)


# -- constraints, failures, scaling, reproducibility ---------------------------------------------------------------


def test_constrained_optimum_by_probability_of_feasibility():
    """min -(x1 + x2) s.t. x1^2 + x2^2 <= 2 on [0, 2]^2: the optimum is (1, 1), f = -2 (Lagrange: the gradient
    (1, 1) is normal to the circle there). EGO's best point is feasible and within 0.1 of f*; the polish reaches it."""
    problem = problem_2d("y = -(x1 + x2)", ((0.0, 2.0), (0.0, 2.0)), seed=0,
                         constraint=("g = x1**2 + x2**2", {"upper": 2.0}), n_initial=8, max_infill=15)
    problem.run_driver()
    history = problem.driver.history
    ego_best = history.surrogate_best
    assert ego_best.feasible and ego_best.driver_constraints[0] <= 2.0 + 1e-6
    assert ego_best.objective < -2.0 + 0.1
    assert history.best.objective == pytest.approx(-2.0, abs=1e-6)
    np.testing.assert_allclose([history.best.x["x1"][0], history.best.x["x2"][0]], [1.0, 1.0], atol=1e-4)
    assert any(not entry.feasible for entry in history.evaluations)          # the constraint was exercised


def small_budget_ego():
    """A small budget: on the active-inequality problem the polish, not the kriging, finds the optimum."""
    return EGODriver(seed=0, n_initial=6, max_infill=2, n_ei_starts=1, n_ei_candidates=200, validate=False)


@pytest.mark.filterwarnings("ignore:.*Coloring was deactivated")
def test_active_inequality_optimum_is_feasible():
    """min x1^2 + x2^2 s.t. x1 + x2 >= 1. KKT: 2 x_i = mu, x1 + x2 = 1, so x1 = x2 = 1/2, mu = 1
    (active), f = 1/2. The best sampled point is feasible; the polish reaches the optimum on the
    constraint, within the driver's constraint tolerance."""
    problem = quadratic_with_inequalities(small_budget_ego())
    result = problem.run_driver()
    assert result.success, problem.driver.message
    assert problem.driver.history.surrogate_best.feasible
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([0.5, 0.5], abs=1e-6)
    assert problem.get_val("f")[0] == pytest.approx(0.5, abs=1e-6)
    assert problem.get_val("g")[0] >= 1.0 - problem.driver.options["constraint_tol"]


@pytest.mark.filterwarnings("ignore:.*Coloring was deactivated")
def test_infeasible_inequalities_report_the_least_violation():
    """x1 + x2 >= 1 and x1 + x2 <= 0.5 exclude each other: at any point one of them is violated
    by at least (1 - 0.5)/2 = 0.25. No run is feasible; the run fails, the model is left at the
    run of least largest violation, and the message names the constraint and the violation."""
    problem = quadratic_with_inequalities(small_budget_ego(), upper_on_sum=0.5)
    result = problem.run_driver()
    message = problem.driver.message
    assert not result.success and result.exit_status == "FAIL"
    assert problem.driver.history.best is None and "no feasible run" in message
    violation = reported_violation(message)
    assert violation >= 0.25
    s = problem.get_val("g")[0]
    assert violation == pytest.approx(max(1.0 - s, s - 0.5), rel=1e-2)


def test_failed_runs_are_recorded_and_avoided(tmp_path):
    """Runs raising AnalysisError (x < 0.1) are recorded with success = 0 and their message, left out of the fits
    (a success-indicator kriging steers the infill away), and the Forrester minimum -6.02074 at x = 0.75725
    (Forrester et al. 2008) is still found."""
    problem = forrester_problem(seed=0, fail_below=0.1, n_initial=6)
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cases.sql")))
    problem.run_driver()
    problem.cleanup()
    history = problem.driver.history
    failed = [entry for entry in history.evaluations if not entry.success]
    assert failed and all(entry.x["x"][0] < 0.1 and np.isnan(entry.objective) for entry in failed)
    assert history.num_failed == len(failed)
    cases = om.CaseReader(str(tmp_path / "cases.sql")).get_cases("driver")
    assert [case.success for case in cases] == [entry.success for entry in history.evaluations]
    assert all("no solution at x" in case.msg for case in cases if not case.success)
    assert history.surrogate_best.objective - FORRESTER_MIN < 0.01
    assert history.best.objective == pytest.approx(FORRESTER_MIN, abs=1e-5)
    assert history.best.x["x"][0] == pytest.approx(FORRESTER_ARGMIN, abs=1e-4)


def test_too_few_successful_runs_to_fit_is_a_failure():
    """Runs fail above x = 1/3, so exactly one of a Latin hypercube of 3 points on [0, 1] (one
    in each third) succeeds, fewer than the 2 a 1-D kriging needs: the run stops and fails, even
    with a successful (unconstrained, so feasible) run in hand."""
    problem = forrester_problem(seed=0, fail_above=1.0 / 3.0, n_initial=3)
    result = problem.run_driver()
    assert problem.driver.history.num_failed == 2 and problem.driver.history.best is not None
    assert not result.success
    assert problem.driver.message.startswith("too few successful evaluations: 1 of 3")


def test_polish_restarts_in_a_box_excluding_a_failed_run():
    """With runs failing above x = 0.9, SLSQP's first step from the EGO best (seed 1) lands on the bound x = 1 and
    fails; the polish restarts from the best polish point in a box that excludes the failed point, and reaches the
    Forrester minimum -6.02074 at x = 0.75725."""
    problem = forrester_problem(seed=1, fail_above=0.9)
    problem.run_driver()
    history = problem.driver.history
    polish = history.in_phase("polish")
    failed = [entry for entry in polish if not entry.success]
    assert failed and all(entry.x["x"][0] > 0.9 for entry in failed)
    assert "restart in a box of half-width" in history.polish_messages[0]
    assert history.polish_messages[-1].startswith("SLSQP: Optimization terminated successfully")
    assert history.best.objective == pytest.approx(FORRESTER_MIN, abs=1e-5)
    assert history.best.x["x"][0] == pytest.approx(FORRESTER_ARGMIN, abs=1e-4)


def test_negative_scaler_maximises():
    """scaler = -1 on h = -f maximises h, i.e. minimises the Forrester function: max h = 6.02074."""
    problem = forrester_problem(seed=0, scaler=-1.0)
    problem.run_driver()
    assert problem.driver.history.best.objective == pytest.approx(-FORRESTER_MIN, abs=1e-5)


def test_same_seed_reproduces_the_run_and_another_seed_does_not():
    """The LHS, kriging fits and infill starts are seeded: two runs with one seed are identical point for point."""
    runs = []
    for seed in (5, 5, 6):
        problem = forrester_problem(seed=seed, max_infill=4, polish=False)
        problem.run_driver()
        runs.append(problem.driver.history.evaluations)
    assert len(runs[0]) == len(runs[1])
    for first, second in zip(runs[0], runs[1]):
        np.testing.assert_array_equal(first.unit_x, second.unit_x)
        assert first.objective == second.objective
    assert not np.array_equal(runs[0][0].unit_x, runs[2][0].unit_x)


# -- bad input -------------------------------------------------------------------------------------------------


def test_bad_problems_are_refused_with_the_cause():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp("y = x**2"), promotes=["*"])
    problem.model.add_design_var("x", lower=-1.0)
    problem.model.add_objective("y")
    problem.driver = EGODriver()
    with pytest.raises(RuntimeError, match="design variable 'x' needs a finite upper bound"):
        problem.setup()
        problem.final_setup()

    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp(["y = x**2", "z = x"]), promotes=["*"])
    problem.model.add_design_var("x", lower=-1.0, upper=1.0)
    problem.model.add_objective("y")
    problem.model.add_constraint("z", equals=0.5)
    problem.driver = EGODriver()
    with pytest.raises(RuntimeError, match="equality constraints \\['z'\\] are not supported"):
        problem.setup()
        problem.final_setup()

    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp(["y = x**2", "z = x"]), promotes=["*"])
    problem.model.add_design_var("x", lower=-1.0, upper=1.0)
    problem.model.add_objective("y")
    problem.model.add_objective("z")
    problem.driver = EGODriver()
    with pytest.raises(RuntimeError, match="EGO minimises one objective"):
        problem.setup()
        problem.final_setup()

    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp("y = x1**2 + x2"), promotes=["*"])
    problem.model.add_design_var("x1", lower=0.0, upper=0.0)
    problem.model.add_design_var("x2", lower=0.0, upper=1.0)
    problem.model.add_objective("y")
    problem.driver = EGODriver()
    with pytest.raises(RuntimeError, match="design variable 'x1' has equal lower and upper bounds"):
        problem.setup()
        problem.final_setup()


def test_too_small_initial_sample_and_bad_options_are_refused():
    problem = branin_problem(n_initial=2)
    with pytest.raises(ValueError, match="n_initial = 2 is too small.*2 design-variable components needs at least 3"):
        problem.run_driver()
    with pytest.raises(ValueError, match="ei_rtol"):
        EGODriver(ei_rtol=-1.0)
    with pytest.raises(ValueError, match="lhs_criterion"):
        EGODriver(lhs_criterion="random")
    with pytest.raises(ValueError, match="needs f_min or at least one bounded kriging"):
        InfillCriterion(SMTSurrogate("KRG"), None, [])
    with pytest.raises(ValueError, match="standard deviation must be non-negative"):
        expected_improvement(0.0, -1.0, 0.0)
    with pytest.raises(ValueError, match="lower bound 1.0 exceeds upper bound 0.0"):
        probability_of_feasibility(0.0, 1.0, 1.0, 0.0)
