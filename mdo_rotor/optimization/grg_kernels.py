"""The generalized reduced gradient method in numpy (Schank 2008, ch. 3): the kernels behind
:class:`~mdo_rotor.optimization.grg.GRGDriver`.

Variables are the driver's entries (design-variable entries, then slacks) in their own units;
the model is reached only through the callables the driver passes (``evaluate(x) -> Point``,
``jacobian(point)``: rows objective, equality residuals, inequalities). Equations refer to the
thesis: the partition into dependent and independent variables, the Newton restoration of the
dependents (Eq. 3.12), the reduced gradient (Eq. 3.11), the span-scaled search step clipped to
the radii of convergence, and the parabola through a line search's best steps.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg


@dataclass
class Entry:
    """One scalar design variable (an entry of a possibly vector design variable) or a slack."""
    name: str
    index: int
    lower: float
    upper: float
    slack_of: int | None = None      # the inequality row of a slack variable

    @property
    def label(self) -> str:
        if self.slack_of is not None:
            return f"slack[{self.slack_of}]"
        return self.name if self.index < 0 else f"{self.name}[{self.index}]"


@dataclass
class Point:
    """A trimmed point: all variables (design entries then slacks), objective, equality
    residuals, inequality values (scaled) and the objective with the penalty."""
    x: np.ndarray
    objective: float
    residual: np.ndarray
    inequality: np.ndarray = field(default_factory=lambda: np.zeros(0))
    merit: float = 0.0


class RestorationFailure(Exception):
    """Newton-Raphson could not restore the dependent variables (the trim failed)."""


def span(entry: Entry, value: float) -> float:
    """The range of a variable (its bounds' distance; with an open bound, max(|x|, 1))."""
    if np.isfinite(entry.lower) and np.isfinite(entry.upper):
        return max(entry.upper - entry.lower, 1e-12)
    return max(abs(value), 1.0)


def spans(entries, x, indices=None) -> np.ndarray:
    """:func:`span` of the entries ``indices`` (all by default) at ``x``."""
    indices = range(len(entries)) if indices is None else indices
    return np.array([span(entries[i], x[i]) for i in indices])


def with_slack_rows(J, num_equalities: int, slacked, num_design: int) -> np.ndarray:
    """``J`` (rows objective, equalities, inequalities) with the slack equalities' rows inserted
    after the equalities: ``g + s = 0`` has the inequality's row plus the identity in the slacks
    (the columns after the ``num_design`` design entries)."""
    if not slacked.size:
        return J
    ineq = J[1 + num_equalities:]
    slack = ineq[slacked].copy()
    slack[:, num_design:] = np.eye(slacked.size)
    return np.vstack([J[: 1 + num_equalities], slack, ineq])


def pivoted_partition(J_h, x, entries, given, num_design: int) -> np.ndarray:
    """``given`` dependents and as many more as the equalities need: the columns of the
    span-scaled Jacobian ``J_h`` (equality rows by entries), projected off the span of the
    ``given`` ones, that a column-pivoted QR picks first, preferring variables off their bounds
    and never a slack."""
    n_h, missing = J_h.shape[0], J_h.shape[0] - given.size
    widths = spans(entries, x)
    scaled = J_h * widths[None, :]
    design = np.array([e.slack_of is None for e in entries])
    design[given] = False
    at_bound = np.array([min(x[i] - e.lower, e.upper - x[i]) <= 1e-9 * widths[i] for i, e in enumerate(entries)])
    eligible = design & ~at_bound
    if eligible.sum() < missing:
        eligible = design
    if eligible.sum() < missing:
        raise RestorationFailure(f"{n_h} equalities (slack equalities included) need {n_h} dependent variables; "
                                 f"there are {num_design} design variables")
    columns = np.nonzero(eligible)[0]
    candidates = scaled[:, columns]
    if given.size:
        basis, _ = np.linalg.qr(scaled[:, given])
        candidates = candidates - basis @ (basis.T @ candidates)
    _, _, pivots = scipy.linalg.qr(candidates, pivoting=True, mode="economic")
    return np.sort(np.concatenate([given, columns[pivots[:missing]]]))


def conditioning(J_h, dependent, entries, x) -> float:
    """Smallest singular value of the span-scaled ``J_D`` of a partition."""
    widths = spans(entries, x, dependent)
    return float(np.linalg.svd(J_h[:, dependent] * widths[None, :], compute_uv=False).min())


def newton_restoration(evaluate, jacobian, x, dependent, entries, num_equality_rows: int, *, maxiter: int,
                       jacobian_reuse: int, tol: float) -> Point:
    """Newton-Raphson on the dependent entries of ``x`` (Eq. 3.12) until every equality residual
    is within ``tol``, the Jacobian ``J_D`` re-evaluated every ``jacobian_reuse`` iterations;
    raises :class:`RestorationFailure` (singular ``J_D``, a dependent outside its bounds, no
    convergence in ``maxiter``)."""
    x = x.copy()
    point = evaluate(x)
    J_D = None
    for iteration in range(maxiter):
        if num_equality_rows == 0 or np.max(np.abs(point.residual)) <= tol:
            return point
        if J_D is None or iteration % jacobian_reuse == 0:
            J_D = jacobian(point)[1: 1 + num_equality_rows][:, dependent]
        try:
            delta = -np.linalg.solve(J_D, point.residual)
        except np.linalg.LinAlgError:
            raise RestorationFailure("singular Jacobian of the equalities in the dependent variables") from None
        trial = x.copy()
        trial[dependent] += delta
        for i in dependent:
            e = entries[i]
            if not e.lower - 1e-12 <= trial[i] <= e.upper + 1e-12:
                raise RestorationFailure(f"dependent variable {e.label} left its bounds ({trial[i]:.6g})")
        x = trial
        point = evaluate(x)
    if np.max(np.abs(point.residual)) <= tol:
        return point
    raise RestorationFailure(f"equalities not restored in {maxiter} Newton iterations "
                             f"(largest residual {np.max(np.abs(point.residual)):.3g})")


def minimum_norm_restoration(evaluate, jacobian, point, entries, *, maxiter: int, tol: float) -> np.ndarray:
    """A feasible start when the dependents alone cannot reach one: minimum-norm Newton steps
    ``dx = -J_h^+ h`` on every entry (span-scaled, bounds kept); raises
    :class:`RestorationFailure`."""
    x = point.x.copy()
    lower = np.array([e.lower for e in entries])
    upper = np.array([e.upper for e in entries])
    for _ in range(maxiter):
        if np.max(np.abs(point.residual), initial=0.0) <= tol:
            return x
        widths = spans(entries, x)
        J_h = jacobian(point)[1: 1 + len(point.residual)]
        step = -widths * (np.linalg.pinv(J_h * widths[None, :]) @ point.residual)
        x = np.clip(x + step, lower, upper)
        point = evaluate(x)
    raise RestorationFailure("no feasible starting point (minimum-norm Newton on all variables did not "
                             f"converge; largest residual {np.max(np.abs(point.residual)):.3g})")


def reduced_gradient(J, point, dependent, num_entries: int, penalty: float | None = None, penalized=None):
    """Reduced gradient of the merit function with respect to the independent entries (Eq. 3.11),
    ``grad_I F - J_I^T J_D^-T grad_D F``, from the Jacobian ``J`` (rows objective, equality
    residuals, inequalities). With ``penalty`` (``r_p``) the exterior penalty's gradient
    ``2 r_p max(g, 0) dg`` of the ``penalized`` inequalities (a boolean mask) is added. Returns the
    reduced gradient and the independent indices; ``numpy.linalg.LinAlgError`` when ``J_D`` is
    singular."""
    n_eq_rows = len(point.residual)
    grad = J[0].copy()
    if penalty is not None:
        ineq = J[1 + n_eq_rows:]
        grad += 2.0 * penalty * ((np.maximum(point.inequality, 0.0) * penalized) @ ineq)
    independent = np.setdiff1d(np.arange(num_entries), dependent)
    if n_eq_rows == 0:
        return grad[independent], independent
    J_h = J[1: 1 + n_eq_rows]
    J_D, J_I = J_h[:, dependent], J_h[:, independent]
    multipliers = np.linalg.solve(J_D.T, grad[dependent])
    return grad[independent] - J_I.T @ multipliers, independent


def free_directions(x, independent, scaled_gradient, entries) -> np.ndarray:
    """True for independent entries free to move downhill, False for those held at a bound."""
    free = np.ones(independent.size, dtype=bool)
    for k, i in enumerate(independent):
        e = entries[i]
        tol = 1e-10 * span(e, x[i])
        if (x[i] <= e.lower + tol and scaled_gradient[k] > 0.0) or \
                (x[i] >= e.upper - tol and scaled_gradient[k] < 0.0):
            free[k] = False
    return free


def clipped_step(direction, widths, step_fraction: float, radii) -> np.ndarray:
    """The finite step: the leading component moves ``step_fraction`` of its span, then each
    component is clipped to its radius of convergence (the thesis' S_rho)."""
    leading = np.max(np.abs(direction) / widths)
    if leading == 0.0:
        return direction
    step = direction * (step_fraction / leading)
    return np.clip(step, -radii, radii)


def parabola_vertex(trail):
    """The position of the minimum of the parabola through a line search's best step and its
    neighbours (``trail``: (position, merit) pairs in order), or None when the best is at an end,
    the three are collinear, or the vertex is outside them or next to the best."""
    values = np.array([v for _, v in trail])
    k = int(np.argmin(values))
    if k == 0 or k == len(trail) - 1:
        return None
    (a, fa), (b, fb), (c, fc) = trail[k - 1], trail[k], trail[k + 1]
    denominator = (b - a) * (fb - fc) - (b - c) * (fb - fa)
    if denominator == 0.0:
        return None
    vertex = b - 0.5 * ((b - a) ** 2 * (fb - fc) - (b - c) ** 2 * (fb - fa)) / denominator
    if not a < vertex < c or abs(vertex - b) < 1e-3 * abs(c - a):
        return None
    return vertex


def history_table(history, precision: int = 4) -> str:
    """A GRG history as the thesis prints it (Tables 3-10): iteration, objective, independents,
    dependents, delta, cumulative function calls."""
    if not history:
        return ""
    first = history[0]
    columns = ["Iteration", "Objective"] + list(first["independents"]) + list(first["dependents"]) \
        + ["delta", "Function"]
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in history:
        values = {**row["independents"], **row["dependents"]}
        cells = [str(row["iteration"]), f"{row['objective']:.{precision}f}"]
        cells += [f"{values.get(name, float('nan')):.{precision}g}" for name in columns[2:-2]]
        cells += ["" if row["delta"] is None else f"{row['delta']:.{precision}g}", str(row["function_calls"])]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
