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

import numpy as np

from .driver_core import DriverCore, bound_array
from .feasibility import infeasibility_message
from .grg_inequalities import InequalityHandling
from .grg_line_search import LineSearch
from .grg_options import declare_grg_options
from .grg_kernels import (
    Entry,
    Point,
    RestorationFailure,
    conditioning,
    history_table,
    minimum_norm_restoration,
    newton_restoration,
    pivoted_partition,
    reduced_gradient,
    span,
    spans,
    with_slack_rows,
)


class GRGDriver(InequalityHandling, LineSearch, DriverCore):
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

    SUPPORTS = {"inequality_constraints": True, "equality_constraints": True, "two_sided_constraints": True,
                "linear_constraints": True, "integer_design_vars": True, "distributed_design_vars": True}
    # (discrete design variables are refused in _setup_driver with a message naming the variable)

    def _declare_options(self):
        declare_grg_options(self.options)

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
            lower, upper = bound_array(meta["lower"], size, -np.inf), bound_array(meta["upper"], size, np.inf)
            for k in range(size):
                self._entries.append(Entry(name, k if size > 1 else -1, float(lower[k]), float(upper[k])))
        self._scale_setup()
        self._rows = self._constraint_rows()
        entries = [(name, k) for name, meta in self._cons.items() for k in range(meta["size"])]
        described = [(*entries[i], label.rsplit(" ", 1)[1], float(bound))          # (name, index, kind, scaled bound)
                     for i, bound, label in zip(self._rows.index, self._rows.bound, self._rows.labels)]
        self._inequalities, self._equalities = described[: self._rows.n_inequality], described[self._rows.n_inequality:]
        self._n_design = len(self._entries)
        self._use_slacks(range(len(self._inequalities)) if self.options["inequality"] == "slack" else [])

    def _scale_setup(self):
        """Scalers of the design variables (scaled = (physical + adder) * scaler), to take the
        driver-scaled total derivatives per physical variable."""
        def scaler(meta):
            value = meta.get("total_scaler", meta.get("scaler"))
            return np.ones(meta["size"]) if value is None else np.broadcast_to(value, (meta["size"],)).astype(float)

        self._dv_scaler = {name: scaler(meta) for name, meta in self._designvars.items()}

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
        with self._model_case(self._get_name(), record=False) as case:
            pass
        if not case.success:
            raise RestorationFailure(f"model evaluation failed: {case.error}")
        objective = self._objective_value()
        rows = self._rows.of(self._flat_constraints())
        inequality, residual = rows[: self._rows.n_inequality], list(rows[self._rows.n_inequality:])
        if self._slacked.size:
            slacks = x[self._n_design:]
            residual += list(inequality[self._slacked] + slacks)    # g + s = 0 with g <= 0 feasible, s >= 0
        point = Point(x.copy(), objective, np.array(residual), inequality)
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
            h = self.options["fd_step"] * max(abs(point.x[j]), span(e, point.x[j]), 1e-12)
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
        """Append the slack equalities' rows (:func:`with_slack_rows`)."""
        return with_slack_rows(J, len(self._equalities), self._slacked, self._n_design)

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
        """``given`` dependents and as many more as the equalities need (:func:`pivoted_partition`)."""
        return pivoted_partition(J_h, x, self._entries, given, self._n_design)

    def _conditioning(self, J_h, dependent, x):
        """Smallest singular value of the span-scaled J_D of a partition."""
        return conditioning(J_h, dependent, self._entries, x)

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
                    raise ValueError(f"{self.msginfo}: dependent variable {name!r} (index {k}) is not a "
                                     "design variable")
                dependent.append(labels[(name, k)])
        if len(dependent) != n_h or len(set(dependent)) != n_h:
            raise ValueError(f"{self.msginfo}: {len(set(dependent))} distinct dependent variables given for {n_h} "
                             f"equality constraints (slack equalities included); they must match one to one")
        return np.array(sorted(dependent))

    def _restore(self, x, dependent):
        """Newton-Raphson on the dependent entries of ``x`` (Eq. 3.12) until the equalities hold;
        raises RestorationFailure."""
        return newton_restoration(self._evaluate, self._jacobian, x, dependent, self._entries,
                                  len(self._equalities) + self._slacked.size, maxiter=self.options["newton_maxiter"],
                                  jacobian_reuse=self.options["jacobian_reuse"], tol=self.options["feasibility_tol"])

    def _phase_one(self, point):
        """A feasible start when the dependents alone cannot reach one (minimum-norm Newton on
        every entry)."""
        return minimum_norm_restoration(self._evaluate, self._jacobian, point, self._entries,
                                        maxiter=self.options["newton_maxiter"], tol=self.options["feasibility_tol"])

    # -- reduced gradient -----------------------------------------------------------------------------

    def _reduced_gradient(self, point, dependent):
        """Reduced gradient of the merit function with respect to the independent entries
        (Eq. 3.11) and the constraint Jacobian of the partition."""
        J = self._jacobian(point)
        penalized = self.options["inequality"] == "penalty" and self._inequalities
        try:
            grad, independent = reduced_gradient(J, point, dependent, len(self._entries),
                                                 self._penalty if penalized else None, self._penalized)
        except np.linalg.LinAlgError:
            names = ", ".join(self._entries[i].label for i in dependent)
            raise RestorationFailure(f"the dependent variables ({names}) do not determine the equalities: "
                                     "J_D is singular") from None
        return grad, independent, J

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
            widths = spans(self._entries, point.x, independent)
            scaled_gradient = grad * widths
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
            step = self._clipped_step(direction * widths, widths, independent)
            best = self._line_search(point, dependent, independent, step)
            if best is None:
                # the step test of the thesis' three: say how far from stationary the point is
                largest = np.max(np.abs(scaled_gradient[free]), initial=0.0)
                self.message = (f"line search found no descent (step below tolerance); the largest span-scaled "
                                f"reduced-gradient component is {largest:.3g} (gradient_tol "
                                f"{self.options['gradient_tol']:.3g})")
                return False
            delta = point.merit - best.merit
            moved = np.abs(best.x[independent] - point.x[independent]) / widths
            point = best
            self._accept(point, dependent, delta)
            if abs(delta) <= self.options["objective_tol"]:
                self.message = "objective change below tolerance"
                return False
            if np.max(moved, initial=0.0) <= self.options["step_tol"]:
                self.message = "step below tolerance"
                return False

    # -- bookkeeping --------------------------------------------------------------------------------

    def _accept(self, point, dependent, delta):
        """Record an accepted (trimmed) iterate: the model is re-run there if it is elsewhere."""
        if not np.array_equal(self._current_x()[: len(self._design_entries)], point.x[: len(self._design_entries)]):
            self._set_x(point.x[: len(self._design_entries)])
        iteration = self.iter_count
        with self._model_case(self._get_name()) as case:       # recorded; advances iter_count
            pass
        if not case.success:
            raise case.error
        self._last_point, self._last_dependent = point, dependent
        objective = self._objective_value(driver_scaling=False)
        dependent_set = set(int(i) for i in dependent)
        row = {"iteration": iteration, "objective": objective,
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
            print(f"GRG {iteration:3d}  objective {objective:.8g}  calls {row['function_calls']}")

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
        return history_table(self.history, precision)


