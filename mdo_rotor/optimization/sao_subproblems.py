"""The approximate subproblem of sequential approximate optimization (numpy and scipy only): the
kernels behind :class:`~mdo_rotor.optimization.sao.SAODriver`.

The objective and the constraint rows (``r <= 0`` for the first ``n_inequality``, ``r = 0`` for
the rest) are approximations about the cycle's design ``x0``
(:mod:`mdo_rotor.optimization.approximations`), all in driver scaling; the solvers work in the
box ``[lower, upper]`` of the move limits and the bounds. When the rows cannot all hold in the
box, each falls back to an elastic step: the least largest violation ``t`` first, then the
objective with ``t`` allowed.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import Bounds, linprog, lsq_linear, minimize

from . import approximations

def solve_linear(objective, rows, n_inequality, x0, lower, upper):
    """Linear objective and rows ``r0 + R (x - x0)``: an LP (HiGHS) in the box. If the rows
    cannot all hold there: the least largest violation ``t`` first, then the objective with
    ``t`` allowed."""
    c = objective.gradients[0]
    R, rhs = rows.gradients, rows.gradients @ x0 - rows.values          # rows <= 0  <=>  R x <= rhs
    A_in, b_in, A_eq, b_eq = R[:n_inequality], rhs[:n_inequality], R[n_inequality:], rhs[n_inequality:]
    bounds = np.column_stack([lower, upper])
    result = linprog(c, A_ub=A_in if A_in.size else None, b_ub=b_in if A_in.size else None,
                     A_eq=A_eq if A_eq.size else None, b_eq=b_eq if A_eq.size else None, bounds=bounds, method="highs")
    if result.status == 0:
        return np.clip(result.x, lower, upper)
    n = x0.size
    A, b = np.vstack([A_in, A_eq, -A_eq]), np.concatenate([b_in, b_eq, -b_eq])
    least = linprog(np.r_[np.zeros(n), 1.0], A_ub=np.hstack([A, -np.ones((A.shape[0], 1))]), b_ub=b,
                    bounds=np.vstack([bounds, [0.0, np.inf]]), method="highs")
    if least.status != 0:
        return x0.copy()
    relaxed = linprog(c, A_ub=A, b_ub=b + least.x[-1] * (1.0 + 1e-9) + 1e-12, bounds=bounds, method="highs")
    return np.clip(relaxed.x if relaxed.status == 0 else least.x[:n], lower, upper)


class BoxScaling:
    """Variables ``z`` in [-1, 1] across the box, ``x = centre + half z`` (a fixed variable,
    ``half = 0``, has ``z = 0``), and the objective as its change over its range on the box:
    the scales SLSQP needs whatever the driver's units."""

    def __init__(self, objective, lower, upper):
        self.lower, self.upper = lower, upper
        self.centre, self.half = 0.5 * (lower + upper), 0.5 * (upper - lower)
        self.objective = objective
        self.f0 = float(objective.values[0])
        spread = float(np.sum(np.abs(objective.gradients[0]) * self.half))
        self.f_scale = spread if spread > 0.0 else 1.0
        free = self.half > 0.0
        self.bounds = Bounds(np.where(free, -1.0, 0.0), np.where(free, 1.0, 0.0))

    def x(self, z):
        return np.clip(self.centre + self.half * z, self.lower, self.upper)

    def z(self, x):
        return np.where(self.half > 0.0, (x - self.centre) / np.where(self.half > 0.0, self.half, 1.0), 0.0)

    def f(self, z):
        return (float(self.objective(self.x(z))[0]) - self.f0) / self.f_scale

    def df(self, z):
        return self.objective.gradient(self.x(z))[0] * self.half / self.f_scale


def solve_nonlinear(objective, rows, n_inequality, x0, lower, upper, maxiter, tol):
    """Non-linear approximations: SLSQP in box-scaled variables, with the elastic fall-back of
    :func:`solve_linear` when the rows cannot all hold in the box."""
    scaling = BoxScaling(objective, lower, upper)
    n, n_in = x0.size, n_inequality
    n_eq = rows.values.size - n_in
    options = {"maxiter": maxiter, "ftol": tol}

    def rows_z(z):
        x = scaling.x(z)
        return rows(x), rows.gradient(x) * scaling.half[None, :]

    def worst(values):
        return max(np.max(values[:n_in], initial=0.0), np.max(np.abs(values[n_in:]), initial=0.0))

    def constraints(allowed):
        """SLSQP's constraints (>= 0): the rows themselves, or the rows within +-allowed."""
        cons = []
        if n_in:
            cons.append({"type": "ineq", "fun": lambda z: allowed - rows_z(z)[0][:n_in],
                         "jac": lambda z: -rows_z(z)[1][:n_in]})
        if n_eq and allowed == 0.0:
            cons.append({"type": "eq", "fun": lambda z: rows_z(z)[0][n_in:], "jac": lambda z: rows_z(z)[1][n_in:]})
        elif n_eq:
            cons.append({"type": "ineq", "fun": lambda z: allowed - rows_z(z)[0][n_in:],
                         "jac": lambda z: -rows_z(z)[1][n_in:]})
            cons.append({"type": "ineq", "fun": lambda z: allowed + rows_z(z)[0][n_in:],
                         "jac": lambda z: rows_z(z)[1][n_in:]})
        return cons

    z0 = scaling.z(x0)
    result = minimize(scaling.f, z0, jac=scaling.df, method="SLSQP", bounds=scaling.bounds,
                      constraints=constraints(0.0), options=options)
    x = scaling.x(result.x)
    if worst(rows(x)) <= 1e-8:
        return x
    # elastic step: the least largest violation t (a variable), then the objective with t allowed

    def lifted(zt):
        values, jac = rows_z(zt[:n])
        t, ones = zt[n], np.ones((values.size, 1))
        g, h = values[:n_in], values[n_in:]
        return (np.concatenate([t - g, t - h, t + h]),
                np.vstack([np.hstack([-jac[:n_in], ones[:n_in]]), np.hstack([-jac[n_in:], ones[n_in:]]),
                           np.hstack([jac[n_in:], ones[n_in:]])]))

    start = np.r_[z0, worst(rows(x0))]
    least = minimize(lambda zt: zt[n], start, jac=lambda zt: np.r_[np.zeros(n), 1.0], method="SLSQP",
                     bounds=Bounds(np.r_[scaling.bounds.lb, 0.0], np.r_[scaling.bounds.ub, np.inf]),
                     constraints=[{"type": "ineq", "fun": lambda zt: lifted(zt)[0], "jac": lambda zt: lifted(zt)[1]}],
                     options=options)
    x_least = scaling.x(least.x[:n])
    if worst(rows(x_least)) > worst(rows(x0)):
        x_least = x0.copy()
    allowed = worst(rows(x_least)) * (1.0 + 1e-9) + 1e-12
    relaxed = minimize(scaling.f, scaling.z(x_least), jac=scaling.df, method="SLSQP", bounds=scaling.bounds,
                       constraints=constraints(allowed), options=options)
    x_relaxed = scaling.x(relaxed.x)
    return x_relaxed if worst(rows(x_relaxed)) <= allowed * (1.0 + 1e-6) + 1e-10 else x_least


def nearest_feasible(rows, n_inequality, x0, lower, upper):
    """The design nearest ``x0`` (in box-scaled distance) satisfying linear rows in the box: the
    Newton restoration step of the linearized constraints (SLSQP on a quadratic)."""
    scaling = BoxScaling(approximations.linear(x0, [0.0], np.zeros((1, x0.size))), lower, upper)
    z0 = scaling.z(x0)
    n_in = n_inequality
    R = rows.gradients * scaling.half[None, :]
    cons = []
    if n_in:
        cons.append({"type": "ineq", "fun": lambda z: -rows(scaling.x(z))[:n_in], "jac": lambda z: -R[:n_in]})
    if rows.values.size > n_in:
        cons.append({"type": "eq", "fun": lambda z: rows(scaling.x(z))[n_in:], "jac": lambda z: R[n_in:]})
    result = minimize(lambda z: 0.5 * float(np.sum((z - z0) ** 2)), z0, jac=lambda z: z - z0, method="SLSQP",
                      bounds=scaling.bounds, constraints=cons, options={"maxiter": 100, "ftol": 1e-14})
    return scaling.x(result.x)


def least_squares_multipliers(objective, rows, n_inequality, x, lower, upper, allowed=0.0):
    """Lagrange multipliers of the approximate problem at ``x``: the bound-constrained least
    squares fit of ``grad f + R_A^T lambda + (box terms) = 0`` over the rows active at ``x``
    (inequalities within 1e-7 of ``allowed``, with ``lambda >= 0``; every equality) and the box
    bounds ``x`` sits on. Returns the multipliers (one per row, zero when inactive) and the
    residual relative to ``|grad f|``."""
    c = objective.gradient(x)[0]
    values, R = rows(x), rows.gradient(x)
    n_in = n_inequality
    active = np.nonzero(values[:n_in] >= allowed - 1e-7)[0]
    equality = np.arange(n_in, values.size)
    width = np.maximum(upper - lower, 1e-300)
    at_upper = np.nonzero(x >= upper - 1e-9 * width)[0]
    at_lower = np.nonzero(x <= lower + 1e-9 * width)[0]
    identity = np.eye(x.size)
    M = np.hstack([R[active].T, R[equality].T, identity[:, at_upper], -identity[:, at_lower]])
    multipliers = np.zeros(values.size)
    norm = float(np.linalg.norm(c))
    if M.shape[1] == 0:
        return multipliers, 1.0 if norm > 0.0 else 0.0
    lower_bounds = np.r_[np.zeros(active.size), np.full(equality.size, -np.inf),
                         np.zeros(at_upper.size + at_lower.size)]
    fit = lsq_linear(M, -c, bounds=(lower_bounds, np.inf), method="bvls")
    multipliers[active] = fit.x[:active.size]
    multipliers[equality] = fit.x[active.size:active.size + equality.size]
    residual = float(np.linalg.norm(M @ fit.x + c))
    return multipliers, residual / norm if norm > 0.0 else 0.0


class ComposedApproximation:
    """The objective ``slope * compose(r~(x)) + intercept`` of approximated responses ``r~``
    (driver scaling), with the interface of a one-function
    :class:`~mdo_rotor.optimization.approximations.SeparableApproximation`."""

    is_linear = False

    def __init__(self, responses, compose, slope, intercept):
        self.responses, self.compose, self.slope, self.intercept = responses, compose, slope, intercept
        value, gradient = self._evaluate(responses.x0)
        self.values, self.gradients = np.array([value]), gradient[None, :]

    def _evaluate(self, x):
        value, d_value = self.compose(self.responses(x))
        return (self.slope * value + self.intercept,
                self.slope * (np.asarray(d_value, dtype=float).ravel() @ self.responses.gradient(x)))

    def __call__(self, x):
        return np.array([self._evaluate(x)[0]])

    def gradient(self, x):
        return self._evaluate(x)[1][None, :]
