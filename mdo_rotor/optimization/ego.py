"""Efficient global optimization (EGO) of any OpenMDAO problem, followed by a gradient polish: the
surrogate step and the fmincon step of seed 003 (Kumar et al., Fig. 2), as ``EGODriver``.

The driver works in the unit cube ``u`` of the design-variable bounds (in driver scaling), and
minimises the objective as the driver sees it (after ``ref``/``scaler``; ``scaler=-1`` maximises).

1. Latin hypercube of ``n_initial`` points (SMT ``LHS``, maximin, seeded), each a true run.
2. Kriging ``y(x) = g(x) + Z(x)`` (seed Eq. 3; SMT ``KRG``: constant trend, Gaussian correlation,
   hyperparameters by maximum likelihood) of the objective, of every constraint component and, once
   an evaluation has failed, of the success indicator (1 succeeded, 0 failed). Predictor
   ``y_hat(u)`` and variance ``s^2(u)`` as in the seed 003 digest, section 1.3.
3. Infill at the maximum of the constrained expected improvement

       EI(u) = (f_min - y_hat) Phi(z) + s phi(z),   z = (f_min - y_hat) / s,   EI = max(f_min - y_hat, 0) if s = 0
       PF_k(u) = Phi((upper_k - g_hat_k) / s_k) - Phi((lower_k - g_hat_k) / s_k)
       a(u) = EI(u) * prod_k PF_k(u) * P_ok(u),   P_ok = Phi((c_hat - 1/2) / s_c)

   (Jones, Schonlau & Welch, J. Global Optim. 13, 1998, for EI; Schonlau, Welch & Jones,
   IMS Lecture Notes 34, 1998, and Forrester, Sobester & Keane, "Engineering Design via Surrogate
   Modelling", Wiley 2008, for the product with the probabilities of feasibility).
   Constraints are thus handled by probability of feasibility, not by a penalty. ``f_min`` is the
   best feasible sampled objective; until one exists the infill maximises ``prod_k PF_k * P_ok``
   alone. ``a`` is maximised from the best, mutually distant, of ``n_ei_candidates`` seeded random
   points by ``n_ei_starts`` L-BFGS-B searches with the analytic gradient
   ``dEI = -Phi(z) dy_hat + phi(z) ds``.
4. Stop at the first of: ``max_infill`` infills (the budget is ``n_initial + max_infill`` true runs
   before the polish); ``max a <= ei_rtol * (max - min of the sampled objective)`` (EI is
   unchanged when a constant is added to f, and so is the range); ``max_stall`` infills without a
   better feasible point; an infill within ``x_tol`` of a sampled point (the kriging correlation
   matrix would become singular).
5. Polish: SLSQP (seed: fmincon) with the problem's total derivatives on the true model, from the
   best sampled point (and further distinct ones with ``n_polish_starts``), bounds kept.

An ``AnalysisError`` in a run is recorded as a failed case (``success = 0``) and excluded from the
objective and constraint fits (it enters the success-indicator kriging); in the polish it restarts
SLSQP from the best polish point in a box that excludes the failed point (at most
``POLISH_RETRIES`` times). The surrogate's accuracy is reported by leave-one-out cross-validation
with the hyperparameters held fixed (as Jones et al. 1998 validate their kriging).

SMT's own ``smt.applications.EGO`` was considered and not used as the loop: it runs a fixed number
of iterations on a Python function (no stopping criterion on EI, no constraints, no failed runs,
no per-iteration recording); its ``EI`` serves the tests as an independent check of
``expected_improvement``.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize
from smt.sampling_methods import LHS

from ..components.surrogates.smt_adapter import SMTSurrogate, single_threaded_blas
from .driver_core import DriverCore
from .ego_criteria import (EGOEvaluation, EGOHistory, InfillCriterion, SurrogateValidation,
                           expected_improvement, gaussian_prediction, leave_one_out_errors, probability_of_feasibility,
                           theta_in_bounds)
from .feasibility import infeasibility_message

CITATIONS = """@article{Jones_1998_EGO,
  author = {Jones, Donald R. and Schonlau, Matthias and Welch, William J.},
  title = {Efficient Global Optimization of Expensive Black-Box Functions},
  journal = {Journal of Global Optimization}, volume = {13}, pages = {455--492}, year = {1998}}"""
POLISH_RETRIES = 3                     # restarts of SLSQP in a smaller box after a failed run
START_SEPARATION = 0.1                 # minimum unit-cube distance between the infill searches' starts


class _PolishStopped(Exception):
    """A run of the polish failed at unit-cube point ``u``: that SLSQP run ends."""

    def __init__(self, message: str, u):
        super().__init__(message)
        self.u = np.asarray(u, dtype=float)


class EGODriver(DriverCore):
    """Efficient global optimization with kriging and expected improvement, then an SLSQP polish on
    the true model (module docstring).

    Design variables need finite, distinct bounds; one objective; inequality constraints (one- or
    two-sided) enter through their probability of feasibility, equality constraints are refused.
    After ``run_driver`` the model is left at the best feasible point (success) or, failing one,
    at the run of least largest violation, which ``driver.message`` then names; ``driver.history``
    (``EGOHistory``) holds every evaluation (point, objective, criterion, best so far) and the
    leave-one-out validation of the final kriging. Recorders attached to the driver get every
    true run, named ``EGODriver_<phase>``; a failed run has ``success = 0`` and its ``AnalysisError`` in
    ``msg``, a successful one ``msg = "best_objective=<f>"`` (best so far, model units), preceded
    by ``"expected_improvement=<a>; "`` for an infill.
    """

    SUPPORTS = {"inequality_constraints": True, "two_sided_constraints": True, "equality_constraints": False,
                "linear_constraints": False}

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.history = EGOHistory()
        self.cite = CITATIONS

    def _declare_options(self):
        declare = self.options.declare
        declare("n_initial", types=int, default=None, allow_none=True, lower=2,
                desc="Latin hypercube size (at least number of design-variable components + 1); "
                     "None: 10 per component (Jones et al. 1998)")
        declare("lhs_criterion", default="maximin", values=("center", "maximin", "centermaximin", "correlation", "ese"),
                desc="SMT LHS criterion")
        declare("max_infill", types=int, default=30, lower=0, desc="maximum number of infill evaluations")
        declare("ei_rtol", types=float, default=1e-4, lower=0.0,
                desc="stop when the largest criterion is at most ei_rtol times the range of sampled objective values")
        declare("max_stall", types=int, default=None, allow_none=True, lower=1,
                desc="stop after this many infills without a better feasible point (None: never)")
        declare("x_tol", types=float, default=1e-4, lower=0.0,
                desc="stop when the infill lies within this unit-cube distance of a sampled point")
        declare("seed", types=int, default=0, desc="seed of the Latin hypercube, kriging fits and infill starts")
        declare("kriging_options", types=dict, default={}, desc="options of SMT KRG (e.g. corr, poly, n_start)")
        declare("multistart_every", types=int, default=5, lower=1,
                desc="full multistart hyperparameter search at every n-th fit; the others start from the last fit")
        declare("n_ei_candidates", types=int, default=2000, lower=1, desc="random points screened for infill starts")
        declare("n_ei_starts", types=int, default=5, lower=1, desc="L-BFGS-B maximisations of the criterion per infill")
        declare("constraint_tol", types=float, default=1e-6, lower=0.0,
                desc="feasibility tolerance on the driver-scaled constraints")
        declare("polish", types=bool, default=True, desc="SLSQP polish on the true model after EGO")
        declare("n_polish_starts", types=int, default=1, lower=1, desc="distinct best EGO points polished")
        declare("polish_separation", types=float, default=0.1, lower=0.0,
                desc="minimum unit-cube distance between polish starts")
        declare("polish_maxiter", types=int, default=100, lower=1, desc="SLSQP iterations per start")
        declare("polish_tol", types=float, default=1e-6, lower=0.0, desc="SLSQP ftol on the driver-scaled objective")
        declare("validate", types=bool, default=True, desc="leave-one-out validation of the final objective kriging")

    def _get_name(self):
        return "EGODriver"

    def _setup_driver(self, problem):
        super()._setup_driver(problem)
        if len(self._objs) > 1:
            raise RuntimeError(f"{self.msginfo}: EGO minimises one objective; got {sorted(self._objs)}")
        equality = [name for name, meta in self._cons.items() if meta["equals"] is not None]
        if equality:
            raise RuntimeError(f"{self.msginfo}: equality constraints {equality} are not supported (their "
                               "probability of feasibility is zero); use a two-sided inequality or eliminate them")
        for name, bounds in self._autoscaler.get_bounds_scaling("design_var").items():
            for label, value in (("lower", bounds.lower), ("upper", bounds.upper)):
                if value is None or not np.all(np.isfinite(value)) or np.any(np.abs(value) >= 1e30):
                    raise RuntimeError(f"{self.msginfo}: design variable '{name}' needs a finite {label} bound "
                                       "(EGO samples the box of the bounds)")
            if np.any(np.asarray(bounds.upper) == np.asarray(bounds.lower)):
                raise RuntimeError(f"{self.msginfo}: design variable '{name}' has equal lower and upper bounds; "
                                   "remove it from the design variables")

    def run(self):
        """Run EGO and the polish; returns True (failure) when too few runs succeeded to fit, or
        unless the model is left at a successful run that satisfies every constraint within
        ``constraint_tol``. ``message``: why EGO stopped and, without a feasible run, the least
        infeasible run's largest violation."""
        self.result.reset()
        self.iter_count = 0
        self.history = EGOHistory()
        self.message = ""
        self._thetas, self._num_fits = {}, 0
        self._check_for_missing_objective()
        if not self._designvars:
            raise RuntimeError(f"{self.msginfo}: the problem has no design variables; "
                               "EGO needs at least one bounded design variable")
        self._setup_box()
        options = self.options
        num_dims = len(self._lower)
        n_initial = options["n_initial"] or 10 * num_dims
        if n_initial < num_dims + 1:
            raise ValueError(f"{self.msginfo}: n_initial = {n_initial} is too small; a kriging fit of "
                             f"{num_dims} design-variable components needs at least {num_dims + 1} points")
        rng = np.random.default_rng(options["seed"])
        lhs = LHS(xlimits=np.tile([0.0, 1.0], (num_dims, 1)), criterion=options["lhs_criterion"], seed=options["seed"])
        for u in lhs(n_initial):
            self._evaluate(u, "initial")
        explored = self._explore(rng, num_dims)
        if explored and options["polish"]:
            for start in self._polish_starts():
                self._polish(start.unit_x)
        best = self.history.best
        succeeded = [entry for entry in self.history.evaluations if entry.success]
        self.message = self.history.stop_reason
        kept = best
        if best is None and succeeded:                          # the least infeasible run, for the report
            kept = min(succeeded, key=lambda entry: self._largest_violation(entry.driver_constraints))
            self.message += f"; no feasible run among {len(succeeded)} successful ones"
        if kept is not None and self.history.evaluations[-1] is not kept:
            self._move_to(kept.unit_x)                          # leave the model there
            self._run_solve_nonlinear()
        infeasible = infeasibility_message(self, options["constraint_tol"]) if kept is not None else None
        if infeasible is not None:                             # success only at a feasible point
            self.message += f"; {infeasible}"
        self.result.exit_status = self.history.stop_reason
        return not explored or best is None or infeasible is not None

    # -- EGO loop -----------------------------------------------------------------------------------

    def _explore(self, rng, num_dims) -> bool:
        """Infill until a stopping criterion holds; False if too few runs succeeded to fit."""
        options, history = self.options, self.history
        stall, num_infill = 0, 0
        while True:
            succeeded = [entry for entry in history.evaluations if entry.success]
            if len(succeeded) < num_dims + 1:
                history.stop_reason = (f"too few successful evaluations: {len(succeeded)} of "
                                       f"{len(history.evaluations)}, at least {num_dims + 1} are needed to fit")
                return False
            with single_threaded_blas():
                criterion, objective_data = self._fit()         # also the final fit, for the validation
            if num_infill >= options["max_infill"]:
                history.stop_reason = f"max_infill: {num_infill} infill evaluations"
                break
            if options["max_stall"] is not None and stall >= options["max_stall"]:
                history.stop_reason = f"stall: no better feasible point in {stall} infills"
                break
            with single_threaded_blas():
                u_new, value = self._maximize(criterion, rng, num_dims)
            data_range = np.ptp(objective_data) or 1.0
            if criterion.f_min is not None and value <= options["ei_rtol"] * data_range:
                history.stop_reason = (f"ei_rtol: largest expected improvement {value:.3g} <= "
                                       f"{options['ei_rtol']:g} * objective range {data_range:.6g}")
                break
            distance = np.min(np.linalg.norm(np.array([e.unit_x for e in history.evaluations]) - u_new, axis=1))
            if distance < options["x_tol"]:
                history.stop_reason = f"x_tol: infill within {distance:.3g} of a sampled point"
                break
            previous = history.surrogate_best
            entry = self._evaluate(u_new, "infill", value)
            num_infill += 1
            improved = entry.success and entry.feasible and (
                previous is None or entry.driver_objective < previous.driver_objective)
            stall = 0 if improved else stall + 1
        if options["validate"]:
            with single_threaded_blas():
                self._validate()
        return True

    def _kriging_options(self) -> dict:
        return {"seed": self.options["seed"], **self.options["kriging_options"]}

    def _kriging(self, key, u, y):
        """Kriging of one response, its hyperparameter search started from the previous fit of the
        same response (one local search) except at every ``multistart_every``-th fit."""
        options = self._kriging_options()
        previous = self._thetas.get(key)
        if previous is not None and self._num_fits % self.options["multistart_every"]:
            options.update(theta0=theta_in_bounds(previous, options), n_start=1)
        model = SMTSurrogate("KRG", **options)
        model.train(u, y)
        trained = model.trained_models[0]
        if not isinstance(trained, float):
            self._thetas[key] = trained.optimal_theta
        return model

    def _fit(self):
        """Kriging of the objective, each constraint component and the success indicator; returns
        the infill criterion and the objective data."""
        entries = self.history.in_phase("initial", "infill")
        succeeded = [entry for entry in entries if entry.success]
        u = np.array([entry.unit_x for entry in succeeded])
        objective_data = np.array([entry.driver_objective for entry in succeeded])
        self._objective_model = self._kriging("objective", u, objective_data)
        g = np.array([entry.driver_constraints for entry in succeeded]).reshape(len(succeeded), -1)
        bounded = [(self._kriging(("constraint", j), u, g[:, j]), lower, upper)
                   for j, (lower, upper) in enumerate(zip(self._con_lower, self._con_upper))]
        if len(succeeded) < len(entries):
            ok = np.array([float(entry.success) for entry in entries])
            bounded.append((self._kriging("success", np.array([e.unit_x for e in entries]), ok), 0.5, np.inf))
        self._num_fits += 1
        best = EGOHistory.best_of(entries)
        return InfillCriterion(self._objective_model, None if best is None else best.driver_objective,
                               bounded), objective_data

    def _maximize(self, criterion, rng, num_dims):
        """Multi-start L-BFGS-B maximisation of ``a(u)`` over the unit cube from the best, mutually
        distant, of ``n_ei_candidates`` random points."""
        candidates = rng.random((self.options["n_ei_candidates"], num_dims))
        values = criterion(candidates)
        starts = []
        for index in np.argsort(-values):
            if all(np.linalg.norm(candidates[index] - candidates[other]) >= START_SEPARATION for other in starts):
                starts.append(index)
            if len(starts) == self.options["n_ei_starts"]:
                break
        best_u, best_value = candidates[starts[0]], values[starts[0]]
        scale = best_value if best_value > 0.0 else 1.0         # a of order one for the line searches

        def negative(u):
            value, grad = criterion(u[None, :], gradient=True)
            return -value[0] / scale, -grad[0] / scale

        for start in candidates[starts]:
            result = minimize(negative, start, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * num_dims,
                              options={"maxiter": 100, "ftol": 1e-6})
            u = np.clip(result.x, 0.0, 1.0)
            value = criterion(u[None, :])[0]
            if value > best_value:
                best_u, best_value = u, value
        return best_u, float(best_value)

    def _validate(self):
        """Leave-one-out errors of the last objective kriging, its hyperparameters held fixed."""
        succeeded = [entry for entry in self.history.in_phase("initial", "infill") if entry.success]
        u = np.array([entry.unit_x for entry in succeeded])
        y = np.array([entry.driver_objective for entry in succeeded])
        model = self._objective_model.trained_models[0]
        if isinstance(model, float) or len(y) < 3:
            errors = np.zeros_like(y)                           # a constant is reproduced exactly
        else:
            errors = leave_one_out_errors(u, y, self._kriging_options(), model.optimal_theta)
        self.history.validation = SurrogateValidation(
            "leave-one-out, hyperparameters fixed", len(y), float(np.ptp(y)),
            float(np.sqrt(np.mean(errors**2))), float(np.max(np.abs(errors))), errors)

    # -- polish -------------------------------------------------------------------------------------

    def _polish_starts(self):
        """The best successful EGO points (feasible first, then least violation), pairwise at least
        ``polish_separation`` apart in the unit cube, ``n_polish_starts`` of them."""
        entries = [entry for entry in self.history.in_phase("initial", "infill") if entry.success]
        entries.sort(key=lambda entry: (not entry.feasible, self._violation(entry.driver_constraints),
                                        entry.driver_objective))
        starts = []
        for entry in entries:
            if all(np.linalg.norm(entry.unit_x - s.unit_x) >= self.options["polish_separation"] for s in starts):
                starts.append(entry)
            if len(starts) == self.options["n_polish_starts"]:
                break
        return starts

    def _polish(self, start):
        """SLSQP from ``start`` on the true model with the problem's total derivatives, bounds kept.
        A failed run restarts SLSQP from the best polish point so far, in a box around it whose
        half-width is half the largest unit-cube coordinate distance to the failed point, so that
        the box excludes that point (at most ``POLISH_RETRIES`` times)."""
        span = self._upper - self._lower
        of, wrt = list(self._objs) + list(self._cons), list(self._designvars)
        last = {"key": None}
        best = {"u": np.asarray(start, dtype=float), "f": np.inf}

        def run_at(u):                                          # one true run per new point
            key = np.asarray(u, dtype=float).tobytes()
            if last["key"] != key:
                entry = self._evaluate(u, "polish")
                if not entry.success:
                    raise _PolishStopped(entry.message.strip().splitlines()[-1], entry.unit_x)
                last.update(key=key, entry=entry, jacobian=None)
                if entry.feasible and entry.driver_objective < best["f"]:
                    best.update(u=entry.unit_x, f=entry.driver_objective)
            return last

        def jacobian(u):                                        # rows: objective, constraint components
            if run_at(u)["jacobian"] is None:
                totals = self._compute_totals(of=of, wrt=wrt, return_format="array")
                last["jacobian"] = np.atleast_2d(totals) * span    # d/du = d/dx_scaled * (upper - lower)
            return last["jacobian"]

        constraints = []
        for j, (lower, upper) in enumerate(zip(self._con_lower, self._con_upper)):
            for bound, sign in ((upper, 1.0), (lower, -1.0)):   # SLSQP: fun(u) >= 0
                if np.isfinite(bound):
                    constraints.append({
                        "type": "ineq",
                        "fun": lambda u, j=j, b=bound, s=sign: s * (b - run_at(u)["entry"].driver_constraints[j]),
                        "jac": lambda u, j=j, s=sign: -s * jacobian(u)[1 + j]})
        half_width = 1.0
        for attempt in range(POLISH_RETRIES + 1):
            u0 = best["u"]
            box = list(zip(np.maximum(u0 - half_width, 0.0), np.minimum(u0 + half_width, 1.0)))
            try:
                result = minimize(lambda u: run_at(u)["entry"].driver_objective, u0, jac=lambda u: jacobian(u)[0],
                                  method="SLSQP", bounds=box, constraints=constraints,
                                  options={"maxiter": self.options["polish_maxiter"],
                                           "ftol": self.options["polish_tol"]})
                self.history.polish_messages.append(f"SLSQP: {result.message} ({result.nit} iterations)")
                return
            except _PolishStopped as stop:
                last["key"] = None                              # the model now holds the failed point
                half_width = 0.5 * float(np.max(np.abs(stop.u - best["u"])))
                retry = attempt < POLISH_RETRIES and half_width > 0.0
                self.history.polish_messages.append(f"failed evaluation ({stop}); " + (
                    f"restart in a box of half-width {half_width:.3g}" if retry else "polish ended"))
                if not retry:
                    return

    # -- true evaluations ---------------------------------------------------------------------------

    def _setup_box(self):
        """Unit-cube map of the driver-scaled bounds, and the constraint bounds flattened."""
        design = self._flat_design()
        self._lower, self._upper = design.lower, design.upper
        con_bounds = self._autoscaler.get_bounds_scaling("constraint")
        con_lower, con_upper = [], []
        for name, value in self.get_constraint_values().items():
            size = np.size(value)
            con_lower.append(np.full(size, -np.inf) if con_bounds[name].lower is None
                             else np.broadcast_to(con_bounds[name].lower, size).astype(float))
            con_upper.append(np.full(size, np.inf) if con_bounds[name].upper is None
                             else np.broadcast_to(con_bounds[name].upper, size).astype(float))
        self._con_lower = np.concatenate(con_lower) if con_lower else np.zeros(0)
        self._con_upper = np.concatenate(con_upper) if con_upper else np.zeros(0)

    def _violation(self, g) -> float:
        return float(np.sum(np.maximum(g - self._con_upper, 0.0) + np.maximum(self._con_lower - g, 0.0)))

    def _largest_violation(self, g) -> float:
        return float(np.max(np.maximum(g - self._con_upper, self._con_lower - g), initial=0.0))

    def _move_to(self, u):
        self._set_scaled_design(self._lower + np.asarray(u) * (self._upper - self._lower))

    def _evaluate(self, u, phase: str, criterion_value: float = np.nan) -> EGOEvaluation:
        """One true run at unit-cube point ``u``, recorded; an AnalysisError marks it failed."""
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        self._move_to(u)
        x = {name: np.array(value, dtype=float)
             for name, value in self.get_design_var_values(driver_scaling=False).items()}
        with self._model_case(f"EGODriver_{phase}") as case:
            if case.success:
                objective, driver_objective = self._objective_value(driver_scaling=False), self._objective_value()
                g = self._flat_constraints()
                tol = self.options["constraint_tol"]
                feasible = bool(np.all(g <= self._con_upper + tol) and np.all(g >= self._con_lower - tol))
            else:
                objective = driver_objective = np.nan
                g, feasible = np.full(self._con_lower.size, np.nan), False
            previous = self.history.best
            if feasible and (previous is None or driver_objective < previous.driver_objective):
                best_objective = objective
            else:
                best_objective = np.nan if previous is None else previous.objective
            if case.success:
                case.message = (f"expected_improvement={criterion_value:.6g}; " if phase == "infill" else "") \
                    + f"best_objective={best_objective:.10g}"
        entry = EGOEvaluation(len(self.history.evaluations), phase, x, objective, float(criterion_value),
                              float(best_objective), case.success, feasible, case.message, u, driver_objective, g)
        self.history.evaluations.append(entry)
        return entry


__all__ = ["EGODriver", "EGOEvaluation", "EGOHistory", "InfillCriterion", "SurrogateValidation",
           "expected_improvement", "gaussian_prediction", "leave_one_out_errors", "probability_of_feasibility"]
