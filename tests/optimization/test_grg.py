"""GRGDriver (Schank 2008, ch. 3) on Hock-Schittkowski problems and on inequality handling.

Problems, starts and optima: W. Hock and K. Schittkowski, Test Examples for Nonlinear
Programming Codes, Lecture Notes in Economics and Mathematical Systems 187, Springer, 1981
(problems 6, 7, 27, 28, 39, 48).
"""


import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import GRGDriver

from active_inequality import quadratic_with_inequalities, reported_violation

# ExecComp's automatic partial coloring finds nothing to gain on these tiny problems.
pytestmark = pytest.mark.filterwarnings("ignore:.*Coloring was deactivated")

HOCK_SCHITTKOWSKI = {
    # name: (objective, [equalities], start, optimum x, optimum f)
    "hs6": ("f = (1 - x1)**2", ["h1 = 10*(x2 - x1**2)"], [-1.2, 1.0], [1.0, 1.0], 0.0),
    "hs7": ("f = log(1 + x1**2) - x2", ["h1 = (1 + x1**2)**2 + x2**2 - 4"], [2.0, 2.0], [0.0, np.sqrt(3)], -np.sqrt(3)),
    "hs27": ("f = 0.01*(x1 - 1)**2 + (x2 - x1**2)**2", ["h1 = x1 + x3**2 + 1"], [2.0, 2.0, 2.0], [-1.0, 1.0, 0.0],
             0.04),
    "hs28": ("f = (x1 + x2)**2 + (x2 + x3)**2", ["h1 = x1 + 2*x2 + 3*x3 - 1"], [-4.0, 1.0, 1.0], [0.5, -0.5, 0.5], 0.0),
    "hs39": ("f = -x1", ["h1 = x2 - x1**3 - x3**2", "h2 = x1**2 - x2 - x4**2"], [2.0] * 4, [1.0, 1.0, 0.0, 0.0], -1.0),
    "hs48": ("f = (x1 - 1)**2 + (x2 - x3)**2 + (x4 - x5)**2",
             ["h1 = x1 + x2 + x3 + x4 + x5 - 5", "h2 = x3 - 2*(x4 + x5) + 3"], [3.0, 5.0, -3.0, 2.0, -2.0],
             [1.0] * 5, 0.0),
}


def build(name, recorder=None, upper=None, **options):
    objective, equalities, start, _, _ = HOCK_SCHITTKOWSKI[name]
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("hs", om.ExecComp([objective] + equalities), promotes=["*"])
    for k in range(len(start)):
        problem.model.add_design_var(f"x{k + 1}", lower=-10.0, upper=(upper or {}).get(f"x{k + 1}", 10.0))
    problem.model.add_objective("f")
    for k in range(len(equalities)):
        problem.model.add_constraint(f"h{k + 1}", equals=0.0)
    problem.driver = GRGDriver(**options)
    if recorder is not None:
        problem.driver.add_recorder(recorder)
    problem.setup()
    for k, value in enumerate(start):
        problem.set_val(f"x{k + 1}", value)
    return problem


@pytest.mark.parametrize("name", sorted(HOCK_SCHITTKOWSKI))
def test_hock_schittkowski_optima(name):
    """From the standard start to the published optimum; every accepted iterate trimmed."""
    _, equalities, start, x_opt, f_opt = HOCK_SCHITTKOWSKI[name]
    problem = build(name, step=0.05)
    result = problem.run_driver()
    assert result.success, problem.driver.message
    x = np.array([problem.get_val(f"x{k + 1}")[0] for k in range(len(start))])
    assert problem.get_val("f")[0] == pytest.approx(f_opt, abs=1e-5)
    assert x == pytest.approx(x_opt, abs=2e-3)
    history = problem.driver.history
    assert all(row["max_residual"] <= 1e-8 for row in history)
    assert all(b["objective"] <= a["objective"] + 1e-12 for a, b in zip(history[1:], history[2:]))
    assert history[-1]["function_calls"] > history[0]["function_calls"]


def test_reduced_gradient_equals_derivative_after_retrimming():
    """Eq. 3.11 against the forward-difference derivative of the objective along each
    independent variable with the dependents re-solved (restored) by Newton (HS48 at its start
    point, trimmed; dependents x1 and x3 given)."""
    problem = build("hs48", dependent=["x1", "x3"])
    problem.final_setup()
    driver = problem.driver
    # trim the start: solve the two equalities for x1, x3 (linear)
    x2, x4, x5 = 5.0, 2.0, -2.0
    x3 = 2 * (x4 + x5) - 3
    x1 = 5 - x2 - x3 - x4 - x5
    for name, value in (("x1", x1), ("x3", x3)):
        problem.set_val(name, value)
    problem.run_model()
    gradient = driver.reduced_gradient()
    assert set(gradient) == {"x2", "x4", "x5"}

    def trimmed_objective(values):
        x2, x4, x5 = values
        x3 = 2 * (x4 + x5) - 3
        x1 = 5 - x2 - x3 - x4 - x5
        return (x1 - 1) ** 2 + (x2 - x3) ** 2 + (x4 - x5) ** 2

    base = np.array([x2, x4, x5])
    for k, name in enumerate(("x2", "x4", "x5")):
        shifted = base.copy()
        shifted[k] += 1e-7
        finite = (trimmed_objective(shifted) - trimmed_objective(base)) / 1e-7
        assert gradient[name] == pytest.approx(finite, rel=1e-5, abs=1e-6)


def test_reduced_gradient_by_driver_finite_differences_on_a_nonlinear_trim():
    """HS7's constraint curve: with x1 dependent the reduced gradient is df/dx2 along the curve,
    by the model's totals and by the driver's own forward differences alike, and it matches the
    difference of the re-trimmed objective (x1 re-solved)."""
    results = {}
    for gradient in ("totals", "fd"):
        problem = build("hs7", dependent=["x1"], gradient=gradient, fd_step=1e-7)
        problem.final_setup()
        x2 = 1.2
        x1 = np.sqrt(np.sqrt(4 - x2**2) - 1)
        problem.set_val("x1", x1)
        problem.set_val("x2", x2)
        problem.run_model()
        results[gradient] = problem.driver.reduced_gradient()["x2"]

    def trimmed(x2):
        x1 = np.sqrt(np.sqrt(4 - x2**2) - 1)
        return np.log(1 + x1**2) - x2

    finite = (trimmed(1.2 + 1e-7) - trimmed(1.2 - 1e-7)) / 2e-7
    assert results["totals"] == pytest.approx(finite, rel=1e-6)
    assert results["fd"] == pytest.approx(finite, rel=1e-4)


def active_inequality_problem(inequality):
    """min x1^2 + x2^2 + x3^2 subject to x1 + x2 + x3 = 3 and g = x1 >= 1.5 (as a model output):
    the equality alone gives (1, 1, 1); the inequality is active at the optimum
    (1.5, 0.75, 0.75), f = 3.375 (Lagrange conditions)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp(["f = x1**2 + x2**2 + x3**2", "h = x1 + x2 + x3 - 3", "g = x1"]),
                                promotes=["*"])
    for name in ("x1", "x2", "x3"):
        problem.model.add_design_var(name, lower=-5.0, upper=5.0)
    problem.model.add_objective("f")
    problem.model.add_constraint("h", equals=0.0)
    problem.model.add_constraint("g", lower=1.5)
    options = dict(inequality=inequality, step=0.05)
    if inequality == "slack":
        options["dependent"] = ["x1", "x2"]          # one dependent more, x1: the slack equality g - s = 0's
    else:
        options.update(penalty=10.0, penalty_increases=8)
    problem.driver = GRGDriver(**options)
    problem.setup()
    for name, value in (("x1", 2.5), ("x2", 0.25), ("x3", 0.25)):
        problem.set_val(name, value)
    return problem


@pytest.mark.parametrize("inequality", ["slack", "penalty"])
def test_slack_and_penalty_reach_the_same_active_optimum(inequality):
    problem = active_inequality_problem(inequality)
    assert problem.run_driver().success, problem.driver.message
    x = [problem.get_val(name)[0] for name in ("x1", "x2", "x3")]
    assert x == pytest.approx([1.5, 0.75, 0.75], abs=1e-6)
    assert problem.get_val("f")[0] == pytest.approx(3.375, abs=1e-6)
    assert problem.get_val("g")[0] >= 1.5 - 1e-8
    history = problem.driver.history
    if inequality == "slack":
        assert all(row["max_violation"] <= 1e-8 for row in history)      # slack >= 0: always feasible
        assert history[-1]["independents"]["slack[0]"] == pytest.approx(0.0, abs=1e-6)
    else:
        assert history[-1]["penalty"] > 10.0                            # continuation raised r_p
        assert "slack[0]" in history[-1]["independents"]                 # then the restoration


def test_restoration_adds_dependents_to_a_given_partition():
    """Penalty with the equality's dependent given (x3): the restoration's slack equality
    g + s = 0 takes one more dependent, chosen by the driver, and the optimum is the same."""
    problem = active_inequality_problem("penalty")
    problem.driver.options["dependent"] = ["x3"]
    assert problem.run_driver().success, problem.driver.message
    assert [problem.get_val(name)[0] for name in ("x1", "x2", "x3")] == pytest.approx([1.5, 0.75, 0.75], abs=1e-6)
    dependents = problem.driver.history[-1]["dependents"]
    assert "x3" in dependents and len(dependents) == 2


def test_restoration_of_an_inequality_inactive_at_the_optimum():
    """min (x1 - 2)^2 + (x2 - 2)^2 s.t. x1 + x2 <= 2 and x1 <= 1.02, from the origin. KKT with
    the first active: x1 = x2 = 1, f = 2, and x1 = 1 < 1.02 leaves the second inactive. The
    r_p = 10 penalty optimum violates both (its stationarity, 21 x1 + 10 x2 = 32.2 and
    10 x1 + 11 x2 = 22, gives (1.0244, 1.0687)), so without continuation both get slacks: the
    restoration puts the point on both limits, (1.02, 0.98), and the iteration moves the second
    slack off zero, to 1.02 - 1 = 0.02 at the optimum, where that inequality returns to the
    penalty."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("c", om.ExecComp(["f = (x1 - 2)**2 + (x2 - 2)**2", "g = x1 + x2", "q = x1"]),
                                promotes=["*"])
    for name in ("x1", "x2"):
        problem.model.add_design_var(name, lower=-10.0, upper=10.0)
    problem.model.add_objective("f")
    problem.model.add_constraint("g", upper=2.0)
    problem.model.add_constraint("q", upper=1.02)
    problem.driver = GRGDriver(penalty_increases=0)
    problem.setup()
    assert problem.run_driver().success, problem.driver.message
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([1.0, 1.0], abs=1e-6)
    assert problem.get_val("f")[0] == pytest.approx(2.0, abs=1e-6)
    restored = [row for row in problem.driver.history if "slack[1]" in row["independents"]]
    assert restored[0]["dependents"] == pytest.approx({"x1": 1.02, "x2": 0.98}, abs=1e-8)
    assert restored[-1]["independents"]["slack[1]"] == pytest.approx(0.02, abs=1e-6)


@pytest.mark.parametrize("inequality", ["penalty", "slack"])
def test_active_inequality_optimum_is_feasible(inequality):
    """min x1^2 + x2^2 s.t. x1 + x2 >= 1, default options. KKT: 2 x_i = mu, x1 + x2 = 1, so
    x1 = x2 = 1/2, mu = 1 > 0 (active), f = 1/2. The exterior penalty alone stops short, at
    x_i = r/(1 + 2 r) (from d/dx [x1^2 + x2^2 + r (1 - x1 - x2)^2] = 0: 0.4975 at r = 100); the
    restoration must reach the constraint and the optimum on it."""
    problem = quadratic_with_inequalities(GRGDriver(inequality=inequality))
    result = problem.run_driver()
    assert result.success and result.exit_status == "SUCCESS", problem.driver.message
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([0.5, 0.5], abs=1e-6)
    assert problem.get_val("f")[0] == pytest.approx(0.5, abs=1e-6)
    assert problem.get_val("g")[0] >= 1.0 - problem.driver.options["feasibility_tol"]


def test_penalty_without_restoration_reports_the_violation():
    """No continuation and no restoration: the run ends near the r = 10 penalty optimum,
    x_i = r/(1 + 2 r) = 10/21, where x1 + x2 >= 1 is violated by 1/(1 + 2 r) = 1/21: a failure
    that names the constraint and its violation."""
    problem = quadratic_with_inequalities(GRGDriver(penalty_increases=0, slack_restoration=False))
    result = problem.run_driver()
    message = problem.driver.message
    assert not result.success and result.exit_status == "FAIL"
    assert "infeasible" in message
    assert reported_violation(message, "g") == pytest.approx(1.0 / 21.0, rel=1e-3)
    assert reported_violation(message, "g") == pytest.approx(1.0 - problem.get_val("g")[0], rel=1e-2)


def test_infeasible_inequalities_report_failure():
    """x1 + x2 >= 1 and x1 + x2 <= 0.5 exclude each other: whatever the point, one of them is
    violated by at least (1 - 0.5)/2 = 0.25. The restoration cannot hold both (singular
    Jacobian), and the run fails naming the largest violation."""
    problem = quadratic_with_inequalities(GRGDriver(), upper_on_sum=0.5)
    result = problem.run_driver()
    message = problem.driver.message
    assert not result.success and result.exit_status == "FAIL"
    assert "restoration of the inequalities g (lower), h (upper)" in message
    assert reported_violation(message) >= 0.25


def test_history_table_and_recording(tmp_path):
    recorder = om.SqliteRecorder(str(tmp_path / "grg.sql"))
    problem = build("hs28", recorder=recorder, dependent=["x1"], step=0.05)
    problem.run_driver()
    problem.cleanup()
    table = problem.driver.history_table()
    header = table.splitlines()[0]
    assert header.startswith("| Iteration | Objective | x2 | x3 | x1 | delta | Function |")
    assert len(table.splitlines()) == len(problem.driver.history) + 2
    cases = om.CaseReader(str(tmp_path / "grg.sql")).list_cases("driver", out_stream=None)
    assert len(cases) == len(problem.driver.history)
    final = om.CaseReader(str(tmp_path / "grg.sql")).get_case(cases[-1])
    assert final.get_objectives()["f"][0] == pytest.approx(problem.driver.history[-1]["objective"])


def test_maxiter_counts_line_searches():
    """``maxiter`` line searches after the start (iteration 0), then a reported failure."""
    problem = build("hs48", step=0.05, maxiter=2)
    result = problem.run_driver()
    assert not result.success and problem.driver.message == "2 iterations"
    assert [row["iteration"] for row in problem.driver.history] == [0, 1, 2]


def test_bounds_hold_an_independent_variable():
    """HS28 with x3 <= 0.2: the optimum moves onto the bound (x3 = 0.2 held; the remaining
    problem min (x1+x2)^2 + (x2+0.2)^2 with x1 + 2 x2 = 0.4 gives x2 = 0.1, x1 = 0.2, f = 0.18)."""
    problem = build("hs28", upper={"x3": 0.2}, dependent=["x1"], step=0.05)
    problem.set_val("x3", 0.0)
    assert problem.run_driver().success, problem.driver.message
    assert problem.get_val("x3")[0] == pytest.approx(0.2, abs=1e-9)
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([0.2, 0.1], abs=1e-4)
    assert problem.get_val("f")[0] == pytest.approx(0.18, abs=1e-6)


def test_bad_partition_and_infeasible_start():
    problem = build("hs48", dependent=["x1"])
    with pytest.raises(ValueError, match="2 equality constraints"):
        problem.run_driver()
    problem = build("hs48", dependent=["x1", "nonexistent"])
    with pytest.raises(ValueError, match="not a design variable"):
        problem.run_driver()
    # x1^2 + x2^2 = -1 has no solution: no trim at the start, reported, no exception
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("c", om.ExecComp(["f = x1 + x2", "h = x1**2 + x2**2 + 1"]), promotes=["*"])
    problem.model.add_design_var("x1", lower=-3, upper=3)
    problem.model.add_design_var("x2", lower=-3, upper=3)
    problem.model.add_objective("f")
    problem.model.add_constraint("h", equals=0.0)
    problem.driver = GRGDriver()
    problem.setup()
    problem.set_val("x1", 1.0)
    problem.set_val("x2", 1.0)
    assert not problem.run_driver().success
    assert "no trim at the starting point" in problem.driver.message
