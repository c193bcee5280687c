"""The drivers' shared feasibility check problem and the parser of their failure messages.

min f = x1^2 + x2^2 over -10 <= x1, x2 <= 10 subject to g = x1 + x2 >= 1 (and, with
``upper_on_sum``, h = x1 + x2 <= upper_on_sum). KKT with g active: 2 x_i = mu, x1 + x2 = 1, so
x1 = x2 = 1/2, mu = 1 > 0, f = 1/2. With ``upper_on_sum = 0.5`` the two inequalities exclude each
other: at any point one is violated by at least (1 - 0.5) / 2 = 0.25.
"""

import re

import openmdao.api as om


def quadratic_with_inequalities(driver, start=(2.0, 1.0), upper_on_sum=None):
    """The problem of the module docstring with ``driver``, set up and started at ``start``."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("c", om.ExecComp(["f = x1**2 + x2**2", "g = x1 + x2", "h = x1 + x2"]),
                                promotes=["*"])
    for name in ("x1", "x2"):
        problem.model.add_design_var(name, lower=-10.0, upper=10.0)
    problem.model.add_objective("f")
    problem.model.add_constraint("g", lower=1.0)
    if upper_on_sum is not None:
        problem.model.add_constraint("h", upper=upper_on_sum)
    problem.driver = driver
    problem.setup()
    problem.set_val("x1", start[0])
    problem.set_val("x2", start[1])
    return problem


def reported_violation(message, constraint=None):
    """The scaled violation that a failure message reports for ``constraint`` (the largest, the
    first named after "infeasible:", when None)."""
    name = r"\w+" if constraint is None else re.escape(constraint)
    pattern = rf"infeasible: constraint '{name}'" if constraint is None else rf"constraint '{name}'"
    match = re.search(pattern + r" [<>=]+ \S+ violated by (\S+) \(scaled", message)
    assert match, message
    return float(match.group(1))
