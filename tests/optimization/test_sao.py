"""SAODriver (seed 001's sequential approximate optimization) on standard constrained problems
with published or closed-form optima; the two-point exponential approximation's exactness inside
the driver; bounds, scaling and units; the move-limit schedule; history and recording; failed
analyses and bad input."""


import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor.optimization.sao import SAODriver

from active_inequality import quadratic_with_inequalities, reported_violation

APPROXIMATIONS = ("linear", "reciprocal", "conservative", "exponential")

pytestmark = pytest.mark.filterwarnings("ignore:.*Coloring was deactivated")


def exec_problem(expressions, design_vars, objective, constraints, start, driver, units=None, **objective_options):
    """A problem of one ExecComp: ``design_vars`` name -> add_design_var keywords,
    ``constraints`` name -> add_constraint keywords, ``start`` name -> initial value (model
    units), ``units`` variable name -> model units."""
    problem = om.Problem(reports=False)
    variables = {name: {"val": np.ones(np.size(value))} for name, value in start.items()}
    for name, unit in (units or {}).items():
        variables.setdefault(name, {})["units"] = unit
    problem.model.add_subsystem("functions", om.ExecComp(expressions, **variables), promotes=["*"])
    for name, options in design_vars.items():
        problem.model.add_design_var(name, **options)
    problem.model.add_objective(objective, **objective_options)
    for name, options in constraints.items():
        problem.model.add_constraint(name, **options)
    problem.driver = driver
    problem.setup()
    for name, value in start.items():
        problem.set_val(name, value)
    return problem


def hs71(driver):
    """Hock & Schittkowski, Test Examples for Nonlinear Programming Codes (Lecture Notes in
    Economics and Mathematical Systems 187, Springer 1981), problem 71."""
    return exec_problem(["f = x[0]*x[3]*(x[0] + x[1] + x[2]) + x[2]", "product = x[0]*x[1]*x[2]*x[3]",
                         "squares = sum(x**2)"], {"x": {"lower": 1.0, "upper": 5.0}}, "f",
                        {"product": {"lower": 25.0}, "squares": {"equals": 40.0}}, {"x": [1.0, 5.0, 5.0, 1.0]}, driver)


HS71_X = [1.0, 4.7429994, 3.8211503, 1.3794082]       # published optimum, f* = 17.0140173


def three_bar_truss(driver, **scaling):
    """The three-bar truss of the structural-optimization benchmarks (Ray & Saini, Eng. Optim.
    33(6), 2001, 735-748): weight 100 (2 sqrt(2) A1 + A2) [l = 100 cm], member stresses
    P (...) <= sigma = 2 with P = 2, 0 < A <= 1 (cm^2)."""
    root2 = "2**0.5"
    denominator = f"({root2}*A1**2 + 2*A1*A2)"
    ref = scaling.get("constraint_ref")
    return exec_problem([f"weight = 100*(2*{root2}*A1 + A2)", f"s1 = 2*({root2}*A1 + A2)/{denominator}",
                         f"s2 = 2*A2/{denominator}", f"s3 = 2/({root2}*A2 + A1)"],
                        {a: {"lower": 1e-3, "upper": 1.0, "ref": scaling.get("area_ref")} for a in ("A1", "A2")},
                        "weight", {s: {"upper": 2.0, "ref": ref} for s in ("s1", "s2", "s3")},
                        {"A1": 0.5, "A2": 0.5}, driver, ref=scaling.get("weight_ref"))


# The three-bar optimum in closed form: with s1 active, A2 = sqrt(2) A1 (1 - A1)/(2 A1 - 1);
# d(weight)/dA1 = 0 gives 6 A1^2 - 6 A1 + 1 = 0, so A1 = 1/2 + sqrt(3)/6, A2 = 1/sqrt(6):
# weight 263.8958434, the optimum published for the benchmark (Ray & Saini 2001, and later).
TRUSS_A1, TRUSS_A2 = 0.5 + np.sqrt(3.0) / 6.0, 1.0 / np.sqrt(6.0)
TRUSS_WEIGHT = 100.0 * (2.0 * np.sqrt(2.0) * TRUSS_A1 + TRUSS_A2)


def cantilever(driver):
    """Svanberg's five-segment cantilever ("The method of moving asymptotes", IJNME 24, 1987,
    359-373): min 0.0624 sum x_j s.t. 61/x1^3 + 37/x2^3 + 19/x3^3 + 7/x4^3 + 1/x5^3 <= 1, from
    x_j = 5."""
    return exec_problem(["f = 0.0624*sum(x)", "g = 61/x[0]**3 + 37/x[1]**3 + 19/x[2]**3 + 7/x[3]**3 + 1/x[4]**3"],
                        {"x": {"lower": 0.01, "upper": 10.0}}, "f", {"g": {"upper": 1.0}}, {"x": np.full(5, 5.0)},
                        driver)


# Its optimum in closed form (stationarity 0.0624 = 3 lambda c_j / x_j^4 with the constraint
# active): x_j = S^(1/3) c_j^(1/4), f* = 0.0624 S^(4/3), S = sum_j c_j^(1/4); f* = 1.33996
# (Svanberg 1987: 1.340).
CANTILEVER_C = np.array([61.0, 37.0, 19.0, 7.0, 1.0])
CANTILEVER_S = float(np.sum(CANTILEVER_C ** 0.25))
CANTILEVER_X = CANTILEVER_S ** (1.0 / 3.0) * CANTILEVER_C ** 0.25
CANTILEVER_F = 0.0624 * CANTILEVER_S ** (4.0 / 3.0)


def square_root_problem(driver):
    """min x + y s.t. 1/sqrt(x) + 1/sqrt(y) <= 1, from (6, 9): by symmetry and stationarity the
    optimum is x = y = 4, f = 8. Both functions are sums of monomials with exponents 1 and -1/2."""
    return exec_problem(["f = x + y", "g = 1/x**0.5 + 1/y**0.5"], {"x": {"lower": 0.1}, "y": {"lower": 0.1}}, "f",
                        {"g": {"upper": 1.0}}, {"x": 6.0, "y": 9.0}, driver)


# -- convergence to published and closed-form optima ----------------------------------------------

@pytest.mark.parametrize("approximation", APPROXIMATIONS)
def test_hock_schittkowski_71(approximation):
    """HS 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25, sum x^2 = 40, 1 <= x <= 5,
    from (1, 5, 5, 1): f* = 17.0140173 at (1, 4.7429994, 3.8211503, 1.3794082) (Hock &
    Schittkowski 1981). A vector design variable, an equality, a lower bound, x1 on its bound."""
    problem = hs71(SAODriver(approximation=approximation))
    result = problem.run_driver()
    assert result.success, problem.driver.message
    assert problem.get_val("f")[0] == pytest.approx(17.0140173, rel=2e-7)
    assert problem.get_val("x") == pytest.approx(HS71_X, abs=2e-3)
    assert problem.get_val("squares")[0] == pytest.approx(40.0, abs=1e-5)
    assert problem.get_val("product")[0] >= 25.0 - 1e-5
    assert problem.driver.history[-1]["analyses"] <= 30


def test_hock_schittkowski_35():
    """HS 35 (Beale): min 9 - 8x1 - 6x2 - 4x3 + 2x1^2 + 2x2^2 + x3^2 + 2x1x2 + 2x1x3 s.t.
    x1 + x2 + 2x3 <= 3, x >= 0, from (0.5, 0.5, 0.5): f* = 1/9 at (4/3, 7/9, 4/9) (Hock &
    Schittkowski 1981)."""
    problem = exec_problem(["f = 9 - 8*x1 - 6*x2 - 4*x3 + 2*x1**2 + 2*x2**2 + x3**2 + 2*x1*x2 + 2*x1*x3",
                            "g = x1 + x2 + 2*x3"], {v: {"lower": 0.0} for v in ("x1", "x2", "x3")}, "f",
                           {"g": {"upper": 3.0}}, {"x1": 0.5, "x2": 0.5, "x3": 0.5}, SAODriver())
    assert problem.run_driver().success
    assert problem.get_val("f")[0] == pytest.approx(1.0 / 9.0, abs=1e-6)
    x = [problem.get_val(v)[0] for v in ("x1", "x2", "x3")]
    assert x == pytest.approx([4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0], abs=3e-3)
    assert problem.driver.history[-1]["analyses"] <= 25


def test_equality_constraints_hs7_and_hs6():
    """Nonlinear equalities (Hock & Schittkowski 1981). HS 7: min ln(1 + x1^2) - x2 s.t.
    (1 + x1^2)^2 + x2^2 = 4 from (2, 2): f* = -sqrt(3) at (0, sqrt(3)). HS 6: min (1 - x1)^2
    s.t. 10 (x2 - x1^2) = 0 from (-1.2, 1): f* = 0 at (1, 1); x1 crosses zero, so the
    fractional move limits use a floor of 1 (the variables' scale)."""
    hs7 = exec_problem(["f = log(1 + x1**2) - x2", "h = (1 + x1**2)**2 + x2**2 - 4"], {"x1": {}, "x2": {}}, "f",
                       {"h": {"equals": 0.0}}, {"x1": 2.0, "x2": 2.0}, SAODriver())
    assert hs7.run_driver().success, hs7.driver.message
    assert hs7.get_val("f")[0] == pytest.approx(-np.sqrt(3.0), abs=1e-6)
    assert [hs7.get_val("x1")[0], hs7.get_val("x2")[0]] == pytest.approx([0.0, np.sqrt(3.0)], abs=1e-3)
    assert abs(hs7.get_val("h")[0]) <= 1e-6
    assert hs7.driver.history[-1]["analyses"] <= 35
    hs6 = exec_problem(["f = (1 - x1)**2", "h = 10*(x2 - x1**2)"], {"x1": {}, "x2": {}}, "f", {"h": {"equals": 0.0}},
                       {"x1": -1.2, "x2": 1.0}, SAODriver(move_limit_floor=1.0))
    assert hs6.run_driver().success, hs6.driver.message
    assert hs6.get_val("f")[0] == pytest.approx(0.0, abs=1e-6)
    assert [hs6.get_val("x1")[0], hs6.get_val("x2")[0]] == pytest.approx([1.0, 1.0], abs=1e-3)
    assert hs6.driver.history[-1]["analyses"] <= 35


@pytest.mark.parametrize("approximation, budget", [("exponential", 12), ("reciprocal", 20), ("linear", 20)])
def test_three_bar_truss(approximation, budget):
    """The three-bar truss reaches its closed-form optimum (above; 263.8958 published) with s1
    active; the two-point exponential approximation, which fits the stresses' reciprocal-like
    dependence on the areas, within 12 analyses."""
    problem = three_bar_truss(SAODriver(approximation=approximation))
    assert problem.run_driver().success
    assert problem.get_val("weight")[0] == pytest.approx(TRUSS_WEIGHT, rel=2e-7)
    assert problem.get_val("weight")[0] == pytest.approx(263.8958, abs=1e-4)
    assert [problem.get_val("A1")[0], problem.get_val("A2")[0]] == pytest.approx([TRUSS_A1, TRUSS_A2], abs=2e-3)
    assert problem.get_val("s1")[0] == pytest.approx(2.0, abs=1e-6)
    assert problem.get_val("s2")[0] < 2.0 and problem.get_val("s3")[0] < 2.0
    assert problem.driver.history[-1]["analyses"] <= budget


def test_svanberg_cantilever():
    """Svanberg's cantilever reaches the closed-form optimum f* = 0.0624 S^(4/3) = 1.33996
    (published 1.340) with the seed's exponent bounds [-1, 1] (the x^-3 terms are then
    approximated reciprocally, not exactly); with bounds [-3, 1] the two-point exponents
    recover -3 and the approximate problem is the exact one after the first cycle: five
    analyses to the closed-form design."""
    seed_bounds = cantilever(SAODriver())
    assert seed_bounds.run_driver().success, seed_bounds.driver.message
    assert CANTILEVER_F == pytest.approx(1.340, abs=5e-4)
    assert seed_bounds.get_val("f")[0] == pytest.approx(CANTILEVER_F, rel=1e-6)
    assert seed_bounds.get_val("x") == pytest.approx(CANTILEVER_X, abs=5e-3)
    assert seed_bounds.get_val("g")[0] <= 1.0 + 1e-6
    assert seed_bounds.driver.history[-1]["analyses"] <= 20
    wide = cantilever(SAODriver(exponent_bounds=(-3.0, 1.0)))
    assert wide.run_driver().success, wide.driver.message
    assert wide.get_val("x") == pytest.approx(CANTILEVER_X, rel=1e-6)
    assert wide.driver.history[-1]["analyses"] <= 6


@pytest.mark.parametrize("objective, start, optimum, value", [
    ("f = (x + 1)**2 + (y + 1)**2", (3.0, 0.5), (0.5, 0.5), 4.5),
    ("f = (x - 3)**2 + (y - 3)**2", (0.2, 0.3), (1.0, 1.0), 8.0)])
def test_two_sided_constraint(objective, start, optimum, value):
    """1 <= x + y <= 2: the distance to (-1, -1) is least on the lower side at (0.5, 0.5)
    (f = 4.5), the distance to (3, 3) on the upper side at (1, 1) (f = 8): the projections of
    the centres onto the band. The second start is infeasible (x + y = 0.5)."""
    problem = exec_problem([objective, "s = x + y"], {"x": {}, "y": {}}, "f", {"s": {"lower": 1.0, "upper": 2.0}},
                           {"x": start[0], "y": start[1]}, SAODriver())
    assert problem.run_driver().success, problem.driver.message
    assert problem.get_val("f")[0] == pytest.approx(value, abs=1e-5)
    assert [problem.get_val("x")[0], problem.get_val("y")[0]] == pytest.approx(optimum, abs=1e-3)
    assert problem.driver.history[0]["max_violation"] == pytest.approx(0.5 if start == (0.2, 0.3) else 1.5)


def test_linear_program_in_one_cycle():
    """min -x - y s.t. x + 2y <= 4, 3x + y <= 6, 0 <= x, y <= 4: the vertex (1.6, 1.2), f = -2.8
    (both constraints active). With linear approximations (exact here) and the move limit the
    whole range, the first subproblem (linprog) is the problem itself and the second cycle does
    not move: two analyses, a KKT point."""
    problem = exec_problem(["f = -x - y", "g1 = x + 2*y", "g2 = 3*x + y"],
                           {"x": {"lower": 0.0, "upper": 4.0}, "y": {"lower": 0.0, "upper": 4.0}}, "f",
                           {"g1": {"upper": 4.0}, "g2": {"upper": 6.0}}, {"x": 0.0, "y": 0.0},
                           SAODriver(approximation="linear", subproblem="linprog", move_limit=1.0,
                                     move_limit_type="range"))
    assert problem.run_driver().success
    assert [problem.get_val("x")[0], problem.get_val("y")[0]] == pytest.approx([1.6, 1.2], abs=1e-9)
    assert problem.driver.history[-1]["analyses"] == 2
    assert "KKT" in problem.driver.message


@pytest.mark.parametrize("start", [(2.0, 1.0), (0.0, 0.0)])
def test_active_inequality_optimum_is_feasible(start):
    """min x1^2 + x2^2 s.t. x1 + x2 >= 1. KKT: 2 x_i = mu, x1 + x2 = 1, so x1 = x2 = 1/2, mu = 1
    (active), f = 1/2. The seed's exponent bounds make the approximations of x_i^2 linear, so the
    run ends at the smallest move limits, 1e-3 max(|x|, 0.1) = 5e-4 per variable, and along the
    constraint f rises only as 2 d^2: the design to 1e-3, the objective to 1e-6. The origin is the
    objective's stationary point, where the linear approximation sees no cost in moving to the
    constraint (the merit must still price feasibility)."""
    problem = quadratic_with_inequalities(SAODriver(), start)
    result = problem.run_driver()
    assert result.success, problem.driver.message
    assert problem.get_val("g")[0] >= 1.0 - problem.driver.options["feasibility_tol"]
    assert problem.get_val("f")[0] == pytest.approx(0.5, abs=1e-6)
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([0.5, 0.5], abs=1e-3)


def test_active_inequality_optimum_with_exact_two_point_approximation():
    """With exponent bounds that admit 2, the two-point exponential approximation of x_i^2 is
    exact (Eq. 32 with p = 2 is x_i^2 itself) and the run ends at the KKT point (1/2, 1/2)."""
    problem = quadratic_with_inequalities(SAODriver(exponent_bounds=(-1.0, 2.0)))
    assert problem.run_driver().success, problem.driver.message
    assert "KKT" in problem.driver.message
    assert [problem.get_val("x1")[0], problem.get_val("x2")[0]] == pytest.approx([0.5, 0.5], abs=1e-8)
    assert problem.get_val("g")[0] >= 1.0 - problem.driver.options["feasibility_tol"]


def test_infeasible_inequalities_report_the_least_violation():
    """x1 + x2 >= 1 and x1 + x2 <= 0.5 exclude each other; the largest violation
    max(1 - s, s - 0.5) of s = x1 + x2 is least, 0.25, at s = 0.75, where the elastic steps end.
    The run fails and names the violated constraint and the violation."""
    problem = quadratic_with_inequalities(SAODriver(), upper_on_sum=0.5)
    result = problem.run_driver()
    message = problem.driver.message
    assert not result.success and not problem.driver.converged
    assert problem.get_val("g")[0] == pytest.approx(0.75, abs=1e-6)
    assert reported_violation(message) == pytest.approx(0.25, rel=1e-2)


# -- the two-point exponential approximation inside the driver ---------------------------------------

def test_two_point_exponential_is_exact_after_two_designs():
    """On the square-root problem (monomials x^1 and x^-1/2, exponents within [-1, 1]) the
    approximations built from the second cycle on are the functions themselves (Fadel, Riley &
    Barthelemy 1990; seed 001, Eqs. 32-33): every later candidate's exact objective and
    violation equal the predicted ones, and the optimum (4, 4), f = 8, is reached in five
    analyses, against more than three times as many with the linear series of Eqs. 17-18."""
    problem = square_root_problem(SAODriver())
    assert problem.run_driver().success, problem.driver.message
    assert [problem.get_val("x")[0], problem.get_val("y")[0]] == pytest.approx([4.0, 4.0], rel=1e-7)
    history = problem.driver.history
    for entry in history[2:]:
        assert entry["predicted_objective"] == pytest.approx(entry["objective_scaled"], rel=1e-12)
        assert entry["predicted_violation"] == pytest.approx(entry["max_violation"], abs=1e-12)
    assert history[-1]["analyses"] == 5
    linear = square_root_problem(SAODriver(approximation="linear"))
    assert linear.run_driver().success
    assert linear.get_val("f")[0] == pytest.approx(8.0, abs=1e-5)
    assert linear.driver.history[-1]["analyses"] > 15
    errors = [abs(e["predicted_violation"] - e["max_violation"]) for e in linear.driver.history[1:]]
    assert max(errors) > 1e-3                   # the linear series misjudges the curved constraint


# -- bounds, scaling, units ----------------------------------------------------------------------

def test_bounds_are_respected_by_every_analysis(tmp_path):
    """No analysed design (start, candidates, restorations) leaves the bounds; HS 71's x1 ends on
    its lower bound 1 exactly."""
    problem = hs71(SAODriver())
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "hs71.sql")))
    problem.setup()
    problem.set_val("x", [1.0, 5.0, 5.0, 1.0])
    problem.run_driver()
    problem.cleanup()
    reader = om.CaseReader(str(tmp_path / "hs71.sql"))
    designs = np.array([reader.get_case(name).get_design_vars(scaled=False)["x"]
                        for name in reader.list_cases("driver", out_stream=None)])
    assert designs.shape[0] > 5
    assert np.all(designs >= 1.0) and np.all(designs <= 5.0)
    assert problem.get_val("x")[0] == 1.0


def test_scaling_with_ref_gives_the_same_optimum():
    """Driver scaling (ref on the objective, the design variables and the constraints) changes
    the numbers the driver works with, not the optimum; the history reports the objective
    unscaled and scaled."""
    problem = three_bar_truss(SAODriver(), weight_ref=100.0, area_ref=0.5, constraint_ref=2.0)
    assert problem.run_driver().success
    assert problem.get_val("weight")[0] == pytest.approx(TRUSS_WEIGHT, rel=1e-6)
    last = problem.driver.history[-1]
    assert last["objective"] == pytest.approx(TRUSS_WEIGHT, rel=1e-6)
    assert last["objective_scaled"] == pytest.approx(TRUSS_WEIGHT / 100.0, rel=1e-6)
    assert last["x"] == pytest.approx(np.array([TRUSS_A1, TRUSS_A2]) / 0.5, abs=4e-3)
    assert last["design"]["A1"] == pytest.approx(TRUSS_A1, abs=2e-3)


def test_units_offsets_and_indices():
    """The truss in other units: areas in cm**2 in the model, design variables in mm**2 (bounds
    10-100 mm**2, ref0 5, ref 60), stresses in kN/cm**2 constrained in MPa (20 MPa = 2 kN/cm**2,
    ref0 -5) and the weight objective in the model's units with ref 300; one vector design
    variable of three areas of which the first two (indices) are designed. Same closed-form
    optimum (converted: A = 78.87 and 40.82 mm**2)."""
    root2 = "2**0.5"
    denominator = f"({root2}*A[0]**2 + 2*A[0]*A[1])"
    stresses = ("s1", "s3")
    areas = {"A": {"lower": 10.0, "upper": 100.0, "units": "mm**2", "ref0": 5.0, "ref": 60.0, "indices": [0, 1]}}
    limits = {s: {"upper": 20.0, "units": "MPa", "ref0": -5.0, "ref": 20.0} for s in stresses}
    model_units = {"A": "cm**2", **{s: "kN/cm**2" for s in stresses}}
    problem = exec_problem([f"weight = 100*(2*{root2}*A[0] + A[1]) + 0*A[2]",
                            f"s1 = 2*({root2}*A[0] + A[1])/{denominator}", f"s3 = 2/({root2}*A[1] + A[0])"],
                           areas, "weight", limits, {"A": [0.5, 0.5, 7.0]}, SAODriver(), units=model_units, ref=300.0)
    assert problem.run_driver().success, problem.driver.message
    assert problem.get_val("weight")[0] == pytest.approx(TRUSS_WEIGHT, rel=1e-6)
    assert problem.get_val("A", units="mm**2")[:2] == pytest.approx([100 * TRUSS_A1, 100 * TRUSS_A2], abs=0.3)
    assert problem.get_val("A")[2] == 7.0                         # not a design variable
    assert problem.get_val("s1", units="MPa")[0] == pytest.approx(20.0, abs=1e-5)
    last = problem.driver.history[-1]
    assert last["design"]["A"] == pytest.approx([100 * TRUSS_A1, 100 * TRUSS_A2], abs=0.3)   # driver units
    assert last["x"] == pytest.approx((np.array([100 * TRUSS_A1, 100 * TRUSS_A2]) - 5.0) / 55.0, abs=6e-3)


# -- move limits, history, recording -------------------------------------------------------------

def test_move_limit_schedule_and_steps_within_it():
    """With ``move_limit_decay`` 0.5 the limits follow at most 0.3 * 0.5^k down to the floor
    0.01, never increase, and every accepted step stays within the limits of its cycle:
    |dx_n| <= m_n max(|x_n|, floor)."""
    problem = three_bar_truss(SAODriver(move_limit=0.3, move_limit_decay=0.5, move_limit_min=0.01))
    problem.run_driver()
    history = problem.driver.history
    limits = np.array([entry["move_limit"] for entry in history])
    assert limits[0] == 0.3
    assert np.all(limits <= np.maximum(0.3 * 0.5 ** np.arange(limits.size), 0.01) * (1 + 1e-12))
    assert np.all(np.diff(limits) <= 0.0) and limits[-1] == pytest.approx(0.01)
    floor = problem.driver.options["move_limit_floor"]
    for before, after in zip(history[:-1], history[1:]):
        allowed = before["move_limits"] * np.maximum(np.abs(before["x"]), floor)
        assert np.all(np.abs(after["x"] - before["x"]) <= allowed * (1 + 1e-9))


def test_history_and_recorded_cycles(tmp_path):
    """Every cycle's point is a recorded case (named in the history), whose design, objective
    and constraints are the history's and whose message gives the cycle, objective, largest
    violation and move limit; with ``record_analyses`` every exact analysis is a case too, and
    without it only the cycle points are."""
    problem = three_bar_truss(SAODriver())
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "truss.sql")))
    problem.setup()
    problem.run_driver()
    problem.cleanup()
    history = problem.driver.history
    assert [entry["cycle"] for entry in history] == list(range(len(history)))
    assert set(history[0]) >= {"objective", "max_violation", "move_limit", "design", "x", "analyses", "case"}
    reader = om.CaseReader(str(tmp_path / "truss.sql"))
    cases = [reader.get_case(name) for name in reader.list_cases("driver", out_stream=None)]
    cycle_cases = [case for case in cases if case.msg.startswith("cycle ")]
    assert len(cycle_cases) == len(history)
    assert len(cases) - len(cycle_cases) == history[-1]["analyses"]
    for entry, case in zip(history, cycle_cases):
        assert case.name == entry["case"] and case.success
        assert case.get_design_vars(scaled=False)["A1"] == pytest.approx(entry["design"]["A1"], rel=1e-14)
        assert case.get_objectives(scaled=False)["weight"][0] == pytest.approx(entry["objective"], rel=1e-14)
        stress = max(case.get_constraints(scaled=False)[s][0] for s in ("s1", "s2", "s3"))
        assert entry["max_violation"] == pytest.approx(max(stress - 2.0, 0.0), abs=1e-12)
        assert case.msg == (f"cycle {entry['cycle']}: objective {entry['objective']:.10g}, max violation "
                            f"{entry['max_violation']:.3g}, move limit {entry['move_limit']:.6g}")
    quiet = three_bar_truss(SAODriver(record_analyses=False))
    quiet.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cycles.sql")))
    quiet.setup()
    quiet.run_driver()
    quiet.cleanup()
    names = om.CaseReader(str(tmp_path / "cycles.sql")).list_cases("driver", out_stream=None)
    assert len(names) == len(quiet.driver.history)
    assert quiet.get_val("weight")[0] == pytest.approx(TRUSS_WEIGHT, rel=2e-7)


class WarmStartedSolve(om.ExplicitComponent):
    """f = (x - 1)^2 + (y - 2)^2, g = x + y, from an inner solve (a trim, say) that starts from
    its last converged solution and fails (AnalysisError) when the design moved more than 0.8 in
    x from it."""

    def setup(self):
        self.add_input("x", 3.0)
        self.add_input("y", 3.0)
        self.add_output("f")
        self.add_output("g")
        self.declare_partials("*", "*")
        self.converged_at, self.failures = None, 0

    def compute(self, inputs, outputs):
        x = inputs["x"][0]
        if self.converged_at is not None and abs(x - self.converged_at) > 0.8:
            self.failures += 1
            raise om.AnalysisError(f"inner solve diverged from x = {self.converged_at:.3f} to x = {x:.3f}")
        self.converged_at = x
        outputs["f"] = (x - 1.0) ** 2 + (inputs["y"] - 2.0) ** 2
        outputs["g"] = x + inputs["y"]

    def compute_partials(self, inputs, partials):
        partials["f", "x"] = 2.0 * (inputs["x"] - 1.0)
        partials["f", "y"] = 2.0 * (inputs["y"] - 2.0)
        partials["g", "x"] = 1.0
        partials["g", "y"] = 1.0


def test_warm_started_solve_partials():
    """The test component's analytic partials (complex step, at a non-degenerate point)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("solve", WarmStartedSolve())
    problem.setup(force_alloc_complex=True)
    problem.set_val("solve.x", 1.7)
    problem.set_val("solve.y", 0.4)
    problem.run_model()
    assert_check_partials(problem.check_partials(method="cs", out_stream=None), atol=1e-12, rtol=1e-12)


def fragile_problem(tmp_path, **options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("solve", WarmStartedSolve(), promotes=["*"])
    problem.model.add_design_var("x", lower=0.0, upper=5.0)
    problem.model.add_design_var("y", lower=0.0, upper=5.0)
    problem.model.add_objective("f")
    problem.model.add_constraint("g", upper=2.5)
    problem.driver = SAODriver(move_limit=0.5, **options)
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cases.sql")))
    problem.setup()
    return problem


def test_failed_analyses_shrink_the_move_limit_and_are_recorded(tmp_path):
    """min (x-1)^2 + (y-2)^2 s.t. x + y <= 2.5: the projection of (1, 2) onto the line,
    (0.75, 1.75), f = 0.125. The first steps from (3, 3) are too long for the warm-started inner
    solve; each failure shrinks the move limit and the search resumes from the last good point,
    whose values (not the failed ones) the history holds. Failed cases are recorded with
    success 0 and the error."""
    problem = fragile_problem(tmp_path)
    assert problem.run_driver().success, problem.driver.message
    problem.cleanup()
    assert problem.get_val("f")[0] == pytest.approx(0.125, abs=1e-5)
    assert [problem.get_val("x")[0], problem.get_val("y")[0]] == pytest.approx([0.75, 1.75], abs=1e-3)
    history = problem.driver.history
    failures = problem.model.solve.failures
    assert failures >= 1 and sum(h["failed"] for h in history) == failures
    reader = om.CaseReader(str(tmp_path / "cases.sql"))
    cases = [reader.get_case(name) for name in reader.list_cases("driver", out_stream=None)]
    failed = [case for case in cases if not case.success]
    assert len(failed) == failures and all("AnalysisError" in case.msg for case in failed)
    cycle_cases = {h["case"] for h in history}
    assert all(case.success for case in cases if case.name in cycle_cases)
    # every cycle's point is a successful analysis: f recomputed from its design
    for entry in history:
        x, y = entry["design"]["x"][0], entry["design"]["y"][0]
        assert entry["objective"] == pytest.approx((x - 1.0) ** 2 + (y - 2.0) ** 2, rel=1e-12)


def test_cycle_callback_runs_at_every_cycle_start():
    """The callback runs once at each cycle's point, before that point's analysis is repeated."""
    calls = []
    problem = three_bar_truss(SAODriver(cycle_callback=lambda p: calls.append(p.get_val("A1")[0])))
    problem.run_driver()
    history = problem.driver.history
    assert len(calls) == len(history)
    assert calls == pytest.approx([h["design"]["A1"][0] for h in history], rel=1e-14)
    assert problem.get_val("weight")[0] == pytest.approx(TRUSS_WEIGHT, rel=1e-6)


class SumOfSquares:
    """A composite objective: f = r1^2 + r2^2 of the responses r = (x - 1, y - 2)."""
    responses = ["r"]

    @staticmethod
    def compose(values):
        values = np.asarray(values, dtype=float)
        return float(values @ values), 2.0 * values


def test_composite_objective_of_approximated_responses():
    """With ``composite_objective`` the responses r (linear, so approximated exactly) are
    composed exactly in the subproblem: min (x - 1)^2 + (y - 2)^2 s.t. x + y <= 2.5 is the
    projection (0.75, 1.75), f = 0.125, here with design variables and the constraint in other
    units than the model's (cm, mm; the responses' derivatives are converted) and a ref on the
    objective."""
    problem = om.Problem(reports=False)
    metres = {"units": "m"}
    problem.model.add_subsystem("residuals", om.ExecComp(["r1 = x - 1", "r2 = y - 2", "g = x + y"], x=metres, y=metres,
                                                         g=metres), promotes=["*"])
    stack = problem.model.add_subsystem("stack", om.MuxComp(vec_size=2), promotes_outputs=["r"])
    stack.add_var("r", shape=(1,), axis=0)
    problem.model.connect("r1", "stack.r_0")
    problem.model.connect("r2", "stack.r_1")
    problem.model.add_subsystem("norm", om.ExecComp("f = sum(r**2)", r=np.zeros(2)), promotes=["*"])
    problem.model.add_design_var("x", units="cm", ref=100.0)
    problem.model.add_design_var("y", units="mm", ref=500.0)
    problem.model.add_objective("f", ref=4.0)
    problem.model.add_constraint("g", upper=250.0, units="cm")
    problem.driver = SAODriver(composite_objective=SumOfSquares())
    problem.setup()
    problem.set_val("x", 3.0)
    problem.set_val("y", 3.0)
    assert problem.run_driver().success, problem.driver.message
    assert problem.get_val("f")[0] == pytest.approx(0.125, abs=1e-7)
    assert [problem.get_val("x")[0], problem.get_val("y")[0]] == pytest.approx([0.75, 1.75], abs=1e-5)


def test_max_analyses_stops_unconverged():
    """The budget counts every exact analysis; the run stops when it is spent and leaves the
    model at the last cycle's point (one more analysis when the last one was a candidate)."""
    problem = hs71(SAODriver(max_analyses=4))
    result = problem.run_driver()
    assert not result.success and "4 analyses" in problem.driver.message
    assert problem.driver.history[-1]["analyses"] <= 4 <= result.model_evals <= 5
    assert problem.get_val("x") == pytest.approx(problem.driver.history[-1]["design"]["x"], rel=1e-15)


def test_maxiter_stops_unconverged():
    """Two cycles from HS 71's start end short of sum x^2 = 40; the message says so."""
    problem = hs71(SAODriver(maxiter=2))
    result = problem.run_driver()
    message = problem.driver.message
    assert not result.success and message.startswith("2 cycles; infeasible: constraint 'squares' == 40 violated by")
    assert reported_violation(message, "squares") == pytest.approx(abs(problem.get_val("squares")[0] - 40.0), rel=1e-2)
    assert len(problem.driver.history) == 3           # cycle 0 and the points of two cycles


# -- bad input -----------------------------------------------------------------------------------

@pytest.mark.parametrize("options, message", [
    ({"move_limit_shrink": 1.5}, "move_limit_shrink' must lie strictly between 0 and 1"),
    ({"move_limit": 0.0}, "move_limit' must be a positive number"),
    ({"move_limit_decay": 0.0}, r"move_limit_decay' must lie in \(0, 1\]"),
    ({"tol": -1e-3}, "tol' must be a non-negative number"),
    ({"cycle_callback": "update"}, "cycle_callback' must be callable"),
    ({"composite_objective": "ks"}, "composite_objective' needs an object with 'responses'"),
    ({"exponent_bounds": (1.0, -1.0)}, "exponent_bounds': .*p_min must not exceed p_max"),
    ({"exponent_bounds": (-1.0,)}, "exponent_bounds': exponent bounds must be two numbers"),
    ({"approximation": "quadratic"}, "quadratic"),
])
def test_bad_options_are_named(options, message):
    with pytest.raises(ValueError, match=message):
        SAODriver(**options)


def test_bad_problems_are_named(tmp_path):
    with pytest.raises(ValueError, match=r"move_limit_min \(0.3\) exceeds move_limit \(0.2\)"):
        hs71(SAODriver(move_limit_min=0.3)).run_driver()
    with pytest.raises(ValueError, match="subproblem='linprog' needs approximation='linear'"):
        hs71(SAODriver(subproblem="linprog")).run_driver()
    unbounded = exec_problem(["f = x**2"], {"x": {}}, "f", {}, {"x": 1.0}, SAODriver(move_limit_type="range"))
    with pytest.raises(ValueError, match="design variable x is unbounded"):
        unbounded.run_driver()
    two = om.Problem(reports=False)
    two.model.add_subsystem("c", om.ExecComp(["a = x**2", "b = (x - 1)**2"]), promotes=["*"])
    two.model.add_design_var("x")
    two.model.add_objective("a")
    two.model.add_objective("b")
    two.driver = SAODriver()
    two.setup()
    with pytest.raises(RuntimeError, match="one objective is needed; got 2"):
        two.final_setup()
    linear = om.Problem(reports=False)
    linear.model.add_subsystem("c", om.ExecComp(["a = x**2", "b = 2*x"]), promotes=["*"])
    linear.model.add_design_var("x")
    linear.model.add_objective("a")
    linear.model.add_constraint("b", upper=1.0, linear=True)
    linear.driver = SAODriver()
    linear.setup()
    with pytest.raises(RuntimeError, match="constraint b is declared linear=True"):
        linear.final_setup()
    start_fails = fragile_problem(tmp_path)
    start_fails.model.solve.converged_at = 0.0       # the start (x = 3) is too far: the first analysis fails
    with pytest.raises(om.AnalysisError, match="analysis at the starting design failed"):
        start_fails.run_driver()


def test_composite_objective_must_reproduce_the_objective():
    """A composite that does not compose the problem's objective is refused at once."""

    class Wrong:
        responses = ["s1"]

        @staticmethod
        def compose(values):
            return float(values[0]), np.ones(1)

    problem = three_bar_truss(SAODriver(composite_objective=Wrong()))
    with pytest.raises(RuntimeError, match="composite_objective gives"):
        problem.run_driver()
