"""Multiobjective formulations of seed 001, ch. III (global criterion, Min Sum-beta, K-S envelope)
against closed-form results: the Kreisselmeier-Steinhauser bounds, and the Pareto front of a convex
two-objective problem with two linear constraints.

Analytic problem (all tests): minimize f1 = x^2 + y^2 and f2 = (x - 1)^2 + (y - 1)^2 subject to
x + y >= 0.5 and y <= 0.6. Both objectives are convex and the constraints linear, so the Pareto set is
the set of minimizers of w f1 + (1 - w) f2, w in [0, 1]. Without constraints that minimizer is
x = y = s = 1 - w; with them (derivation in the module helpers below):

- s in [0.25, 0.6]: x = y = s, F = (2 s^2, 2 (1 - s)^2) (no constraint active);
- s in [0.6, 1]: y = 0.6 (active), x = s, F = (s^2 + 0.36, (1 - s)^2 + 0.16);
- the ends are the individual optima: min f1 = 0.125 at (0.25, 0.25) (x + y = 0.5 active, by symmetry)
  and min f2 = 0.16 at (1, 0.6) (y = 0.6 active).
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.core.driver import Driver
from openmdao.utils.assert_utils import assert_check_partials, assert_check_totals

from mdo_rotor.optimization.multiobjective import (BetaSettings, Constraint, KSEnvelope, Objective,
                                                   global_criterion, ks_envelope, min_sum_beta, run_global_criterion,
                                                   run_ks_cycles, switch_rho_when_feasible)

SUM_LOWER, Y_UPPER = 0.5, 0.6
CONSTRAINTS = (Constraint("xy_sum", lower=SUM_LOWER), Constraint("y_value", upper=Y_UPPER))
F1_IDEAL, F2_IDEAL = 0.125, 0.16                       # closed form, see the module docstring
IDEAL_DESIGNS = ((0.25, 0.25), (1.0, 0.6))


def front_f2(f1):
    """f2 on the analytic Pareto front as a function of f1 (module docstring)."""
    if f1 <= 2.0 * Y_UPPER**2:                          # diagonal branch, s = sqrt(f1 / 2)
        s = np.sqrt(f1 / 2.0)
        assert s >= 0.25 - 1e-9, "f1 below the individual optimum"
        return 2.0 * (1.0 - s) ** 2
    s = np.sqrt(f1 - Y_UPPER**2)                        # y = 0.6 branch
    return (1.0 - s) ** 2 + (1.0 - Y_UPPER) ** 2


def distance_to_pareto_set(x, y):
    """Euclidean distance from (x, y) to the Pareto set: the segments (0.25, 0.25)-(0.6, 0.6) and
    (0.6, 0.6)-(1, 0.6)."""
    point = np.array([x, y])
    distances = []
    for a, b in (((0.25, 0.25), (0.6, 0.6)), ((0.6, 0.6), (1.0, 0.6))):
        a, b = np.array(a), np.array(b)
        t = np.clip((point - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
        distances.append(np.linalg.norm(point - (a + t * (b - a))))
    return min(distances)


def assert_on_front(design, objectives, tol):
    x, y = design["x"][0], design["y"][0]
    f1, f2 = objectives
    assert f1 == pytest.approx(x**2 + y**2, abs=1e-12) and f2 == pytest.approx((x - 1) ** 2 + (y - 1) ** 2, abs=1e-12)
    assert distance_to_pareto_set(x, y) < tol, f"({x}, {y}) is off the Pareto set"
    assert f2 == pytest.approx(front_f2(f1), abs=tol), f"F = ({f1}, {f2}) is off the Pareto front"


def analytic_problem(x0=0.9, y0=0.0):
    """The two-objective problem; ``f2_negated = -f2`` is for maximization tests."""
    problem = om.Problem(reports=False)
    model = problem.model
    design = model.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
    design.add_output("x", x0)
    design.add_output("y", y0)
    model.add_subsystem("functions", om.ExecComp(["f1 = x**2 + y**2", "f2 = (x - 1)**2 + (y - 1)**2",
                                                  "f2_negated = -((x - 1)**2 + (y - 1)**2)", "xy_sum = x + y",
                                                  "y_value = y"]), promotes=["*"])
    model.add_design_var("x", lower=-1.0, upper=2.0)
    model.add_design_var("y", lower=-1.0, upper=2.0)
    problem.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-12, maxiter=300, disp=False)
    return problem


# -- K-S envelope (Eqs. 5-6) -------------------------------------------------------------------------

@pytest.mark.parametrize("rho", [0.5, 5.0, 50.0, 200.0, 500.0])
@pytest.mark.parametrize("width", [1, 2, 23])
def test_ks_comp_bounds_vectorized(rho, width):
    """Kreisselmeier & Steinhauser (IFAC CAD of control systems, 1979): max g <= KS <= max g + ln(M)/rho,
    the upper bound attained when all M entries are equal. Eq. 6 is om.KSComp's function, run here on
    400 random vectors at once."""
    rng = np.random.default_rng(0)
    g = rng.normal(scale=2.0, size=(400, width))
    g[0] = 0.3                                           # all equal: KS = 0.3 + ln(M)/rho exactly
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("ks", om.KSComp(width=width, vec_size=g.shape[0], rho=rho))
    problem.setup()
    problem.set_val("ks.g", g)
    problem.run_model()
    ks, g_max = problem.get_val("ks.KS").ravel(), g.max(axis=1)
    assert np.all(ks >= g_max - 1e-12)
    assert np.all(ks <= g_max + np.log(width) / rho + 1e-12)
    assert ks[0] == pytest.approx(0.3 + np.log(width) / rho, rel=1e-12)


def test_envelope_terms_and_bounds_at_random_points():
    """The envelope's entries are Eq. 5 evaluated by hand (normalised constraints 1 - (x+y)/0.5 and
    y/0.6 - 1, then F_k/F_k0 - 1 - g_max), and its value obeys the K-S bounds for each draw-down factor
    set after setup."""
    problem = analytic_problem()
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS, rho=200.0)
    problem.setup()
    rng = np.random.default_rng(1)
    reference, g_max = np.array([0.7, 1.3]), -0.05
    for rho in (1.0, 20.0, 200.0, 500.0):
        envelope.set_rho(rho)
        for x, y in rng.uniform(-0.8, 1.8, size=(10, 2)):
            problem.set_val("x", x)
            problem.set_val("y", y)
            problem.set_val(f"{envelope.path}.objective_reference", reference)
            problem.set_val(f"{envelope.path}.max_constraint", g_max)
            problem.run_model()
            f1, f2 = x**2 + y**2, (x - 1) ** 2 + (y - 1) ** 2
            expected = [1.0 - (x + y) / SUM_LOWER, y / Y_UPPER - 1.0,
                        f1 / reference[0] - 1.0 - g_max, f2 / reference[1] - 1.0 - g_max]
            terms = envelope.envelope_terms(problem)
            assert terms == pytest.approx(expected, rel=1e-12, abs=1e-12)
            assert max(terms) <= envelope.value(problem) <= max(terms) + np.log(4) / rho + 1e-12
            assert envelope.compose(terms)[0] == pytest.approx(envelope.value(problem), rel=1e-12)


def test_update_normalisation_freezes_eq5_at_the_cycle_start():
    """At the cycle's start F_k = F_k0, so every reduced objective of Eq. 5 equals -g_max; g_max is the
    largest normalised constraint there: at (0.2, 0.1), 1 - 0.3/0.5 = 0.4."""
    problem = analytic_problem(0.2, 0.1)
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    problem.run_model()
    envelope.update_normalisation(problem, rho=250.0)
    problem.run_model()
    assert envelope.max_constraint_start == pytest.approx(0.4, rel=1e-12)
    assert envelope.reference == pytest.approx([0.05, 0.8**2 + 0.9**2], rel=1e-12)
    assert envelope.envelope_terms(problem)[2:] == pytest.approx([-0.4, -0.4], rel=1e-12)
    assert envelope.rho == 250.0 and envelope.aggregate.options["rho"] == 250.0


def test_ks_cycles_from_a_feasible_start_land_on_the_front():
    """From (0.9, 0) every cycle's design lies on the analytic Pareto front (constraints inactive there,
    so the envelope's minimizer is a weighted-sum optimum: distance < 1e-5), the objectives never rise
    above the start's, and each cycle is normalised at the previous cycle's end."""
    problem = analytic_problem(0.9, 0.0)
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS, rho=200.0)
    problem.setup()
    result = run_ks_cycles(problem, envelope, max_cycles=6)
    assert result.converged, result.message
    start = np.array([0.81, 1.01])
    for previous, entry in zip([None] + result.history[:-1], result.history):
        assert_on_front(entry.design, entry.objectives, tol=1e-5)
        assert np.all(entry.objectives <= start)
        assert entry.max_constraint <= 0.0 and entry.driver_success
        if previous is not None:
            assert entry.objective_reference == pytest.approx(previous.objectives, rel=1e-12)
            assert entry.max_constraint_start == pytest.approx(previous.max_constraint, rel=1e-12)


def test_ks_cycles_from_an_infeasible_start_reach_the_constrained_front():
    """From (0.2, 0.1) (x + y >= 0.5 violated, g_max = 0.4) the cycles first restore feasibility, then
    end at the constrained end of the front (0.25, 0.25) (f1's individual optimum): within the K-S
    bound ln(M)/rho of the constraint when it is only in the envelope, exactly when the driver also
    enforces it."""
    for to_driver, tol in ((False, np.log(4) / 200.0), (True, 1e-7)):
        problem = analytic_problem(0.2, 0.1)
        envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS, rho=200.0, constraints_to_driver=to_driver)
        problem.setup()
        result = run_ks_cycles(problem, envelope, max_cycles=30)
        assert result.converged, result.message
        assert result.history[0].max_constraint_start == pytest.approx(0.4, rel=1e-12)
        last = result.history[-1]
        assert last.max_constraint <= tol
        assert distance_to_pareto_set(last.design["x"][0], last.design["y"][0]) < tol
        assert last.design["x"][0] == pytest.approx(0.25, abs=tol) and last.design["y"][0] == pytest.approx(0.25,
                                                                                                             abs=tol)


def test_ks_cycles_oscillate_about_a_constraint_that_cuts_the_front():
    """With y <= 0.2 the front is y = 0.2, x in [0.3, 1] (f2 = (1 - sqrt(f1 - 0.04))^2 + 0.64), and the
    unconstrained trade-off lies beyond the constraint. From the feasible (0.9, 0), g_max = 1 - 0.9/0.5
    = -0.8, so Eq. 5 lets the first cycle violate y <= 0.2 as far as the reduced objectives fall: the
    largest constraint alternates in sign with shrinking amplitude (the seed's oscillatory K-S
    history, ch. V, Fig. 32). Each cycle's envelope cannot exceed its start's, so the largest
    constraint stays <= |g_max| + ln(M)/rho; the design ends near the constrained front."""
    problem = analytic_problem(0.9, 0.0)
    constraints = (Constraint("xy_sum", lower=SUM_LOWER), Constraint("y_value", upper=0.2))
    envelope = ks_envelope(problem, ["f1", "f2"], constraints, rho=200.0)
    problem.setup()
    result = run_ks_cycles(problem, envelope, max_cycles=15)
    assert result.history[0].max_constraint_start == pytest.approx(-0.8, rel=1e-12)
    for entry in result.history:
        assert entry.max_constraint <= abs(entry.max_constraint_start) + np.log(4) / 200.0 + 1e-9
    swings = [entry.max_constraint for entry in result.history[:6]]
    assert all(a * b < 0.0 for a, b in zip(swings, swings[1:]))
    assert all(abs(b) < abs(a) for a, b in zip(swings, swings[1:]))
    last = result.history[-1]
    f1, f2 = last.objectives
    assert abs(last.max_constraint) < 0.005
    assert f2 == pytest.approx((1.0 - np.sqrt(f1 - 0.04)) ** 2 + 0.64, abs=0.005)


def test_ks_maximized_objective_gives_the_same_cycles():
    """Maximizing -f2 is minimizing f2: Eq. 5 in its maximized form, 1 - F/F0 - g_max with F = -f2,
    equals f2/f20 - 1 - g_max, so every cycle ends at the same design (and on the front)."""
    results = []
    for objectives in (["f1", "f2"], ["f1", Objective("f2_negated", maximize=True)]):
        problem = analytic_problem(1.5, 1.5)
        envelope = ks_envelope(problem, objectives, CONSTRAINTS, rho=200.0)
        problem.setup()
        results.append(run_ks_cycles(problem, envelope, max_cycles=4, tol=0.0))
    for minimized, maximized in zip(*[r.history for r in results]):
        assert maximized.design["x"] == pytest.approx(minimized.design["x"], abs=1e-8)
        assert maximized.design["y"] == pytest.approx(minimized.design["y"], abs=1e-8)
        assert maximized.objectives[1] == pytest.approx(-minimized.objectives[1], abs=1e-8)
    last = results[0].history[-1]
    assert_on_front(last.design, last.objectives, tol=1e-5)


def test_ks_rho_schedules():
    """A sequence gives one draw-down factor per cycle (its last repeated); switch_rho_when_feasible
    (seed ch. V: 250, then 500) changes it after the first feasible cycle."""
    problem = analytic_problem(0.9, 0.0)
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    result = run_ks_cycles(problem, envelope, max_cycles=4, tol=0.0, rho=[100.0, 300.0])
    assert [entry.rho for entry in result.history] == [100.0, 300.0, 300.0, 300.0]
    assert not result.converged and "max_cycles" in result.message

    problem = analytic_problem(1.5, 1.5)                 # y = 1.5 > 0.6: infeasible start
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    result = run_ks_cycles(problem, envelope, max_cycles=4, tol=0.0, rho=switch_rho_when_feasible(250.0, 500.0))
    rhos = [entry.rho for entry in result.history]
    first_feasible = next(k for k, entry in enumerate(result.history) if entry.max_constraint <= 0.0)
    assert rhos == [250.0] * (first_feasible + 1) + [500.0] * (len(rhos) - first_feasible - 1)


# -- Min Sum-beta (Eqs. 3-4) -------------------------------------------------------------------------

def test_min_sum_beta_with_unreachable_targets_is_a_weighted_sum_optimum():
    """With both Eq. 4 constraints active, sum beta = f1/T1 + f2/T2 - 2, so the optimum minimizes the
    weighted sum with w ∝ 1/T_k: x = T1/(T1 + T2) = 0.75 > 0.6, hence y = 0.6 (active) and
    beta = (0.75^2 + 0.36)/0.3 - 1 = 2.075, (0.25^2 + 0.16)/0.1 - 1 = 1.225 (targets T = (0.3, 0.1))."""
    for objectives, targets in ((["f1", "f2"], [0.3, 0.1]),
                                (["f1", Objective("f2_negated", maximize=True)], [0.3, -0.1])):
        problem = analytic_problem(0.9, 0.0)
        formulation = min_sum_beta(problem, objectives, targets, CONSTRAINTS)
        problem.setup()
        assert problem.run_driver().success
        design = {"x": problem.get_val("x"), "y": problem.get_val("y")}
        assert design["x"][0] == pytest.approx(0.75, abs=1e-7) and design["y"][0] == pytest.approx(0.6, abs=1e-7)
        assert formulation.beta(problem) == pytest.approx([2.075, 1.225], abs=1e-7)
        assert formulation.deviation(problem) == pytest.approx([2.075, 1.225], abs=1e-7)
        values = formulation.objective_values(problem)
        assert_on_front(design, [values[0], abs(values[1])], tol=1e-7)


def test_min_sum_beta_with_the_seed_study_a_beta_settings():
    """Seed Table 1 (Study A): beta from 0.10 in [0.0005, 0.1050]. Targets T1 = T2 = 0.5/1.05 weight both
    objectives equally, so the optimum is x = y = 0.5 (F = (0.5, 0.5), on the front) with
    beta_k = 0.5/T - 1 = 0.05, inside the seed's bounds."""
    settings = BetaSettings(initial=0.10, lower=0.0005, upper=0.1050)      # seed 001, Table 1
    target = 0.5 / 1.05
    problem = analytic_problem(0.9, 0.0)
    formulation = min_sum_beta(problem, ["f1", "f2"], {"f2": target, "f1": target}, CONSTRAINTS,
                               beta_initial=settings.initial, beta_lower=settings.lower, beta_upper=settings.upper)
    problem.setup()
    assert problem.run_driver().success
    assert problem.get_val("x")[0] == pytest.approx(0.5, abs=1e-7)
    assert problem.get_val("y")[0] == pytest.approx(0.5, abs=1e-7)
    assert formulation.beta(problem) == pytest.approx([0.05, 0.05], abs=1e-7)


# -- modified global criterion (Eqs. 1-2) ------------------------------------------------------------

def global_criterion_reference():
    """Eq. 1 minimized over the analytic front. On the diagonal branch r1 = 2 s^2/0.125 - 1 = 16 s^2 - 1
    and r2 = 2 (1 - s)^2/0.16 - 1 = 12.5 (1 - s)^2 - 1; d(r1^2 + r2^2)/ds = 0 is the cubic
    32 s (16 s^2 - 1) = 25 (1 - s)(12.5 (1 - s)^2 - 1). Its root in [0.25, 0.6] is the optimum (Eq. 1
    at the branch point s = 0.6 is larger, and it grows along the y = 0.6 branch)."""
    u = np.polynomial.Polynomial([0.0, 1.0])
    cubic = 32.0 * u * (16.0 * u**2 - 1.0) - 25.0 * (1.0 - u) * (12.5 * (1.0 - u) ** 2 - 1.0)
    roots = [r.real for r in cubic.roots() if abs(r.imag) < 1e-12 and 0.25 <= r.real <= 0.6]
    assert len(roots) == 1
    return roots[0]


def test_global_criterion_pre_runs_and_optimum():
    """The pre-runs give the individual optima f1* = 0.125 at (0.25, 0.25) and f2* = 0.16 at (1, 0.6);
    the criterion's optimum is x = y = s* (the cubic's root, about 0.461) and lies on the front. Maximizing
    -f2 gives the ideal -0.16 and the same point."""
    s_star = global_criterion_reference()
    for objectives, ideal in ((["f1", "f2"], [F1_IDEAL, F2_IDEAL]),
                              (["f1", Objective("f2_negated", maximize=True)], [F1_IDEAL, -F2_IDEAL])):
        problem = analytic_problem(0.9, 0.0)
        formulation = global_criterion(problem, objectives, CONSTRAINTS)
        problem.setup()
        result = run_global_criterion(problem, formulation)
        assert result.ideal_values == pytest.approx(ideal, abs=1e-8)
        assert all(result.ideal_success) and result.success
        for design, (x, y) in zip(result.ideal_designs, IDEAL_DESIGNS):
            assert design["x"][0] == pytest.approx(x, abs=1e-6) and design["y"][0] == pytest.approx(y, abs=1e-6)
        assert result.design["x"][0] == pytest.approx(s_star, abs=1e-6)
        assert result.design["y"][0] == pytest.approx(s_star, abs=1e-6)
        f1, f2 = 2.0 * s_star**2, 2.0 * (1.0 - s_star) ** 2
        assert result.criterion == pytest.approx(np.hypot(f1 / F1_IDEAL - 1.0, f2 / F2_IDEAL - 1.0), rel=1e-8)
        assert_on_front(result.design, [result.objective_values[0], abs(result.objective_values[1])], tol=1e-6)


def test_global_criterion_runs_are_recorded_apart(tmp_path):
    """A recorder shared by the pre-runs and the criterion run keeps every run's cases: their names
    carry the run's prefix, so none overwrites another's (a repeated iteration coordinate would)."""
    problem = analytic_problem(0.9, 0.0)
    formulation = global_criterion(problem, ["f1", "f2"], CONSTRAINTS)
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cases.sql")))
    problem.setup()
    run_global_criterion(problem, formulation)
    problem.cleanup()
    names = om.CaseReader(str(tmp_path / "cases.sql")).list_cases("driver", recurse=False, out_stream=None)
    assert len(names) == len(set(names))
    for prefix in ("f1 alone", "f2 alone", "global criterion"):
        assert any(name.startswith(prefix) for name in names), prefix


def test_global_criterion_with_given_ideals_skips_the_pre_runs():
    problem = analytic_problem(0.9, 0.0)
    formulation = global_criterion(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    result = run_global_criterion(problem, formulation, ideal_values=[F1_IDEAL, F2_IDEAL])
    assert result.ideal_designs == [] and result.ideal_success == []
    assert result.design["x"][0] == pytest.approx(global_criterion_reference(), abs=1e-6)


# -- derivatives ------------------------------------------------------------------------------------

def test_formulation_partials_and_totals():
    """Complex-step checks of the three formulation components (the _FormulationComp subclasses) at
    a non-degenerate point (stage weights, F_k0, g_max, ideals set to arbitrary values), and of the
    K-S formulation's totals."""
    problem = analytic_problem(0.37, 0.81)
    envelope = ks_envelope(problem, ["f1", Objective("f2_negated", maximize=True)], CONSTRAINTS, rho=30.0)
    criterion_formulation = global_criterion(problem, ["f1", "f2"], name="gc")
    beta_formulation = min_sum_beta(problem, [Objective("f1", maximize=True), "f2"], [0.2, 0.3], name="msb")
    problem.driver = Driver()                       # three objectives: analysis only
    problem.setup(force_alloc_complex=True)
    problem.set_val(f"{envelope.path}.objective_reference", [0.6, -0.9])
    problem.set_val(f"{envelope.path}.max_constraint", 0.07)
    problem.set_val(f"{criterion_formulation.path}.ideal", [0.3, -0.2])
    problem.set_val(f"{criterion_formulation.path}.stage_weights", [0.4, -1.3, 0.8])
    problem.set_val(f"{beta_formulation.path}.beta", [0.05, 0.02])
    problem.run_model()
    data = problem.check_partials(method="cs", compact_print=True, out_stream=None)
    assert {"ks_envelope.terms", "gc.criterion", "msb.targets"} <= set(data)
    assert_check_partials(data, atol=1e-10, rtol=1e-10)
    totals = problem.check_totals(of=["ks_envelope.ks.KS", "gc.criterion.stage_objective", "msb.targets.beta_margin"],
                                  wrt=["x", "y"], method="cs", out_stream=None)
    assert_check_totals(totals, atol=1e-10, rtol=1e-10)


# -- bad input --------------------------------------------------------------------------------------

@pytest.mark.parametrize("builder", [
    lambda p, objectives: ks_envelope(p, objectives, CONSTRAINTS),
    lambda p, objectives: global_criterion(p, objectives, CONSTRAINTS),
    lambda p, objectives: min_sum_beta(p, objectives, [], CONSTRAINTS),
])
def test_empty_objective_list(builder):
    with pytest.raises(ValueError, match="objective list is empty"):
        builder(analytic_problem(), [])


@pytest.mark.parametrize("rho", [0.0, -200.0, np.nan, np.inf, True, "200"])
def test_non_positive_rho(rho):
    with pytest.raises(ValueError, match="rho .*must be a positive"):
        ks_envelope(analytic_problem(), ["f1", "f2"], rho=rho)


def test_bad_rho_schedule_value():
    problem = analytic_problem()
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    with pytest.raises(ValueError, match="rho .*must be a positive"):
        run_ks_cycles(problem, envelope, rho=[200.0, -1.0], max_cycles=3)
    with pytest.raises(ValueError, match="rho schedule is empty"):
        run_ks_cycles(problem, envelope, rho=[])
    with pytest.raises(TypeError, match="KSEnvelope"):
        run_ks_cycles(problem, object())
    with pytest.raises(ValueError, match="max_cycles"):
        run_ks_cycles(problem, envelope, max_cycles=0)


def test_unknown_objective_name_fails_at_setup_naming_it():
    problem = analytic_problem()
    ks_envelope(problem, ["f1", "f_unknown"], CONSTRAINTS)
    with pytest.raises(RuntimeError, match="'f_unknown' doesn't exist"):
        problem.setup()
        problem.final_setup()


def test_unknown_constraint_name_fails_at_setup_naming_it():
    problem = analytic_problem()
    global_criterion(problem, ["f1", "f2"], [Constraint("g_unknown", upper=1.0)])
    with pytest.raises(Exception, match="g_unknown"):
        problem.setup()
        problem.final_setup()


def test_design_variable_input_as_constraint_is_refused():
    """A promoted input (an unconnected design variable) has no computed value to constrain."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("functions", om.ExecComp(["f1 = x**2 + y**2", "f2 = (x - 1)**2 + (y - 1)**2"]),
                                promotes=["*"])
    problem.model.add_design_var("y", lower=-1.0, upper=2.0)
    ks_envelope(problem, ["f1", "f2"], [Constraint("y", upper=0.6)])
    with pytest.raises(ValueError, match="constraint 'y' is not an output of the model"):
        problem.setup()
        problem.final_setup()


def test_other_bad_input():
    problem = analytic_problem()
    with pytest.raises(ValueError, match="'f1' is given more than once"):
        ks_envelope(problem, ["f1", "f1"])
    with pytest.raises(TypeError, match="Constraint objects"):
        ks_envelope(problem, ["f1", "f2"], [("xy_sum", 0.5)])
    with pytest.raises(TypeError, match="om.Problem or its model"):
        global_criterion("not a problem", ["f1", "f2"])
    with pytest.raises(ValueError, match="bound is zero, so ref is needed"):
        ks_envelope(problem, ["f1", "f2"], [Constraint("xy_sum", upper=0.0)])
    with pytest.raises(ValueError, match="has no bound"):
        Constraint("xy_sum")
    with pytest.raises(ValueError, match="lower exceeds upper"):
        Constraint("xy_sum", lower=2.0, upper=1.0)
    with pytest.raises(ValueError, match="maximize must be True or False"):
        Objective("f1", maximize="yes")
    with pytest.raises(ValueError, match="2 targets for 1 objectives"):
        min_sum_beta(problem, ["f1"], [0.1, 0.2])
    with pytest.raises(ValueError, match="finite and non-zero"):
        min_sum_beta(problem, ["f1", "f2"], [0.0, 0.2])
    with pytest.raises(ValueError, match=r"no target for objective\(s\) \['f2'\]"):
        min_sum_beta(problem, ["f1", "f2"], {"f1": 0.1})
    with pytest.raises(ValueError, match="beta_initial .* outside"):
        min_sum_beta(problem, ["f1", "f2"], [0.1, 0.2], beta_initial=0.5, beta_upper=0.2)


def test_global_criterion_refuses_a_zero_ideal():
    """Without constraints min f1 = 0 at the origin and min f2 = 0 at (1, 1), and Eq. 1 divides by
    F_k(Phi_k*): an optimum that is zero to within 1e-10 of the objective's starting magnitude is refused."""
    problem = analytic_problem()
    formulation = global_criterion(problem, ["f1", "f2"])
    problem.setup()
    with pytest.raises(ValueError, match="individual optimum of objective 'f[12]' is .*zero.*Eq. 1 divides by it"):
        run_global_criterion(problem, formulation)


def test_update_normalisation_refuses_a_zero_objective():
    problem = analytic_problem(0.0, 0.0)               # f1 = 0 at the start
    envelope = ks_envelope(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    problem.run_model()
    assert isinstance(envelope, KSEnvelope)
    with pytest.raises(ValueError, match="objective 'f1' is 0.0 at the start of the cycle"):
        envelope.update_normalisation(problem)


# -- epsilon constraint ----------------------------------------------------------------------------

@pytest.mark.parametrize("level", [0.2, 0.3, 0.5, 0.9])
def test_epsilon_constraint_points_lie_on_the_front(level):
    """min f1 s.t. f2 <= e: for e between the individual optima's f2 (0.16 at (1, 0.6) and 2 (0.75)^2 =
    1.125 at (0.25, 0.25)) the level is active, f2 = e, and the point is on the analytic front."""
    from mdo_rotor.optimization.multiobjective import epsilon_constraint, run_epsilon_sweep

    problem = analytic_problem(0.5, 0.5)
    formulation = epsilon_constraint(problem, ["f1", "f2"], CONSTRAINTS)
    problem.setup()
    [point] = run_epsilon_sweep(problem, formulation, [level])
    assert point.success and point.objectives[1] == pytest.approx(level, abs=1e-7)
    assert point.max_margin == pytest.approx(0.0, abs=1e-7)
    assert_on_front(point.design, point.objectives, tol=1e-6)


def test_epsilon_sweep_of_a_maximized_objective_and_its_partials():
    """Maximizing -f2 with f1 <= e (primary 1): the same front; the level component's partials exact."""
    from mdo_rotor.optimization.multiobjective import epsilon_constraint, run_epsilon_sweep

    problem = analytic_problem(0.9, 0.0)
    formulation = epsilon_constraint(problem, ["f1", Objective("f2_negated", maximize=True)], CONSTRAINTS,
                                     primary=1)
    problem.setup(force_alloc_complex=True)
    points = run_epsilon_sweep(problem, formulation, [0.2, 0.5], warm_start=True)
    for point, level in zip(points, (0.2, 0.5)):
        assert point.success and point.objectives[0] == pytest.approx(level, abs=1e-7)
        assert_on_front(point.design, [point.objectives[0], -point.objectives[1]], tol=1e-6)
    assert_check_partials(problem.check_partials(includes=["*epsilon*"], method="cs", out_stream=None))


def test_epsilon_constraint_bad_input():
    from mdo_rotor.optimization.multiobjective import epsilon_constraint

    problem = analytic_problem()
    with pytest.raises(ValueError, match="at least two objectives"):
        epsilon_constraint(problem, ["f1"])
    with pytest.raises(ValueError, match="primary: expected an objective index in 0..1"):
        epsilon_constraint(problem, ["f1", "f2"], primary=2)
    formulation = epsilon_constraint(problem, ["f1", "f2"])
    problem.setup()
    with pytest.raises(ValueError, match="levels: expected 1 finite non-zero values"):
        formulation.set_levels(problem, [0.0])
