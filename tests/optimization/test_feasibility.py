"""The constraint-violation check behind the drivers' success reports, on hand-computed values."""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.optimization.feasibility import constraint_violations, infeasibility_message, largest_violation


def problem_at(x1, x2):
    """g = x1 + x2 >= 1 (ref 2), h = x1 - x2 <= 0, q = [x1, x2] == [0.25, 1] (ref0 -1, ref 1),
    run at (x1, x2)."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("c", om.ExecComp(["f = x1", "g = x1 + x2", "h = x1 - x2", "q = x"], q=np.zeros(2), x=np.zeros(2)),
                                promotes=["*"])
    problem.model.add_design_var("x1", lower=-5.0, upper=5.0)
    problem.model.add_design_var("x2", lower=-5.0, upper=5.0)
    problem.model.add_design_var("x", lower=-5.0, upper=5.0)
    problem.model.add_objective("f")
    problem.model.add_constraint("g", lower=1.0, ref=2.0)
    problem.model.add_constraint("h", upper=0.0)
    problem.model.add_constraint("q", equals=[0.25, 1.0], ref0=-1.0, ref=1.0)
    problem.setup()
    problem.set_val("x1", x1)
    problem.set_val("x2", x2)
    problem.set_val("x", [x1, x2])
    problem.run_model()
    return problem


def test_scaled_violations_largest_first():
    """At (0.5, -0.25): g = 0.25 misses 1 by 0.75, scaled by 1/ref = 1/2: 0.375; h = 0.75 exceeds
    0 by 0.75 (unscaled); q[0] = 0.5 misses 0.25 by 0.25 and q[1] = -0.25 misses 1 by 1.25, both
    scaled by 1/(ref - ref0) = 1/2: 0.125 and 0.625."""
    problem = problem_at(0.5, -0.25)
    driver = problem.driver
    found = constraint_violations(driver)
    assert [(v.constraint, v.kind) for v in found] == [("h", "upper"), ("q[1]", "equals"), ("g", "lower"),
                                                      ("q[0]", "equals")]
    assert [v.amount for v in found] == pytest.approx([0.75, 0.625, 0.375, 0.125])
    assert (found[2].value, found[2].limit) == pytest.approx((0.25, 1.0))
    assert largest_violation(driver) == found[0]
    message = infeasibility_message(driver, 0.5)
    assert message.startswith("infeasible: constraint 'h' <= 0 violated by 0.75 (scaled; value 0.75)")
    assert "2 constraint entries violated by more than 0.5" in message


def test_feasible_point_has_no_violation():
    """At (0.25, 1): g = 1.25 >= 1, h = -0.75 <= 0, q = [0.25, 1] exactly."""
    problem = problem_at(0.25, 1.0)
    driver = problem.driver
    assert constraint_violations(driver) == []
    assert largest_violation(driver) is None
    assert infeasibility_message(driver, 0.0) is None
