"""Generalized reduced gradient driver: the optimal-trim method of Schank (2008), chapter 3.

The design variables ``X`` split into independent ``X_I`` (the optimizer's decisions) and
dependent ``X_D`` (one per equality constraint: the trim controls of an optimal-trim problem).
At every accepted point the equalities ``h(X) = 0`` hold: after each step in ``X_I`` a
Newton-Raphson restoration of ``X_D``

    dX_D = -J_D^-1 h                                                      (Eq. 3.12)

pulls the point back onto the constraint surface (the "saw-tooth" path), and the optimizer
descends along the reduced gradient

    grad_R f = grad_I f - grad_D f J_D^-1 J_I                              (Eq. 3.11)

with ``J_I = dh/dX_I``, ``J_D = dh/dX_D`` (square, non-singular). The search direction is
Fletcher-Reeves conjugate gradient on the reduced gradient scaled by the variables' spans,
clipped component-wise to each variable's radius of convergence (the largest step from which the
restoration still converges, thesis Fig. 9), and the line search takes successive finite steps
with a restoration after each, cutting the step when a restoration fails, until the objective
stops improving. Inequality constraints become equalities with slack variables
(``g + s = 0`` with ``s >= 0``, ``g <= 0`` the feasible side, Eqs. 3.13-3.14; each slack is an
independent variable and takes one more dependent) or enter an exterior penalty
``F + r_p sum max(0, g)^2`` (Eqs. 3.15-3.16) raised by continuation; the exterior penalty's
optimum lies outside by about ``1/r_p``, so once the continuation has found which inequalities
the optimum violates (the same ones at two successive ``r_p``), those get slack variables and
the iteration goes on with them exactly satisfied (the slack restoration). It stops when the
reduced gradient, the step or the objective change falls below its tolerance, and reports
success only when the final point satisfies every constraint within ``feasibility_tol``.

Units: design variables in their own (driver) units, unscaled; objective and constraints in the
driver's scaled units (``ref``/``ref0`` of ``add_objective``/``add_constraint``), so that the
tolerances and the penalty weight are the user's scales.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import openmdao.api as om
import scipy.linalg
from openmdao.core.driver import Driver, RecordingDebugging

from .feasibility import infeasibility_message


@dataclass
class _Entry:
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
class _Point:
    """A trimmed point: all variables (design entries then slacks), objective, equality
    residuals, inequality values (scaled) and the objective with the penalty."""
    x: np.ndarray
    objective: float
    residual: np.ndarray
    inequality: np.ndarray = field(default_factory=lambda: np.zeros(0))
    merit: float = 0.0


class RestorationFailure(Exception):
    """Newton-Raphson could not restore the dependent variables (the trim failed)."""


class GRGDriver(Driver):
    """Generalized reduced gradient driver with feasible iterates (Schank 2008, ch. 3).

    Options (see ``_declare_options``): the partition (``dependent``: design-variable names or
    ``(name, index)`` pairs, one per equality constraint and slack; None chooses them by
    column-pivoted QR of the constraint Jacobian), ``inequality`` (``"penalty"`` or
    ``"slack"``), the penalty continuation and its slack restoration, the radii of convergence, the
    line-search step, the Newton settings and the termination tolerances.

    Success (``driver.result.success``) means a termination test held and the final point
    satisfies every constraint within ``feasibility_tol`` (scaled); otherwise ``message`` says
    why it stopped and, when infeasible, names the largest violation and its constraint.

    After ``run_driver``: ``history`` (one dict per accepted iterate: ``iteration``,
    ``objective`` (unscaled), ``independents``, ``dependents`` (label -> value), ``delta``
    (objective change), ``function_calls`` (cumulative model evaluations, finite differences
    included), ``penalty``), ``history_table()`` (the thesis' table layout),
    ``message`` (why it stopped), and each accepted iterate recorded by the driver's
    recorders.
    """

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.supports["optimization"] = True
        self.supports["inequality_constraints"] = True
        self.supports["equality_constraints"] = True
        self.supports["two_sided_constraints"] = True
        self.supports["linear_constraints"] = True
        self.supports["gradients"] = True
        self.supports["multiple_objectives"] = False
        self.supports._read_only = True
        self.history: list[dict] = []
        self.message = ""

    def _declare_options(self):
        declare = self.options.declare
        declare("dependent", default=None, allow_none=True,
                desc="dependent design variables: names or (name, index) pairs, one per equality (and slack); "
                     "None: chosen automatically")
        declare("inequality", default="penalty", values=("penalty", "slack"),
                desc="inequality constraints by exterior penalty (Eq. 3.15) or slack variables (Eq. 3.13)")
        declare("penalty", types=float, default=10.0, lower=0.0, desc="initial penalty weight r_p")
        declare("penalty_growth", types=float, default=10.0, lower=1.0, desc="r_p factor per continuation")
        declare("penalty_increases", types=int, default=6, lower=0, desc="continuations of r_p at most")
        declare("slack_restoration", types=bool, default=True,
                desc="penalty: when two successive r_p leave the same inequalities violated, or after the last "
                     "continuation, give those slack variables (g + s = 0, s >= 0) and iterate on")
        declare("radius", types=dict, default={},
                desc="radius of convergence per independent design variable (its units; scalar or per entry); "
                     "default: a fifth of its span")
        declare("step", types=float, default=0.1, lower=1e-12,
                desc="line-search step of the leading variable, as a fraction of its span")
        declare("max_step_cuts", types=int, default=4, lower=0,
                desc="restoration failures (each halving the step) before a line search ends")
        declare("max_line_steps", types=int, default=50, lower=1, desc="finite steps per line search at most")
        declare("refine", types=bool, default=True,
                desc="try the minimum of a parabola through the bracketing steps of a line search")
        declare("gradient", default="totals", values=("totals", "fd"),
                desc="gradients: the model's total derivatives, or forward differences by the driver")
        declare("fd_step", types=float, default=1e-6, lower=0.0,
                desc="relative forward-difference step with gradient='fd' (of max(|x|, span))")
        declare("newton_maxiter", types=int, default=20, lower=1, desc="restoration Newton iterations")
        declare("jacobian_reuse", types=int, default=1, lower=1,
                desc="restoration Newton iterations per Jacobian J_D")
        declare("feasibility_tol", types=float, default=1e-8, lower=0.0,
                desc="largest scaled constraint violation: equality residual of every trimmed point, "
                     "inequality excess of a successful result")
        declare("gradient_tol", types=float, default=1e-6, lower=0.0,
                desc="stop when every span-scaled reduced-gradient component is below this (objective units)")
        declare("step_tol", types=float, default=1e-8, lower=0.0,
                desc="stop when the accepted step is below this fraction of every span")
        declare("objective_tol", types=float, default=1e-8, lower=0.0,
                desc="stop when the scaled objective changes less than this between iterations")
        declare("maxiter", types=int, default=100, lower=1, desc="outer iterations (line searches)")
        declare("repartition_ratio", types=float, default=0.1, lower=0.0, upper=1.0,
                desc="automatic partition: swap variables when the smallest singular value of the span-scaled "
                     "J_D falls below this fraction of the best available partition's")
        declare("phase_one", types=bool, default=True,
                desc="when the dependents alone cannot restore the start, first reach the equalities with all "
                     "variables")
        declare("disp", types=bool, default=False, desc="print one line per iteration")

    def _get_name(self):
        return "GRG"

    # -- set-up -----------------------------------------------------------------------------------

    def _setup_driver(self, problem):
        super()._setup_driver(problem)
        self._entries = []
        for name, meta in self._designvars.items():
            if meta.get("discrete"):
                raise ValueError(f"{self.msginfo}: design variable '{name}' is discrete; GRG needs continuous ones")
            size = meta["size"]
            lower = np.broadcast_to(_finite_or(meta["lower"], -np.inf), (size,))
            upper = np.broadcast_to(_finite_or(meta["upper"], np.inf), (size,))
            for k in range(size):
                self._entries.append(_Entry(name, k if size > 1 else -1, float(lower[k]), float(upper[k])))
        self._scale_setup()
        self._equalities, self._inequalities = [], []        # (name, index, kind, scaled bound)
        for name, meta in self._cons.items():
            size = meta["size"]
            scaled = lambda bound: (np.broadcast_to(bound, (size,)) + self._con_adder[name]) * self._con_scaler[name]
            if meta["equals"] is not None:
                target = scaled(meta["equals"])
                self._equalities += [(name, k, "equals", float(target[k])) for k in range(size)]
                continue
            for kind in ("upper", "lower"):
                if meta[kind] is None:
                    continue
                physical = np.broadcast_to(meta[kind], (size,))
                bound = scaled(meta[kind])
                self._inequalities += [(name, k, kind, float(bound[k])) for k in range(size)
                                       if abs(physical[k]) < 1e29]
        self._n_design = len(self._entries)
        self._use_slacks(range(len(self._inequalities)) if self.options["inequality"] == "slack" else [])

    def _use_slacks(self, rows):
        """Give the inequalities ``rows`` slack variables (entries after the design entries): their
        equalities ``g + s = 0`` join the constraints, the others stay in the penalty."""
        self._slacked = np.array(sorted(rows), dtype=int)
        self._penalized = np.ones(len(self._inequalities), dtype=bool)
        self._penalized[self._slacked] = False
        self._entries = self._entries[: self._n_design] + [_Entry("slack", int(j), 0.0, np.inf, slack_of=int(j))
                                                           for j in self._slacked]

    def _slack_start(self, x, inequality):
        """``x`` with each slack at its inequality's margin ``max(-g, 0)``."""
        x = np.concatenate([x[: self._n_design], np.maximum(-inequality[self._slacked], 0.0)])
        return x

    def _scale_setup(self):
        """Scalers of the responses (scaled = (physical + adder) * scaler) and of the design
        variables, to move between the driver's scaled units and the physical ones."""
        def scaler(meta):
            value = meta.get("total_scaler", meta.get("scaler"))
            return np.ones(meta["size"]) if value is None else np.broadcast_to(value, (meta["size"],)).astype(float)

        def adder(meta):
            value = meta.get("total_adder", meta.get("adder"))
            return np.zeros(meta["size"]) if value is None else np.broadcast_to(value, (meta["size"],)).astype(float)

        self._dv_scaler = {name: scaler(meta) for name, meta in self._designvars.items()}
        self._con_scaler = {name: scaler(meta) for name, meta in self._cons.items()}
        self._con_adder = {name: adder(meta) for name, meta in self._cons.items()}

    # -- model access ---------------------------------------------------------------------------

    @property
    def _design_entries(self):
        return self._entries[: self._n_design]

    def _set_x(self, x):
        values = self.get_design_var_values(driver_scaling=False)
        for e, v in zip(self._design_entries, x):
            if e.index < 0:
                values[e.name] = np.array([v])
            else:
                values[e.name] = np.array(values[e.name], dtype=float)
                values[e.name][e.index] = v
        for name in self._designvars:
            self._set_design_var(name, values[name], units=self._designvars[name].get("units"))

    def _current_x(self):
        values = self.get_design_var_values(driver_scaling=False)
        x = [float(np.atleast_1d(values[e.name])[max(e.index, 0)]) for e in self._design_entries]
        return np.array(x + [0.0] * (len(self._entries) - len(x)))

    def _evaluate(self, x):
        """Run the model at ``x`` (design entries and slacks): objective (scaled), equality
        residuals (scaled, slack equalities included) and inequality values ``g <= 0`` (scaled)."""
        self._set_x(x[: len(self._design_entries)])
        try:
            self._run_solve_nonlinear()
        except om.AnalysisError as failure:
            raise RestorationFailure(f"model evaluation failed: {failure}") from None
        objective = float(np.atleast_1d(next(iter(self.get_objective_values().values())))[0])
        cons = self.get_constraint_values()
        residual = [float(np.atleast_1d(cons[name])[k]) - target for name, k, _, target in self._equalities]
        inequality = np.array([_violation_form(float(np.atleast_1d(cons[name])[k]), kind, bound)
                               for name, k, kind, bound in self._inequalities])
        if self._slacked.size:
            slacks = x[self._n_design:]
            residual += list(inequality[self._slacked] + slacks)    # g + s = 0 with g <= 0 feasible, s >= 0
        point = _Point(x.copy(), objective, np.array(residual), inequality)
        point.merit = objective
        if self.options["inequality"] == "penalty" and inequality.size:
            point.merit += self._penalty * float(np.sum(np.maximum(inequality[self._penalized], 0.0) ** 2))
        if not (np.isfinite(point.merit) and np.all(np.isfinite(point.residual))):
            raise RestorationFailure("non-finite objective or constraint")
        return point

    def _jacobian(self, point):
        """d(objective, equality residuals, inequalities)/dx over all entries (scaled responses
        per physical variable), by the model's totals or forward differences."""
        n_design = len(self._design_entries)
        if self.options["gradient"] == "fd":
            return self._fd_jacobian(point)
        of = [self._objective_name()] + list(self._cons)
        totals = self._compute_totals(of=of, wrt=list(self._designvars), return_format="dict", driver_scaling=True)
        rows = [self._total_row(totals, of[0], 0)]
        rows += [self._total_row(totals, name, k) for name, k, _, _ in self._equalities]
        ineq_rows = [self._total_row(totals, name, k) * (1.0 if kind == "upper" else -1.0)
                     for name, k, kind, _ in self._inequalities]
        J = np.zeros((1 + len(self._equalities) + len(self._inequalities), len(self._entries)))
        J[: len(rows), :n_design] = np.array(rows)
        if ineq_rows:
            J[len(rows):, :n_design] = np.array(ineq_rows)
        return self._with_slack_rows(J)

    def _total_row(self, totals, of, k):
        """One scaled response entry's derivative with respect to every physical design entry."""
        row = []
        for e in self._design_entries:
            block = np.atleast_2d(totals[of][e.name])
            column = max(e.index, 0)
            row.append(block[k, column] * self._dv_scaler[e.name][column])
        return np.array(row)

    def _fd_jacobian(self, point):
        n_design = len(self._design_entries)
        n_rows = 1 + len(self._equalities) + len(self._inequalities)
        J = np.zeros((n_rows, len(self._entries)))
        base = np.concatenate([[point.objective], point.residual[: len(self._equalities)], point.inequality])
        for j, e in enumerate(self._design_entries):
            h = self.options["fd_step"] * max(abs(point.x[j]), _span(e, point.x[j]), 1e-12)
            x = point.x.copy()
            x[j] += h
            shifted = self._evaluate(x)
            values = np.concatenate([[shifted.objective], shifted.residual[: len(self._equalities)],
                                     shifted.inequality])
            J[:, j] = (values - base) / h
        self._evaluate(point.x)                                # leave the model at the point
        J[:, n_design:] = 0.0
        return self._with_slack_rows(J)

    def _with_slack_rows(self, J):
        """Append the slack equalities' rows (g + s = 0: the inequality rows plus identity in s)."""
        if not self._slacked.size:
            return J
        n_eq = len(self._equalities)
        ineq = J[1 + n_eq:]
        slack = ineq[self._slacked].copy()
        slack[:, self._n_design:] = np.eye(self._slacked.size)
        return np.vstack([J[: 1 + n_eq], slack, ineq])

    def _objective_name(self):
        return next(iter(self._objs))

    # -- partition and restoration ----------------------------------------------------------------

    def _partition(self, J_h, x):
        """Indices of the dependent entries: the user's, or the best-conditioned square block of
        the span-scaled constraint Jacobian (column-pivoted QR), preferring variables off their
        bounds and never a slack."""
        n_h = J_h.shape[0]
        if n_h == 0:
            return np.array([], dtype=int)
        chosen = self.options["dependent"]
        if chosen is None:
            return self._complete_partition(J_h, x, np.array([], dtype=int))
        restored = self._slacked.size if self.options["inequality"] == "penalty" else 0
        given = self._user_partition(chosen, n_h - restored)
        return given if restored == 0 else self._complete_partition(J_h, x, given)

    def _complete_partition(self, J_h, x, given):
        """``given`` dependents and as many more as the equalities need: the columns of the
        span-scaled Jacobian, projected off the span of the ``given`` ones, that a column-pivoted
        QR picks first, preferring variables off their bounds and never a slack."""
        n_h, missing = J_h.shape[0], J_h.shape[0] - given.size
        spans = np.array([_span(e, x[i]) for i, e in enumerate(self._entries)])
        scaled = J_h * spans[None, :]
        design = np.array([e.slack_of is None for e in self._entries])
        design[given] = False
        at_bound = np.array([min(x[i] - e.lower, e.upper - x[i]) <= 1e-9 * spans[i] for i, e in enumerate(self._entries)])
        eligible = design & ~at_bound
        if eligible.sum() < missing:
            eligible = design
        if eligible.sum() < missing:
            raise RestorationFailure(f"{n_h} equalities (slack equalities included) need {n_h} dependent variables; "
                                     f"there are {self._n_design} design variables")
        columns = np.nonzero(eligible)[0]
        candidates = scaled[:, columns]
        if given.size:
            basis, _ = np.linalg.qr(scaled[:, given])
            candidates = candidates - basis @ (basis.T @ candidates)
        _, _, pivots = scipy.linalg.qr(candidates, pivoting=True, mode="economic")
        return np.sort(np.concatenate([given, columns[pivots[:missing]]]))

    def _conditioning(self, J_h, dependent, x):
        """Smallest singular value of the span-scaled J_D of a partition."""
        spans = np.array([_span(self._entries[i], x[i]) for i in dependent])
        return float(np.linalg.svd(J_h[:, dependent] * spans[None, :], compute_uv=False).min())

    def _user_partition(self, chosen, n_h):
        labels = {(e.name, max(e.index, 0)): i for i, e in enumerate(self._entries) if e.slack_of is None}
        dependent = []
        for item in chosen:
            name, index = (item, 0) if isinstance(item, str) else item
            if name in self._designvars and self._designvars[name]["size"] > 1 and isinstance(item, str):
                indices = range(self._designvars[name]["size"])
            else:
                indices = [index]
            for k in indices:
                if (name, k) not in labels:
                    raise ValueError(f"{self.msginfo}: dependent variable {name!r} (index {k}) is not a design variable")
                dependent.append(labels[(name, k)])
        if len(dependent) != n_h or len(set(dependent)) != n_h:
            raise ValueError(f"{self.msginfo}: {len(set(dependent))} distinct dependent variables given for {n_h} "
                             f"equality constraints (slack equalities included); they must match one to one")
        return np.array(sorted(dependent))

    def _restore(self, x, dependent):
        """Newton-Raphson on the dependent entries of ``x`` (Eq. 3.12) until the equalities hold;
        raises RestorationFailure."""
        n_eq_rows = len(self._equalities) + self._slacked.size
        x = x.copy()
        point = self._evaluate(x)
        J_D = None
        for iteration in range(self.options["newton_maxiter"]):
            if n_eq_rows == 0 or np.max(np.abs(point.residual)) <= self.options["feasibility_tol"]:
                return point
            if J_D is None or iteration % self.options["jacobian_reuse"] == 0:
                J_D = self._jacobian(point)[1: 1 + n_eq_rows][:, dependent]
            try:
                delta = -np.linalg.solve(J_D, point.residual)
            except np.linalg.LinAlgError:
                raise RestorationFailure("singular Jacobian of the equalities in the dependent variables") from None
            trial = x.copy()
            trial[dependent] += delta
            for i in dependent:
                e = self._entries[i]
                if not e.lower - 1e-12 <= trial[i] <= e.upper + 1e-12:
                    raise RestorationFailure(f"dependent variable {e.label} left its bounds ({trial[i]:.6g})")
            x = trial
            point = self._evaluate(x)
        if np.max(np.abs(point.residual)) <= self.options["feasibility_tol"]:
            return point
        raise RestorationFailure(f"equalities not restored in {self.options['newton_maxiter']} Newton iterations "
                                 f"(largest residual {np.max(np.abs(point.residual)):.3g})")

    def _phase_one(self, point):
        """A feasible start when the dependents alone cannot reach one: minimum-norm Newton
        steps ``dx = -J_h^+ h`` on every design entry (span-scaled, bounds kept)."""
        x = point.x.copy()
        lower = np.array([e.lower for e in self._entries])
        upper = np.array([e.upper for e in self._entries])
        for _ in range(self.options["newton_maxiter"]):
            if np.max(np.abs(point.residual), initial=0.0) <= self.options["feasibility_tol"]:
                return x
            spans = np.array([_span(e, x[i]) for i, e in enumerate(self._entries)])
            J_h = self._jacobian(point)[1: 1 + len(point.residual)]
            step = -spans * (np.linalg.pinv(J_h * spans[None, :]) @ point.residual)
            x = np.clip(x + step, lower, upper)
            point = self._evaluate(x)
        raise RestorationFailure("no feasible starting point (minimum-norm Newton on all variables did not "
                                 f"converge; largest residual {np.max(np.abs(point.residual)):.3g})")

    # -- reduced gradient -----------------------------------------------------------------------------

    def _reduced_gradient(self, point, dependent):
        """Reduced gradient of the merit function with respect to the independent entries
        (Eq. 3.11) and the constraint Jacobian of the partition."""
        J = self._jacobian(point)
        n_eq_rows = len(point.residual)
        grad = J[0].copy()
        if self.options["inequality"] == "penalty" and self._inequalities:
            ineq = J[1 + n_eq_rows:]
            grad += 2.0 * self._penalty * ((np.maximum(point.inequality, 0.0) * self._penalized) @ ineq)
        independent = np.setdiff1d(np.arange(len(self._entries)), dependent)
        if n_eq_rows == 0:
            return grad[independent], independent, J
        J_h = J[1: 1 + n_eq_rows]
        J_D, J_I = J_h[:, dependent], J_h[:, independent]
        try:
            multipliers = np.linalg.solve(J_D.T, grad[dependent])
        except np.linalg.LinAlgError:
            names = ", ".join(self._entries[i].label for i in dependent)
            raise RestorationFailure(f"the dependent variables ({names}) do not determine the equalities: "
                                     "J_D is singular") from None
        return grad[independent] - J_I.T @ multipliers, independent, J

    def reduced_gradient(self):
        """The reduced gradient (Eq. 3.11) at the model's current design, which must be trimmed:
        ``{label: d(scaled objective)/d(independent)}`` (per unit of the variable)."""
        x = self._current_x()
        point = self._evaluate(x)
        if self._slacked.size:
            x = self._slack_start(x, point.inequality)
            point = self._evaluate(x)
        J_h = self._jacobian(point)[1: 1 + len(point.residual)]
        dependent = self._partition(J_h, x)
        grad, independent, _ = self._reduced_gradient(point, dependent)
        return {self._entries[i].label: float(g) for i, g in zip(independent, grad)}

    # -- the iteration ------------------------------------------------------------------------------

    def run(self):
        self.result.reset()
        problem = self._problem()
        model = problem.model
        self.iter_count = 0
        self.history = []
        self._penalty = self.options["penalty"]
        self._line_scale = 1.0
        self._calls0 = model.iter_count
        self._check_for_missing_objective()
        if not self._designvars:
            raise RuntimeError(f"{self.msginfo}: the problem has no design variables")
        self._use_slacks(range(len(self._inequalities)) if self.options["inequality"] == "slack" else [])
        x = self._current_x()
        x[: self._n_design] = np.clip(x[: self._n_design], [e.lower for e in self._design_entries],
                                      [e.upper for e in self._design_entries])
        try:
            first = self._evaluate(x)
            if self._slacked.size:                              # start the slacks where the inequalities are
                x = self._slack_start(x, first.inequality)
                first = self._evaluate(x)
            J_h = self._jacobian(first)[1: 1 + len(first.residual)]
            dependent = self._partition(J_h, x)
            try:
                point = self._restore(x, dependent)
            except RestorationFailure:
                if not self.options["phase_one"]:
                    raise
                x = self._phase_one(first)
                J_h = self._jacobian(self._evaluate(x))[1: 1 + len(first.residual)]
                dependent = self._partition(J_h, x)
                point = self._restore(x, dependent)
        except RestorationFailure as failure:
            self.message = f"no trim at the starting point: {failure}"
            self.result.exit_status = "FAIL"
            return True
        self._accept(point, dependent, delta=None)
        failed = self._iterate(point, dependent)
        if not failed and self.options["inequality"] == "penalty" and self._inequalities:
            failed = self._continue_penalty()
        self._finish()
        infeasible = infeasibility_message(self, self.options["feasibility_tol"])
        if infeasible is not None:                              # success only at a feasible point
            failed = True
            self.message = f"{self.message}; {infeasible}" if self.message else infeasible
        self.result.exit_status = "FAIL" if failed else "SUCCESS"
        return failed

    def _violated(self, point):
        """Indices of the inequalities that ``point`` violates by more than ``feasibility_tol``."""
        return frozenset(int(j) for j in np.nonzero(point.inequality > self.options["feasibility_tol"])[0])

    def _inequality_label(self, j):
        name, k, kind, _ = self._inequalities[j]
        size = self._cons[name]["size"]
        return f"{name}{'' if size == 1 else f'[{k}]'} ({kind})"

    def _continue_penalty(self):
        """Exterior-penalty continuation (Eq. 3.16): while the last point violates an inequality,
        ``r_p`` grows by ``penalty_growth`` and the iteration restarts there, at most
        ``penalty_increases`` times. With ``slack_restoration``, as soon as two successive ``r_p`` leave
        the same inequalities violated (the active set is found; more continuation would only
        shrink their ``1/r_p`` excess on an ever worse-conditioned merit), or after the last
        continuation, those inequalities get slacks. Returns the failure flag."""
        previous, increases = None, 0
        while True:
            violated = self._violated(self._last_point)
            if not violated:
                return False
            if self.options["slack_restoration"] and violated == previous:
                break
            if increases == self.options["penalty_increases"]:
                break
            self._penalty *= self.options["penalty_growth"]
            increases += 1
            previous = violated
            if self._iterate(self._evaluate(self._last_point.x), self._last_dependent):
                return True
        if not self.options["slack_restoration"]:
            return False                                        # the final check reports the violation
        return self._restore_inequalities(violated)

    def _restore_inequalities(self, violated):
        """Slack variables for the ``violated`` inequalities (Eqs. 3.13-3.14; more dependents,
        chosen as in the automatic partition), a Newton restoration onto them from the last point
        and the iteration from there. Then the set is updated and the iteration goes on while it
        changes: an inequality the result violates gets a slack too, and one whose slack ended
        above ``feasibility_tol`` (inactive there) returns to the penalty, which is zero while it
        holds; at most ``2 m + 1`` sets for ``m`` inequalities. Returns the failure flag."""
        tol = self.options["feasibility_tol"]
        slacked, released = set(), set()
        for _ in range(2 * len(self._inequalities) + 1):
            slacked = (slacked - released) | violated
            self._use_slacks(slacked)
            labels = ", ".join(self._inequality_label(j) for j in self._slacked)
            last = self._last_point
            x = self._slack_start(last.x, last.inequality)
            try:
                start = self._evaluate(x)
                dependent = self._partition(self._jacobian(start)[1: 1 + len(start.residual)], x)
                point = self._restore(x, dependent)
            except (RestorationFailure, np.linalg.LinAlgError) as failure:
                self.message = f"restoration of the inequalities {labels} with slack variables failed: {failure}"
                return True
            if np.array_equal(point.x[: self._n_design], last.x[: self._n_design]):
                self._last_point, self._last_dependent = point, dependent       # only slacks released
            else:
                self._accept(point, dependent, delta=last.merit - point.merit)
            if self._iterate(point, dependent):
                return True
            last = self._last_point
            violated = self._violated(last) - slacked
            released = {int(j) for j, value in zip(self._slacked, last.x[self._n_design:]) if value > tol}
            if not violated and not released:
                break
        return False

    def _iterate(self, point, dependent):
        """Line searches from ``point`` until a termination test holds. Returns the failure flag."""
        previous_gradient, previous_direction = None, None
        self._line_scale = 1.0                  # a new merit (r_p, slacks): the full step again
        while True:
            try:
                grad, independent, J = self._reduced_gradient(point, dependent)
            except (RestorationFailure, np.linalg.LinAlgError) as failure:
                self.message = f"reduced gradient failed: {failure}"
                return True
            J_h = J[1: 1 + len(point.residual)]
            if J_h.size and self.options["dependent"] is None:
                repartition = self._partition(J_h, point.x)
                if not np.array_equal(repartition, dependent) and \
                        self._conditioning(J_h, dependent, point.x) < \
                        self.options["repartition_ratio"] * self._conditioning(J_h, repartition, point.x):
                    dependent, previous_gradient = repartition, None      # J_D near singular: swap variables
                    continue
            spans = np.array([_span(self._entries[i], point.x[i]) for i in independent])
            scaled_gradient = grad * spans
            free = self._free_directions(point.x, independent, scaled_gradient)
            if np.max(np.abs(scaled_gradient[free]), initial=0.0) <= self.options["gradient_tol"]:
                self.message = "reduced gradient below tolerance"
                return False
            if self.iter_count > self.options["maxiter"]:        # the start is iteration 0
                self.message = f"{self.options['maxiter']} iterations"
                return True
            # Fletcher-Reeves on the span-scaled gradient, restarted when not a descent direction
            direction = -scaled_gradient * free
            if previous_gradient is not None and previous_direction is not None:
                beta = (scaled_gradient[free] @ scaled_gradient[free]) / max(previous_gradient @ previous_gradient,
                                                                              1e-300)
                candidate = direction + beta * previous_direction * free
                if candidate @ scaled_gradient < 0.0:
                    direction = candidate
            previous_gradient, previous_direction = scaled_gradient[free], direction
            step = self._clipped_step(direction * spans, spans, independent)
            best = self._line_search(point, dependent, independent, step)
            if best is None:
                # the step test of the thesis' three: say how far from stationary the point is
                largest = np.max(np.abs(scaled_gradient[free]), initial=0.0)
                self.message = (f"line search found no descent (step below tolerance); the largest span-scaled "
                                f"reduced-gradient component is {largest:.3g} (gradient_tol "
                                f"{self.options['gradient_tol']:.3g})")
                return False
            delta = point.merit - best.merit
            moved = np.abs(best.x[independent] - point.x[independent]) / spans
            point = best
            self._accept(point, dependent, delta)
            if abs(delta) <= self.options["objective_tol"]:
                self.message = "objective change below tolerance"
                return False
            if np.max(moved, initial=0.0) <= self.options["step_tol"]:
                self.message = "step below tolerance"
                return False

    def _free_directions(self, x, independent, scaled_gradient):
        """True for independent entries free to move downhill, False for those held at a bound."""
        free = np.ones(independent.size, dtype=bool)
        for k, i in enumerate(independent):
            e = self._entries[i]
            tol = 1e-10 * _span(e, x[i])
            if (x[i] <= e.lower + tol and scaled_gradient[k] > 0.0) or (x[i] >= e.upper - tol and scaled_gradient[k] < 0.0):
                free[k] = False
        return free

    def _clipped_step(self, direction, spans, independent):
        """The finite step: the leading component moves ``step`` of its span, then each component
        is clipped to its radius of convergence (the thesis' S_rho)."""
        leading = np.max(np.abs(direction) / spans)
        if leading == 0.0:
            return direction
        step = direction * (self.options["step"] / leading)
        radius = self._radii(independent, spans)
        return np.clip(step, -radius, radius)

    def _radii(self, independent, spans):
        radii = []
        for k, i in enumerate(independent):
            e = self._entries[i]
            value = self.options["radius"].get(e.name) if e.slack_of is None else None
            if value is None:
                radii.append(0.2 * spans[k])
            else:
                value = np.atleast_1d(np.asarray(value, dtype=float))
                radii.append(float(value[min(max(e.index, 0), value.size - 1)]))
        return np.array(radii)

    def _line_search(self, point, dependent, independent, step):
        """Successive finite steps ``scale * step`` from the best point so far, each restored; the
        scale halves on a failed restoration (``max_step_cuts`` times per line search) and when the
        first step already overshoots (until the step is below ``step_tol``); the search stops
        when the merit stops improving. The scale carries over to the next line search, doubled
        after a search of several improving steps. Returns the best point (None if no step
        improved)."""
        best, trail = point, [(0.0, point.merit)]
        cuts, position, scale = 0, 0.0, self._line_scale
        lower = np.array([self._entries[i].lower for i in independent])
        upper = np.array([self._entries[i].upper for i in independent])
        spans = np.array([_span(self._entries[i], point.x[i]) for i in independent])
        improving = 0
        for _ in range(self.options["max_line_steps"]):
            if np.max(np.abs(scale * step) / spans) < self.options["step_tol"]:
                break
            x = best.x.copy()
            target = np.clip(best.x[independent] + scale * step, lower, upper)
            x[independent] = target
            at_bound = np.any((target <= lower) & (step < 0) | (target >= upper) & (step > 0))
            try:
                trial = self._restore(x, dependent)
            except RestorationFailure:
                cuts += 1
                if cuts > self.options["max_step_cuts"]:
                    break
                scale *= 0.5
                continue
            if trial.merit < best.merit:
                position += scale
                trail.append((position, trial.merit))
                best, improving = trial, improving + 1
                if at_bound:
                    break
                continue
            if best is point:                  # the first step overshoots: a shorter one
                scale *= 0.5
                continue
            trail.append((position + scale, trial.merit))
            break
        self._line_scale = min(1.0, 2.0 * scale) if improving >= 3 else scale
        if self.options["refine"] and len(trail) >= 3 and best is not point:
            best = self._parabola(best, trail, point, dependent, independent, step) or best
        return None if best is point else best

    def _parabola(self, best, trail, origin, dependent, independent, step):
        """Minimum of the parabola through the best step and its neighbours, tried once."""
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
        x = origin.x.copy()
        lower = np.array([self._entries[i].lower for i in independent])
        upper = np.array([self._entries[i].upper for i in independent])
        x[independent] = np.clip(origin.x[independent] + vertex * step, lower, upper)
        try:
            trial = self._restore(x, dependent)
        except RestorationFailure:
            return None
        return trial if trial.merit < best.merit else None

    # -- bookkeeping --------------------------------------------------------------------------------

    def _accept(self, point, dependent, delta):
        """Record an accepted (trimmed) iterate: the model is re-run there if it is elsewhere."""
        if not np.array_equal(self._current_x()[: len(self._design_entries)], point.x[: len(self._design_entries)]):
            self._set_x(point.x[: len(self._design_entries)])
        with RecordingDebugging(self._get_name(), self.iter_count, self):
            self._run_solve_nonlinear()
        self._last_point, self._last_dependent = point, dependent
        objective = float(np.atleast_1d(next(iter(self.get_objective_values(driver_scaling=False).values())))[0])
        dependent_set = set(int(i) for i in dependent)
        row = {"iteration": self.iter_count, "objective": objective,
               "independents": {e.label: float(point.x[i]) for i, e in enumerate(self._entries)
                                if i not in dependent_set},
               "dependents": {self._entries[i].label: float(point.x[i]) for i in dependent},
               "delta": None if delta is None else float(delta) / self._objective_scale(),
               "function_calls": self._problem().model.iter_count - self._calls0,
               "penalty": self._penalty if self._inequalities and self.options["inequality"] == "penalty" else None,
               "max_residual": float(np.max(np.abs(point.residual), initial=0.0)),
               "max_violation": float(np.max(np.maximum(point.inequality, 0.0), initial=0.0))}
        self.history.append(row)
        if self.options["disp"]:
            print(f"GRG {self.iter_count:3d}  objective {objective:.8g}  calls {row['function_calls']}")
        self.iter_count += 1

    def _objective_scale(self):
        meta = self._objs[self._objective_name()]
        value = meta.get("total_scaler", meta.get("scaler"))
        return 1.0 if value is None else float(np.atleast_1d(value)[0])

    def _finish(self):
        """Leave the model at the last accepted iterate."""
        last = self._last_point
        if not np.array_equal(self._current_x()[: len(self._design_entries)], last.x[: len(self._design_entries)]):
            self._set_x(last.x[: len(self._design_entries)])
            self._run_solve_nonlinear()
        self.result.iter_count = self.iter_count

    def history_table(self, precision: int = 4) -> str:
        """The iteration history as the thesis prints it (Tables 3-10): iteration, objective,
        independents, dependents, delta, cumulative function calls."""
        if not self.history:
            return ""
        first = self.history[0]
        columns = ["Iteration", "Objective"] + list(first["independents"]) + list(first["dependents"]) \
            + ["delta", "Function"]
        lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        for row in self.history:
            values = {**row["independents"], **row["dependents"]}
            cells = [str(row["iteration"]), f"{row['objective']:.{precision}f}"]
            cells += [f"{values.get(name, float('nan')):.{precision}g}" for name in columns[2:-2]]
            cells += ["" if row["delta"] is None else f"{row['delta']:.{precision}g}", str(row["function_calls"])]
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def _violation_form(value, kind, bound):
    """An inequality as ``g <= 0`` (scaled units)."""
    return value - bound if kind == "upper" else bound - value


def _finite_or(value, default):
    if value is None:
        return default
    value = np.asarray(value, dtype=float)
    return np.where(np.abs(value) >= 1e29, default, value)


def _span(entry, value):
    """The range of a variable (its bounds' distance; with an open bound, max(|x|, 1))."""
    if np.isfinite(entry.lower) and np.isfinite(entry.upper):
        return max(entry.upper - entry.lower, 1e-12)
    return max(abs(value), 1.0)
