"""Multiobjective formulations run alike on one analysis (mdo_rotor.study.multiobjective_runs)
against the closed-form Pareto front of a convex problem:

    minimize f1 = x^2 + y^2 and f2 = (x - 1)^2 + (y - 1)^2   subject to x + y >= 0.5, y <= 0.6,

whose front is F = (2 s^2, 2 (1 - s)^2) for s in [0.25, 0.6] (x = y = s) and
(s^2 + 0.36, (1 - s)^2 + 0.16) for s in [0.6, 1] (y = 0.6): every formulation's optimum and every
epsilon-constraint point must lie on it (to the solver's tolerance)."""

import itertools

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import (Constraint, MultiobjectiveSetup, Objective, SAODriver, implied_targets, run_formulation,
                           run_front, switch_rho_when_feasible)


def front_f2(f1):
    if f1 <= 2 * 0.6**2:
        return 2 * (1 - np.sqrt(f1 / 2)) ** 2
    s = np.sqrt(f1 - 0.36)
    return (1 - s) ** 2 + 0.16


NUMBERS = itertools.count()


def build(label):
    problem = om.Problem(name=f"multiobjective_runs_{label}_{next(NUMBERS)}", reports=False)
    model = problem.model
    design = model.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
    design.add_output("x", 0.9)
    design.add_output("y", 0.0)
    model.add_subsystem("functions", om.ExecComp(["f1 = x**2 + y**2", "f2 = (x - 1)**2 + (y - 1)**2",
                                                  "xy_sum = x + y", "y_value = y"]), promotes=["*"])
    model.add_design_var("x", lower=-1.0, upper=2.0)
    model.add_design_var("y", lower=-1.0, upper=2.0)
    return problem


def prepare(problem):
    problem.set_val("x", 0.9)
    problem.set_val("y", 0.0)


def setup(driver):
    return MultiobjectiveSetup(build, prepare, (Objective("f1"), Objective("f2")),
                               (Constraint("xy_sum", lower=0.5), Constraint("y_value", upper=0.6)), driver,
                               describe=lambda problem: {"x": float(problem.get_val("x")[0])})


def slsqp():
    return om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-12, maxiter=300, disp=False)


START = {"f1": 0.81, "f2": 1.01}            # at (0.9, 0)


@pytest.mark.parametrize("method", ["global_criterion", "min_sum_beta", "ks"])
def test_each_formulation_lands_on_the_front(tmp_path, method):
    result = run_formulation(setup(slsqp), method, tmp_path / f"{method}.sql", START,
                             targets={"f1": 0.3, "f2": 0.1}, beta={"beta_initial": 0.1}, rho=200.0)
    f1, f2 = result["objectives"]["f1"], result["objectives"]["f2"]
    assert f2 == pytest.approx(front_f2(f1), abs=5e-3 if method == "ks" else 1e-6)
    assert result["max_constraint_violation"] <= 1e-6
    assert result["objective_change_percent"]["f1"] == pytest.approx(100 * (f1 / 0.81 - 1), rel=1e-12)
    assert result["values"] == {"x": pytest.approx(result["design"]["x"])}
    assert result["analyses"] > 0 and (tmp_path / f"{method}.sql").exists()      # the driver's cases, recorded


def test_min_sum_beta_with_the_report_targets_on_the_approximate_optimizer(tmp_path):
    """The same problem on SAODriver (linear approximations, the formulation composed by the driver):
    Min Sum-beta with targets (0.3, 0.1) reaches the front at the targets' compromise (0.75, 0.6)."""
    result = run_formulation(setup(lambda: SAODriver(approximation="linear", maxiter=60, move_limit=0.3)),
                             "min_sum_beta", tmp_path / "cases.sql", START, targets={"f1": 0.3, "f2": 0.1},
                             beta={"beta_initial": 0.1})
    assert result["design"]["x"] == pytest.approx(0.75, abs=1e-4)
    assert result["design"]["y"] == pytest.approx(0.6, abs=1e-4)
    assert result["cycles"] == len(result["history"]) >= 2


def test_ks_switches_its_draw_down_factor_on_the_approximate_optimizer(tmp_path):
    """K-S on SAODriver with seed 001 study C's two factors (switch_rho_when_feasible: 250 until a
    cycle has ended feasible, 500 from then on; a cycle's end is the next one's start): the first
    cycle runs at 250 (none has ended), each later one at 500 exactly when a cycle before it
    ended feasible; the optimum lies on the front."""
    result = run_formulation(setup(lambda: SAODriver(approximation="linear", maxiter=40, move_limit=0.3)),
                             "ks", tmp_path / "ks.sql", START, rho=switch_rho_when_feasible(250.0, 500.0))
    rhos, starts = result["rho_per_cycle"], result["max_constraint_per_cycle"]
    assert rhos[0] == 250.0 and rhos[-1] == 500.0
    for cycle, rho in enumerate(rhos):             # 500 from the first cycle that starts feasible on
        ended_feasible = any(start <= 0.0 for start in starts[1:cycle + 1])
        assert rho == (500.0 if ended_feasible else 250.0)
    f1, f2 = result["objectives"]["f1"], result["objectives"]["f2"]
    assert f2 == pytest.approx(front_f2(f1), abs=2e-2)


def test_the_front_points_hold_their_levels(tmp_path):
    front = run_front(setup(slsqp), tmp_path / "front.sql", START, [0.3, 0.6])
    for point, level in zip(front["points"], (0.3, 0.6)):
        change = point["objective_change_percent"]
        f1, f2 = 0.81 * (1 + change["f1"] / 100), 1.01 * (1 + change["f2"] / 100)
        assert f2 == pytest.approx(level * 1.01, rel=1e-6)
        assert f2 == pytest.approx(front_f2(f1), abs=1e-6)


def test_implied_targets_and_bad_input(tmp_path):
    """F~ = F_ref (1 + change/100)/(1 + beta): (1 - 0.072)/1.0074 = 0.9212 for seed 001's Min Sum-beta f_z."""
    assert implied_targets({"f_z": 1.0}, {"f_z": -7.2}, {"f_z": 0.0074})["f_z"] == pytest.approx(0.928 / 1.0074)
    with pytest.raises(ValueError, match="method: unknown formulation 'pareto'"):
        run_formulation(setup(slsqp), "pareto", tmp_path / "x.sql", START)
    with pytest.raises(ValueError, match="min_sum_beta: targets are needed"):
        run_formulation(setup(slsqp), "min_sum_beta", tmp_path / "y.sql", START)


def test_implied_targets_refuse_non_positive_references():
    with pytest.raises(ValueError, match="must be positive; \\['m'\\] are not"):
        implied_targets({"f": 1.0, "m": -2.0}, {"f": -5.0, "m": -5.0}, {"f": 0.1, "m": 0.1})
    with pytest.raises(ValueError, match="maximized objectives \\['eta'\\] are not in the reference"):
        implied_targets({"f": 1.0}, {"f": 5.0}, {"f": 0.1}, maximized=("eta",))


def test_implied_targets_of_maximized_objectives_fall_short_by_beta():
    """A maximized optimum is beta below its target, F = F~ (1 - beta): seed 001 study C's Min
    Sum-beta FOM 0.853 with beta 0.006 implies F~ = 0.853/0.994 = 0.8581 on the report's reference
    0.662 (+28.85 %); and the formulation's deviation there is exactly beta."""
    change = 100.0 * (0.853 / 0.662 - 1.0)
    target = implied_targets({"FOM": 0.662}, {"FOM": change}, {"FOM": 0.006}, maximized=("FOM",))["FOM"]
    assert target == pytest.approx(0.853 / 0.994)
    assert (target - 0.853) / target == pytest.approx(0.006)
