"""Sequential approximate optimization (SAO): the optimization loop of seed 001 (Chattopadhyay &
McCarthy, chapter III "Approximation Techniques", Eqs. 17-18, and chapter V "Optimization
Implementation", Eqs. 32-33) as an OpenMDAO driver for any problem with continuous design
variables, one objective and any equality, inequality or two-sided constraints.

Each cycle ``k``, at the design ``x_k``:

1. one exact analysis and the exact total derivatives of the objective and the constraints
   (``compute_totals``; the seed used forward differences of 0.1 %);
2. with ``cycle_callback``, the callback (e.g. the K-S normalisation of
   :mod:`mdo_rotor.optimization.multiobjective`, seed Eq. 5: ``F_k0`` and ``g_max`` frozen for
   the cycle), then the analysis again at the same design, which is the cycle's point;
3. the objective and every constraint replaced by an approximation about ``x_k``
   (:mod:`mdo_rotor.optimization.approximations`): the linear Taylor series (Eqs. 17-18), the
   two-point exponential approximation (Eq. 32, exponents by Eq. 33 from the gradients at
   ``x_k`` and ``x_(k-1)``, clipped to [-1, 1], linear at the first cycle and at singular
   points), or the reciprocal and conservative forms. With ``composite_objective`` (an object
   with ``responses``, output names, and ``compose(values) -> (objective, gradient)``: the K-S
   envelope and the global criterion of :mod:`~mdo_rotor.optimization.multiobjective`) the
   responses are approximated and composed exactly, as the seed's approximate analysis
   approximates the analysis outputs, not the formulation built on them;
4. the approximate problem solved within the move limits (the seed's "maximum fractional change
   of each design variable") and the bounds: scipy's ``linprog`` (HiGHS) when every approximation
   is linear, SLSQP otherwise. When the approximate constraints cannot all hold in the box, the
   step first minimizes their largest violation ``t`` and then the objective with ``t`` allowed
   (an elastic step);
5. one exact analysis at the candidate, accepted when it lowers the merit ``f + mu v`` (``v`` the
   largest constraint violation, ``mu`` at least twice the sum of the approximate problem's
   Lagrange multipliers and twice the rate at which a step trades objective for feasibility,
   predicted or realised, never decreasing: an exact penalty) by at least 1 % of the decrease the
   approximations predicted. A rejected candidate, or a failed analysis (``AnalysisError`` or
   non-finite values), shrinks every move limit by ``move_limit_shrink`` and step 4 repeats from
   ``x_k`` with the same approximations: no derivatives are spent on it and no number of a
   failed analysis is used. When the move limits are at ``move_limit_min`` and an infeasible
   ``x_k`` cannot be improved, a restoration step (the nearest point satisfying the linearized
   constraints) is tried before giving up.

Move-limit schedule (the seed's "variable move limit procedure": "initially larger movements of
the order of 10-25 percent of the design variable values", then "as small as 0.1 percent" near
the optimum; its rule is not printed): per variable, the limit starts at ``move_limit``; it is
multiplied by ``move_limit_decay`` after every cycle (a fixed geometric schedule; 1 disables
it), by ``move_limit_shrink`` after a rejected or failed candidate (all variables) and after an
accepted step that reverses the direction of the variable's previous step (oscillation between
vertices of the linearized problem); it never falls below ``move_limit_min`` and never grows.
``fractional`` limits give ``|dx_n| <= m_n max(|x_n|, move_limit_floor)``; ``range`` limits give
``|dx_n| <= m_n (upper_n - lower_n)`` (finite bounds needed).

Convergence, tested at each cycle's point (documented in docs/theory/optimization_sao.md):

- the objective changed by at most ``tol * max(|f|, 1)`` in each of the last ``converge_cycles``
  cycles with the design feasible (violation <= ``feasibility_tol``); the change is taken within a
  cycle, both values under that cycle's normalisation, so that a callback that redefines the
  objective each cycle is handled;
- the approximate problem does not move from a feasible design at which it is stationary (the
  relative KKT residual of the exact gradients is at most ``kkt_tol``: the approximations match
  values and gradients there);
- no acceptable design exists from a feasible design within the smallest move limits.

``maxiter`` cycles or ``max_analyses`` analyses end the run unconverged (``success`` False).
``success`` needs convergence and every constraint within ``feasibility_tol`` at the final design,
read from the model; an infeasible end names the largest violation in ``message``.

Units: design variables, objective and constraints are in driver scaling (``units``, ``ref``/
``ref0``/``scaler``/``adder`` of ``add_design_var``, ``add_objective``, ``add_constraint``), as
OpenMDAO's own drivers see them; move limits, their floor and the tolerances are in those units.
The approximations are built in the scaled variables: with ``ref0``/``adder`` zero (the default)
those are the model's variables times a constant, so a monomial stays a monomial. A two-point or
reciprocal term needs ``x_n / x_(k,n) > 0``: a variable whose box reaches zero or beyond is
approximated linearly for that step.
"""

from __future__ import annotations

import contextlib
import numbers
from dataclasses import dataclass

import numpy as np
import openmdao.api as om
from openmdao.core.driver import Driver, RecordingDebugging
from scipy.optimize import Bounds, linprog, lsq_linear, minimize

from . import approximations
from .feasibility import infeasibility_message

_UNBOUNDED = 1.0e29          # |bound| at or beyond this is no bound (OpenMDAO's INF_BOUND is 1e30)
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


def _number(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _fraction_in_unit_interval(name, value):
    if not (_number(value) and 0.0 < value < 1.0):
        raise ValueError(f"option '{name}' must lie strictly between 0 and 1; got {value!r}")


def _fraction_up_to_one(name, value):
    if not (_number(value) and 0.0 < value <= 1.0):
        raise ValueError(f"option '{name}' must lie in (0, 1]; got {value!r}")


def _positive(name, value):
    if not (_number(value) and value > 0.0 and np.isfinite(value)):
        raise ValueError(f"option '{name}' must be a positive number; got {value!r}")


def _non_negative(name, value):
    if not (_number(value) and value >= 0.0 and np.isfinite(value)):
        raise ValueError(f"option '{name}' must be a non-negative number; got {value!r}")


def _callable_or_none(name, value):
    if value is not None and not callable(value):
        raise ValueError(f"option '{name}' must be callable (it is called with the problem); got {value!r}")


def _composite_or_none(name, value):
    if value is not None and not (hasattr(value, "responses") and callable(getattr(value, "compose", None))):
        raise ValueError(f"option '{name}' needs an object with 'responses' (output names) and 'compose(values)' "
                         f"(objective and its gradient); got {value!r}")


def _exponent_bounds(name, value):
    try:
        approximations.exponent_bounds(value)
    except ValueError as error:
        raise ValueError(f"option '{name}': {error}") from None


class SAODriver(Driver):
    """Sequential approximate optimization with move limits (seed 001, Eqs. 17-18 and 32-33).

    Options: see ``_declare_options`` (and the table in docs/theory/optimization_sao.md).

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

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.supports["optimization"] = True
        self.supports["inequality_constraints"] = True
        self.supports["equality_constraints"] = True
        self.supports["two_sided_constraints"] = True
        self.supports["linear_constraints"] = False
        self.supports["gradients"] = True
        self.supports["multiple_objectives"] = False
        self.supports["integer_design_vars"] = False
        self.supports["distributed_design_vars"] = False
        self.supports._read_only = True
        self.history: list[dict] = []
        self.message = ""
        self.converged = False
        self._case_success, self._case_message = 1, ""
        self._model_at = None

    def _declare_options(self):
        declare = self.options.declare
        number = (int, float)
        declare("maxiter", types=int, default=50, lower=1, desc="cycles (analysis with derivatives) at most")
        declare("max_analyses", types=int, default=None, allow_none=True, lower=1,
                desc="exact analyses at most (rejected and failed candidates included)")
        declare("approximation", default="exponential", values=approximations.KINDS,
                desc="linear (Eqs. 17-18), two-point exponential (Eqs. 32-33), reciprocal or conservative "
                     "(Starnes-Haftka)")
        declare("exponent_bounds", default=(-1.0, 1.0), check_valid=_exponent_bounds,
                desc="clipping range of the two-point exponents (the seed's [-1, 1])")
        declare("move_limit", types=number, default=0.2, check_valid=_positive,
                desc="initial move limit (fraction of the variable or of its range; the seed: 10-25 %)")
        declare("move_limit_type", default="fractional", values=("fractional", "range"),
                desc="move limits as a fraction of max(|x|, move_limit_floor) or of upper - lower")
        declare("move_limit_floor", types=number, default=0.1, check_valid=_positive,
                desc="fractional move limits of variables near zero use this magnitude (driver scaling)")
        declare("move_limit_shrink", types=number, default=0.5, check_valid=_fraction_in_unit_interval,
                desc="factor on the move limits after a rejected candidate, a failed analysis or an oscillation")
        declare("move_limit_decay", types=number, default=1.0, check_valid=_fraction_up_to_one,
                desc="factor on every move limit after every cycle (a fixed schedule; 1: none)")
        declare("move_limit_min", types=number, default=1e-3, check_valid=_positive,
                desc="smallest move limit (the seed went down to 0.1 %)")
        declare("tol", types=number, default=1e-6, check_valid=_non_negative,
                desc="objective change per cycle, relative to max(|f|, 1) (driver scaling), for convergence")
        declare("converge_cycles", types=int, default=3, lower=1,
                desc="consecutive feasible cycles within tol for convergence")
        declare("kkt_tol", types=number, default=1e-6, check_valid=_non_negative,
                desc="relative KKT residual of a feasible design at which the approximate problem does not move")
        declare("feasibility_tol", types=number, default=1e-6, check_valid=_non_negative,
                desc="largest constraint violation of a feasible design (driver scaling)")
        declare("subproblem", default="auto", values=("auto", "SLSQP", "linprog"),
                desc="approximate-problem solver; auto: linprog when every approximation is linear")
        declare("subproblem_maxiter", types=int, default=200, lower=1, desc="SLSQP iterations per subproblem")
        declare("subproblem_tol", types=number, default=1e-14, check_valid=_positive,
                desc="SLSQP ftol (the subproblem's objective is scaled to its change across the box)")
        declare("cycle_callback", default=None, allow_none=True, recordable=False, check_valid=_callable_or_none,
                desc="called with the problem at the start of every cycle (after its analysis); the "
                     "analysis is then repeated")
        declare("composite_objective", default=None, allow_none=True, recordable=False, check_valid=_composite_or_none,
                desc="the objective as compose(responses): the responses are approximated and composed exactly in "
                     "the subproblem (the K-S envelope and the global criterion of optimization.multiobjective)")
        declare("record_analyses", types=bool, default=True,
                desc="record every exact analysis, not only the cycle points")
        declare("disp", types=bool, default=False, desc="print one line per cycle")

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

    def _get_recorder_metadata(self, case_name):
        return {"name": case_name, "timestamp": None, "success": self._case_success, "msg": self._case_message}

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
        self._dv_names = list(self._designvars)
        dv_bounds = self._autoscaler.get_bounds_scaling("design_var")
        lower, upper, labels, slopes = [], [], [], []
        for name, meta in self._designvars.items():
            size = meta["size"]
            lower.append(_bound_array(dv_bounds[name].lower, size, -np.inf))
            upper.append(_bound_array(dv_bounds[name].upper, size, np.inf))
            slopes.append(_affine(meta, size)[0])
            labels += [name if size == 1 else f"{name}[{k}]" for k in range(size)]
        if not labels:
            raise RuntimeError(f"{self.msginfo}: the problem has no design variables")
        self._lower, self._upper = np.concatenate(lower), np.concatenate(upper)
        self._dv_slope = np.concatenate(slopes)          # d(scaled x) / d(model x)
        if self.options["move_limit_type"] == "range":
            unbounded = [label for label, lo, hi in zip(labels, self._lower, self._upper) if not np.isfinite(hi - lo)]
            if unbounded:
                raise ValueError(f"{self.msginfo}: move_limit_type='range' needs finite bounds; design variable "
                                 f"{', '.join(unbounded)} is unbounded")
        con_bounds = self._autoscaler.get_bounds_scaling("constraint")
        inequality, equality = [], []          # (flat index, sign, scaled bound)
        offset = 0
        for name, meta in self._cons.items():
            size = meta["size"]
            bounds = con_bounds[name]
            if meta["equals"] is not None:
                target = _bound_array(bounds.equals, size, np.nan)
                equality += [(offset + k, 1.0, target[k]) for k in range(size)]
            else:
                for sign, value in ((1.0, bounds.upper), (-1.0, bounds.lower)):
                    bound = _bound_array(value, size, np.inf)
                    inequality += [(offset + k, sign, bound[k]) for k in range(size) if np.isfinite(bound[k])]
            offset += size
        rows = inequality + equality
        self._n_inequality = len(inequality)
        self._row_index = np.array([r[0] for r in rows], dtype=int)
        self._row_sign = np.array([r[1] for r in rows], dtype=float)
        self._row_bound = np.array([r[2] for r in rows], dtype=float)
        objective_meta = next(iter(self._objs.values()))
        slope, intercept = _affine(objective_meta, 1)
        self._objective_slope, self._objective_intercept = float(slope[0]), float(intercept[0])
        self._composite = self.options["composite_objective"]
        self._composite_names = [] if self._composite is None else list(self._composite.responses)

    # -- analyses -------------------------------------------------------------------------------

    def _recording(self, record):
        if record:
            return RecordingDebugging(self._get_name(), self.iter_count, self)
        return contextlib.nullcontext()

    def _analyze(self, x, role):
        """The exact analysis at ``x`` (recorded with ``record_analyses``). Returns (point, None)
        or (None, reason)."""
        self._vectors["design_var"].set_data(np.array(x, dtype=float), driver_scaling=True)
        self._set_design_vars(driver_scaling=True)
        model = self._problem().model
        point, failure = None, None
        self._case_success, self._case_message = 1, role
        record = self.options["record_analyses"]
        with self._recording(record):
            case = self._recording_iter.get_formatted_iteration_coordinate() if record else None
            try:
                with model._relevance.nonlinear_active("iter"):
                    self._run_solve_nonlinear()
                point = self._read_point(x, case)
                if not (np.isfinite(point.objective) and np.all(np.isfinite(point.rows))):
                    point, failure = None, "non-finite objective or constraint values"
            except om.AnalysisError as error:
                failure = f"AnalysisError: {error}"
            if failure is not None:
                self._case_success, self._case_message = 0, f"{role}: {failure}"
        if record:
            self.iter_count += 1
        self._analyses += 1
        self._model_at = point
        return point, failure

    def _read_point(self, x, case):
        objective = float(np.atleast_1d(next(iter(self.get_objective_values().values())))[0])
        values = self.get_constraint_values()
        flat = np.concatenate([np.atleast_1d(values[name]).ravel() for name in self._cons]) if self._cons \
            else np.zeros(0)
        rows = self._row_sign * (flat[self._row_index] - self._row_bound)
        point = _Point(np.array(x, dtype=float), objective, rows, self._violation(rows), case)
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

    def _violation(self, rows):
        n_in = self._n_inequality
        return float(max(np.max(rows[:n_in], initial=0.0), np.max(np.abs(rows[n_in:]), initial=0.0)))

    def _gradients(self):
        """Exact totals at the model's point, in driver scaling: objective gradient (n,), row
        gradients (m, n) and the composite responses' gradients (model units per scaled x).

        The objective and constraints come from the driver's own total Jacobian (OpenMDAO applies
        units and scaling); the composite's responses, which are no driver responses, from the
        problem's ``compute_totals`` in model units, divided by ``d(scaled x)/d(model x)``."""
        totals = self._compute_totals(return_format="dict", driver_scaling=True)

        def block(name):
            return np.hstack([np.atleast_2d(totals[name][dv]) for dv in self._dv_names])

        grad_f = block(next(iter(self._objs)))[0]
        n = grad_f.size
        grad_con = np.vstack([block(name) for name in self._cons]) if self._cons else np.zeros((0, n))
        grad_rows = self._row_sign[:, None] * grad_con[self._row_index]
        grad_responses = None
        if self._composite_names:
            problem = self._problem()
            raw = problem.compute_totals(of=self._composite_names, wrt=self._dv_names, return_format="array",
                                         driver_scaling=False)
            grad_responses = np.atleast_2d(raw) / self._dv_slope[None, :]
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
            objective = _ComposedApproximation(build(point.responses, grad_responses, prev[2]),
                                               self._composite.compose, self._objective_slope,
                                               self._objective_intercept)
        return objective, rows

    def _solve(self, objective, rows, x0, lower, upper):
        """The approximate subproblem in the box, as a :class:`_Step`."""
        method = self.options["subproblem"]
        if method == "linprog" or (method == "auto" and objective.is_linear and rows.is_linear):
            x = _solve_linear(objective, rows, self._n_inequality, x0, lower, upper)
        else:
            x = _solve_nonlinear(objective, rows, self._n_inequality, x0, lower, upper,
                                 self.options["subproblem_maxiter"], self.options["subproblem_tol"])
        violation = self._violation(rows(x))
        multipliers, stationarity = _least_squares_multipliers(objective, rows, self._n_inequality, x, lower, upper,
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
        x = _nearest_feasible(rows, self._n_inequality, current.x, lower, upper)
        if np.array_equal(x, current.x):
            return None, None
        candidate, _ = self._analyze(x, "restoration")
        if candidate is not None and candidate.violation < current.violation:
            linear_objective = current.objective + float(gradients[0] @ (x - current.x))
            return candidate, _Step(x, linear_objective, self._violation(rows(x)), np.zeros(rows.values.size), 0.0)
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


# -- the approximate subproblem (numpy and scipy only) -------------------------------------------

def _solve_linear(objective, rows, n_inequality, x0, lower, upper):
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


class _BoxScaling:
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


def _solve_nonlinear(objective, rows, n_inequality, x0, lower, upper, maxiter, tol):
    """Non-linear approximations: SLSQP in box-scaled variables, with the elastic fall-back of
    :func:`_solve_linear` when the rows cannot all hold in the box."""
    scaling = _BoxScaling(objective, lower, upper)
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


def _nearest_feasible(rows, n_inequality, x0, lower, upper):
    """The design nearest ``x0`` (in box-scaled distance) satisfying linear rows in the box: the
    Newton restoration step of the linearized constraints (SLSQP on a quadratic)."""
    scaling = _BoxScaling(approximations.linear(x0, [0.0], np.zeros((1, x0.size))), lower, upper)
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


def _least_squares_multipliers(objective, rows, n_inequality, x, lower, upper, allowed=0.0):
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


class _ComposedApproximation:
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


def _affine(meta, size):
    """``(slope, intercept)`` arrays of ``size`` with driver-scaled value = slope * model value +
    intercept: OpenMDAO converts units first, ``(v + unit_adder) unit_scaler``, then scales,
    ``(. + total_adder) total_scaler``."""
    def entry(key, default):
        value = meta.get(key)
        return np.full(size, default) if value is None else np.broadcast_to(np.asarray(value, float), (size,)).copy()

    unit_scaler, unit_adder = entry("unit_scaler", 1.0), entry("unit_adder", 0.0)
    total_scaler, total_adder = entry("total_scaler", 1.0), entry("total_adder", 0.0)
    return unit_scaler * total_scaler, (unit_adder * unit_scaler + total_adder) * total_scaler


def _bound_array(value, size, default):
    """A bound as a float array of ``size``; None, infinite and |value| >= 1e29 entries become
    ``default``."""
    if value is None:
        return np.full(size, default, dtype=float)
    array = np.broadcast_to(np.asarray(value, dtype=float), (size,)).copy()
    array[~np.isfinite(array) | (np.abs(array) >= _UNBOUNDED)] = default
    return array
