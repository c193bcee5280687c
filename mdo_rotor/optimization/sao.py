"""Sequential approximate optimization (SAO): the optimization loop of seed 001 (Chattopadhyay &
McCarthy, chapter III "Approximation Techniques", Eqs. 17-18, and chapter V "Optimization
Implementation", Eqs. 32-33) as an OpenMDAO driver for any problem with continuous design
variables, one objective and any equality, inequality or two-sided constraints.

Each cycle at ``x_k``: one exact analysis with exact total derivatives (the seed used forward
differences of 0.1 %); an optional ``cycle_callback`` (the K-S normalisation of seed Eq. 5) and
the analysis again; the objective (or, with ``composite_objective``, its responses, composed
exactly) and every constraint approximated about ``x_k`` (linear, Eqs. 17-18; two-point
exponential, Eqs. 32-33; reciprocal; conservative: :mod:`.approximations`); the approximate
problem solved within the move limits and the bounds (:mod:`.sao_subproblems`: HiGHS when all is
linear, SLSQP otherwise, with an elastic step when the approximate constraints cannot hold); one
exact analysis at the candidate, accepted when it lowers the exact-penalty merit ``f + mu v`` by
1 % of the predicted decrease, else (or after a failed analysis) the move limits shrink and the
subproblem is solved again with the same approximations. The move-limit schedule, the merit's
``mu``, the restoration step and the three convergence tests are documented in
docs/theory/optimization_sao.md.

``success`` needs convergence and every constraint within ``feasibility_tol`` at the final design,
read from the model; an infeasible end names the largest violation in ``message``. Design
variables, objective and constraints are in driver scaling (as OpenMDAO's own drivers see them);
move limits, their floor and the tolerances are in those units. A two-point or reciprocal term
needs ``x_n / x_(k,n) > 0``: a variable whose box reaches zero or beyond is approximated linearly
for that step.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import openmdao.api as om
from openmdao.core.driver import RecordingDebugging

from . import approximations
from .driver_core import DriverCore, affine
from .feasibility import infeasibility_message
from .sao_options import declare_sao_options
from .sao_subproblems import (ComposedApproximation, least_squares_multipliers, nearest_feasible, solve_linear,
                              solve_nonlinear)
_ACCEPTANCE = 0.01           # accepted: actual merit decrease >= this fraction of the predicted one
_REALIZED = 0.5              # a fall in violation at least this fraction of the predicted one prices the merit's mu
_NO_MOVE = 1e-9              # a step below this fraction of every box width does not move


@dataclass
class _Point:
    """An analysed design: driver-scaled design vector, objective, constraint rows (inequalities
    ``g <= 0`` first, then equalities ``h = 0``), largest violation, the recorded case and, with a
    composite objective, its responses (model units)."""
    x: np.ndarray
    objective: float
    rows: np.ndarray
    violation: float
    case: str | None
    responses: np.ndarray | None = None


@dataclass
class _Step:
    """A solution of the approximate problem: the design, the objective and largest violation
    the approximations predict there, their Lagrange multipliers (one per row) and the relative
    residual of the stationarity condition."""
    x: np.ndarray
    objective: float
    violation: float
    multipliers: np.ndarray
    stationarity: float


class SAODriver(DriverCore):
    """Sequential approximate optimization with move limits (seed 001, Eqs. 17-18 and 32-33).

    Options: :func:`~mdo_rotor.optimization.sao_options.declare_sao_options` (and the table in
    docs/theory/optimization_sao.md).

    After ``run_driver``: ``history``, one dict per cycle:

    - ``cycle``; ``objective`` (unscaled, in the objective's driver units) and
      ``objective_scaled``; ``max_violation`` (largest constraint violation, driver scaling);
    - ``design`` (name -> unscaled values in the design variables' driver units) and ``x`` (the
      driver-scaled vector);
    - ``move_limit`` (the largest per-variable limit at the start of the cycle) and
      ``move_limits`` (all of them);
    - ``predicted_objective`` and ``predicted_violation``: what the previous cycle's
      approximations predicted at this design (None at cycle 0);
    - ``penalty`` (the merit's ``mu``), ``analyses`` (cumulative exact analyses), ``rejected``
      and ``failed`` (candidates of the previous cycle's search), ``case`` (the name of the
      cycle's recorded case);

    ``message`` (why it stopped) and ``converged``.

    Recording: each cycle's point is recorded by the driver's recorders as a case whose ``msg``
    reads ``cycle k: objective ..., max violation ..., move limit ...`` (no analysis is spent on
    it: the model is at that point). With ``record_analyses`` (default) every exact analysis is
    a case too, so an accepted candidate appears twice, as its analysis and as the next cycle's
    point: a failed analysis with ``success`` 0 and the error in ``msg``, the others with their
    role (``start``, ``normalised``, ``candidate``, ``restoration``, ``final``) in ``msg``.
    """

    SUPPORTS = {"inequality_constraints": True, "equality_constraints": True, "two_sided_constraints": True,
                "linear_constraints": False}

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.converged = False
        self._model_at = None

    def _declare_options(self):
        declare_sao_options(self.options)

    def _get_name(self):
        return "SAO"

    def _setup_driver(self, problem):
        super()._setup_driver(problem)
        if len(self._objs) > 1:
            raise RuntimeError(f"{self.msginfo}: one objective is needed; got {len(self._objs)} "
                               f"({', '.join(self._objs)}). Combine them with a multiobjective formulation.")
        linear = [name for name, meta in self._cons.items() if meta["linear"]]
        if linear:
            raise RuntimeError(f"{self.msginfo}: constraint {', '.join(linear)} is declared linear=True, which this "
                               f"driver does not take; add it without linear=True (a linear function's linear and "
                               f"two-point approximations are exact)")

    # -- set-up of a run ------------------------------------------------------------------------

    def _check_options(self):
        opts = self.options
        if opts["move_limit_min"] > opts["move_limit"]:
            raise ValueError(f"{self.msginfo}: move_limit_min ({opts['move_limit_min']}) exceeds move_limit "
                             f"({opts['move_limit']})")
        if opts["subproblem"] == "linprog" and opts["approximation"] != "linear":
            raise ValueError(f"{self.msginfo}: subproblem='linprog' needs approximation='linear'; "
                             f"'{opts['approximation']}' is non-linear after the first cycle")

    def _prepare(self):
        """Design-vector bounds and the constraint rows of this run (driver scaling)."""
        design = self._flat_design()
        self._dv_names = list(design.names)
        self._lower, self._upper, self._dv_slope = design.lower, design.upper, design.slope
        if self.options["move_limit_type"] == "range":
            unbounded = [label for label, lo, hi in zip(design.labels, self._lower, self._upper)
                         if not np.isfinite(hi - lo)]
            if unbounded:
                raise ValueError(f"{self.msginfo}: move_limit_type='range' needs finite bounds; design variable "
                                 f"{', '.join(unbounded)} is unbounded")
        self._rows = self._constraint_rows()
        self._n_inequality = self._rows.n_inequality
        self._row_index, self._row_sign = self._rows.index, self._rows.sign
        slope, intercept = affine(next(iter(self._objs.values())), 1)
        self._objective_slope, self._objective_intercept = float(slope[0]), float(intercept[0])
        self._composite = self.options["composite_objective"]
        self._composite_names = [] if self._composite is None else list(self._composite.responses)

    # -- analyses -------------------------------------------------------------------------------

    def _analyze(self, x, role):
        """The exact analysis at ``x`` (recorded with ``record_analyses``). Returns (point, None)
        or (None, reason)."""
        self._set_scaled_design(x)
        point, failure = None, None
        record = self.options["record_analyses"]
        with self._model_case(self._get_name(), record=record, role=role, relevant_only=True) as case:
            if case.success:
                coordinate = self._recording_iter.get_formatted_iteration_coordinate() if record else None
                point = self._read_point(x, coordinate)
                if not (np.isfinite(point.objective) and np.all(np.isfinite(point.rows))):
                    point, failure = None, "non-finite objective or constraint values"
                    case.success, case.message = False, f"{role}: {failure}"
            else:
                failure = f"AnalysisError: {case.error}"
        self._analyses += 1
        self._model_at = point
        return point, failure

    def _read_point(self, x, case):
        rows = self._rows.of(self._flat_constraints())
        point = _Point(np.array(x, dtype=float), self._objective_value(), rows, self._rows.violation(rows), case)
        if self._composite is not None:
            problem = self._problem()
            point.responses = np.concatenate([np.atleast_1d(problem.get_val(name)).ravel()
                                              for name in self._composite_names])
            self._check_composite(point)
        return point

    def _check_composite(self, point):
        """The composite must reproduce the problem's objective (else its approximation would
        describe another function)."""
        value, _ = self._composite.compose(point.responses)
        expected = self._objective_slope * value + self._objective_intercept
        if np.isfinite(point.objective) and not np.isclose(expected, point.objective, rtol=1e-9, atol=1e-12):
            raise RuntimeError(f"{self.msginfo}: composite_objective gives {expected:.12g} (driver scaling) but the "
                               f"objective '{next(iter(self._objs))}' is {point.objective:.12g}; it must compose the "
                               f"objective from its responses {self._composite_names}")

    def _gradients(self):
        """Exact totals at the model's point, in driver scaling: objective gradient (n,), row
        gradients (m, n) and the composite responses' gradients (model units per scaled x).

        Without a composite objective the objective and constraints come from the driver's own
        total Jacobian (OpenMDAO applies units and scaling). With one, its responses are no
        driver responses: one ``compute_totals`` of the problem in model units gives them with the
        driver's responses, which are then scaled here (``driver_core.affine``). One call for all,
        so that a model whose totals are approximated (``approx_totals``: one analysis per design
        variable) is perturbed once per cycle and always for the same outputs."""
        if self._composite_names:
            names = [next(iter(self._objs)), *self._cons]
            problem = self._problem()
            raw = problem.compute_totals(of=list(dict.fromkeys(names + list(self._composite_names))),
                                         wrt=self._dv_names, return_format="dict", driver_scaling=False)

            def unscaled(name):                 # model units per driver-scaled design variable
                return np.hstack([np.atleast_2d(raw[name][dv]) for dv in self._dv_names]) / self._dv_slope[None, :]

            def block(name):                    # a driver response: its own units and scaling
                rows = unscaled(name)
                slope, _ = affine(self._responses[name], rows.shape[0])
                return slope[:, None] * rows
        else:
            totals = self._compute_totals(return_format="dict", driver_scaling=True)

            def block(name):
                return np.hstack([np.atleast_2d(totals[name][dv]) for dv in self._dv_names])

        grad_f = block(next(iter(self._objs)))[0]
        n = grad_f.size
        grad_con = np.vstack([block(name) for name in self._cons]) if self._cons else np.zeros((0, n))
        grad_rows = self._row_sign[:, None] * grad_con[self._row_index]
        grad_responses = None
        if self._composite_names:
            grad_responses = np.vstack([unscaled(name) for name in self._composite_names])
            if grad_responses.shape != (self._model_at.responses.size, n):
                raise RuntimeError(f"{self.msginfo}: the derivatives of the composite responses "
                                   f"{self._composite_names} have shape {grad_responses.shape}; their values have "
                                   f"{self._model_at.responses.size} entries (name whole outputs that are not "
                                   f"driver responses)")
        return grad_f, grad_rows, grad_responses

    def _begin_cycle(self, point):
        """The cycle's point: ``point``, or with a callback the analysis after it ran."""
        callback = self.options["cycle_callback"]
        if callback is None:
            return point
        callback(self._problem())
        again, failure = self._analyze(point.x, "normalised")
        if again is None:
            raise RuntimeError(f"{self.msginfo}: the analysis after the cycle callback failed at a design that had "
                               f"just been analysed ({failure})")
        return again

    # -- the approximate problem ----------------------------------------------------------------

    def _box(self, x0, move):
        if self.options["move_limit_type"] == "range":
            half = move * (self._upper - self._lower)
        else:
            half = move * np.maximum(np.abs(x0), self.options["move_limit_floor"])
        return np.maximum(self._lower, x0 - half), np.minimum(self._upper, x0 + half)

    def _approximations(self, point, gradients, previous, lower, upper):
        """The approximate objective and rows about ``point`` (Eqs. 17-18 or 32-33), non-linear
        terms only for variables whose box keeps the sign of ``x``."""
        kind, bounds = self.options["approximation"], self.options["exponent_bounds"]
        eligible = ((point.x > 0.0) & (lower > 0.0)) | ((point.x < 0.0) & (upper < 0.0))
        grad_f, grad_rows, grad_responses = gradients
        x_prev, prev = (None, (None, None, None)) if previous is None else (previous[0].x, previous[1])

        def build(values, grads, grads_prev):
            return approximations.build(kind, point.x, values, np.reshape(grads, (np.size(values), point.x.size)),
                                        x_prev, grads_prev, bounds, eligible)

        rows = build(point.rows, grad_rows, prev[1])
        if self._composite is None:
            objective = build([point.objective], grad_f, None if prev[0] is None else prev[0][None, :])
        else:
            objective = ComposedApproximation(build(point.responses, grad_responses, prev[2]),
                                               self._composite.compose, self._objective_slope,
                                               self._objective_intercept)
        return objective, rows

    def _solve(self, objective, rows, x0, lower, upper):
        """The approximate subproblem in the box, as a :class:`_Step`."""
        method = self.options["subproblem"]
        if method == "linprog" or (method == "auto" and objective.is_linear and rows.is_linear):
            x = solve_linear(objective, rows, self._n_inequality, x0, lower, upper)
        else:
            x = solve_nonlinear(objective, rows, self._n_inequality, x0, lower, upper,
                                 self.options["subproblem_maxiter"], self.options["subproblem_tol"])
        violation = self._rows.violation(rows(x))
        multipliers, stationarity = least_squares_multipliers(objective, rows, self._n_inequality, x, lower, upper,
                                                               allowed=violation)
        return _Step(x, float(objective(x)[0]), violation, multipliers, stationarity)

    def _update_penalty(self, step, current):
        """``mu`` of the merit ``f + mu v``: at least twice the multipliers' sum (an exact penalty)
        and, when the step trades objective for feasibility, twice that rate."""
        mu = max(self._penalty, 2.0 * float(np.sum(np.abs(step.multipliers))))
        gain = current.violation - step.violation
        if gain > 0.0 and step.objective > current.objective:
            mu = max(mu, 2.0 * (step.objective - current.objective) / gain)
        self._penalty = mu

    def _acceptable(self, candidate, current, step):
        """The merit test. A candidate that delivers at least half the fall in violation that the
        approximations predicted, at a cost in objective, first raises ``mu`` to twice that
        actual rate: the approximations can miss the objective's curvature (at a stationary
        point of the objective a linear one predicts no cost at all), and a merit that prices
        feasibility at nothing refuses every step towards it."""
        gain, cost = current.violation - candidate.violation, candidate.objective - current.objective
        if gain > 0.0 and cost > 0.0 and gain >= _REALIZED * (current.violation - step.violation):
            self._penalty = max(self._penalty, 2.0 * cost / gain)
        mu = self._penalty
        merit = current.objective + mu * current.violation
        actual = merit - (candidate.objective + mu * candidate.violation)
        predicted = merit - (step.objective + mu * step.violation)
        return actual > 0.0 and actual >= _ACCEPTANCE * max(predicted, 0.0)

    def _restore(self, current, gradients):
        """The nearest design satisfying the linearized constraints (within the bounds and the
        initial move limits), accepted when its violation is lower. None if it is not."""
        move = np.full(current.x.size, float(self.options["move_limit"]))
        lower, upper = self._box(current.x, move)
        rows = approximations.linear(current.x, current.rows, np.reshape(gradients[1], (current.rows.size, -1)))
        x = nearest_feasible(rows, self._n_inequality, current.x, lower, upper)
        if np.array_equal(x, current.x):
            return None, None
        candidate, _ = self._analyze(x, "restoration")
        if candidate is not None and candidate.violation < current.violation:
            linear_objective = current.objective + float(gradients[0] @ (x - current.x))
            return candidate, _Step(x, linear_objective, self._rows.violation(rows(x)), np.zeros(rows.values.size), 0.0)
        return None, None

    # -- the cycles -----------------------------------------------------------------------------

    def run(self):
        """Run the cycles; returns the failure flag (True when not converged to a feasible design)."""
        self.result.reset()
        self._check_options()
        self._check_for_missing_objective()
        self._check_for_invalid_desvar_values()
        self._prepare()
        self.history, self.message, self.converged = [], "", False
        self.iter_count, self._analyses, self._total_jac, self._penalty = 0, 0, None, 0.0
        opts = self.options
        values = self.get_design_var_values()
        x = np.clip(np.concatenate([np.atleast_1d(values[n]).ravel() for n in self._dv_names]),
                    self._lower, self._upper)
        current, failure = self._analyze(x, "start")
        if current is None:
            raise om.AnalysisError(f"{self.msginfo}: the analysis at the starting design failed ({failure})")
        current = self._begin_cycle(current)
        move = np.full(x.size, float(opts["move_limit"]))
        previous, last_step, step, quiet, rejected, failed = None, None, None, 0, 0, 0
        while True:
            self._log_cycle(current, move, step, rejected, failed)
            if current.violation <= opts["feasibility_tol"] and quiet >= opts["converge_cycles"]:
                self._stop(True, f"objective changed by less than tol in {quiet} consecutive cycles")
                break
            if len(self.history) > opts["maxiter"]:
                self._stop(False, f"{opts['maxiter']} cycles")
                break
            try:
                gradients = self._gradients()
            except om.AnalysisError as error:
                self._stop(False, f"derivatives failed at cycle {len(self.history) - 1}: {error}")
                break
            candidate, step, move, rejected, failed, stop = self._search(current, gradients, previous, move)
            if candidate is None:
                self._stop(*stop)
                break
            small = abs(candidate.objective - current.objective) <= opts["tol"] * max(abs(current.objective), 1.0)
            quiet = quiet + 1 if small and candidate.violation <= opts["feasibility_tol"] else 0
            # the schedule: oscillating variables and, with a decay, every variable
            delta = candidate.x - current.x
            if last_step is not None:
                reversed_ = delta * last_step < 0.0
                move[reversed_] *= opts["move_limit_shrink"]
            move = np.maximum(move * opts["move_limit_decay"], opts["move_limit_min"])
            last_step, previous = delta, (current, gradients)
            current = self._begin_cycle(candidate)
        if self._model_at is not current:
            final, failure = self._analyze(current.x, "final")
            if final is None:
                raise RuntimeError(f"{self.msginfo}: the analysis failed at the final design, which had been "
                                   f"analysed before ({failure})")
        self.result.iter_count = len(self.history) - 1          # cycles completed
        infeasible = infeasibility_message(self, opts["feasibility_tol"])
        if infeasible is not None:                              # success only at a feasible design
            self.converged = False
            self.message = f"{self.message}; {infeasible}" if self.message else infeasible
        return not (self.converged and infeasible is None and current.violation <= opts["feasibility_tol"])

    def _search(self, current, gradients, previous, move):
        """Approximate problems from ``current``, shrinking the move limits, until a candidate is
        accepted. Returns (candidate or None, its step, move limits, rejected, failed,
        (converged, message) when it stops)."""
        opts = self.options
        rejected = failed = 0
        move = move.copy()
        feasible = current.violation <= opts["feasibility_tol"]
        while True:
            if opts["max_analyses"] is not None and self._analyses >= opts["max_analyses"]:
                return None, None, move, rejected, failed, (False, f"{opts['max_analyses']} analyses")
            at_minimum = bool(np.all(move <= opts["move_limit_min"] * (1.0 + 1e-12)))
            lower, upper = self._box(current.x, move)
            objective, rows = self._approximations(current, gradients, previous, lower, upper)
            step = self._solve(objective, rows, current.x, lower, upper)
            widths = np.maximum(upper - lower, 1e-300)
            if np.max(np.abs(step.x - current.x) / widths) <= _NO_MOVE:
                if feasible and step.stationarity <= opts["kkt_tol"]:
                    return None, None, move, rejected, failed, (True, "the approximate problem does not move "
                                                                      "(KKT point)")
                outcome = "the approximate problem does not move"
            else:
                self._update_penalty(step, current)
                candidate, failure = self._analyze(step.x, "candidate")
                if candidate is not None and self._acceptable(candidate, current, step):
                    return candidate, step, move, rejected, failed, None
                if candidate is None:
                    failed += 1
                    outcome = f"the analysis failed ({failure})"
                else:
                    rejected += 1
                    outcome = "no better design"
            if at_minimum:
                if not feasible:
                    restored, restoration_step = self._restore(current, gradients)
                    if restored is not None:
                        return restored, restoration_step, move, rejected, failed, None
                converged = feasible and outcome == "no better design"
                return None, None, move, rejected, failed, (converged, f"{outcome} within the smallest move limits")
            move = np.maximum(move * opts["move_limit_shrink"], opts["move_limit_min"])

    def _stop(self, converged, message):
        self.converged, self.message = converged, message
        if self.options["disp"]:
            print(f"SAO: {message}")

    def _log_cycle(self, point, move, step, rejected, failed):
        """One history entry for the cycle's point, which the model holds, recorded as a case."""
        if self._model_at is not point:
            raise RuntimeError(f"{self.msginfo}: internal error, the model is not at the cycle's point")
        cycle = len(self.history)
        objective = float(np.atleast_1d(next(iter(self.get_objective_values(driver_scaling=False).values())))[0])
        design = {name: np.array(value, dtype=float, copy=True)
                  for name, value in self.get_design_var_values(driver_scaling=False).items()}
        move_limit = float(np.max(move))
        self._case_success = 1
        self._case_message = (f"cycle {cycle}: objective {objective:.10g}, max violation {point.violation:.3g}, "
                              f"move limit {move_limit:.6g}")
        with RecordingDebugging(self._get_name(), self.iter_count, self):
            case = self._recording_iter.get_formatted_iteration_coordinate()
        self.iter_count += 1
        entry = {"cycle": cycle, "objective": objective, "objective_scaled": point.objective,
                 "max_violation": point.violation, "design": design, "x": point.x.copy(),
                 "move_limit": move_limit, "move_limits": move.copy(),
                 "predicted_objective": None if step is None else step.objective,
                 "predicted_violation": None if step is None else step.violation,
                 "penalty": self._penalty, "analyses": self._analyses, "rejected": rejected, "failed": failed,
                 "case": case}
        self.history.append(entry)
        if self.options["disp"]:
            print(f"SAO cycle {cycle:3d}  objective {objective:.8g}  violation {point.violation:.3g}  "
                  f"move {move_limit:.3g}  analyses {self._analyses}")
