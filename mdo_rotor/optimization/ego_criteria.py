"""The criteria and the record of efficient global optimization (numpy, scipy and SMT only): the
kernels behind :class:`~mdo_rotor.optimization.ego.EGODriver`.

Expected improvement (Jones, Schonlau & Welch, J. Global Optim. 13, 1998), the probability of
feasibility (Schonlau, Welch & Jones 1998; Forrester, Sobester & Keane 2008), the kriging
prediction with its gradient, leave-one-out errors with the hyperparameters held, the infill
criterion of their product, and the history of an EGO run.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.stats import norm

from ..components.surrogates.smt_adapter import SMTSurrogate, build_smt_model

PHASES = ("initial", "infill", "polish")


def expected_improvement(mean, std, f_min):
    """Expected improvement of a Gaussian prediction N(mean, std^2) below ``f_min`` (Jones et al.
    1998; EGODriver's docstring in ego.py, step 3) and its partials.

    Parameters
    ----------
    mean, std : array_like
        Kriging mean ``y_hat`` and standard deviation ``s`` (same shape, objective units).
    f_min : float
        Best sampled (feasible) objective value.

    Returns
    -------
    ei, d_ei_d_mean, d_ei_d_std : ndarray
        ``EI``, ``-Phi(z)`` and ``phi(z)``; at ``std = 0``: ``max(f_min - mean, 0)``, its slope, 0.
    """
    mean, std = np.asarray(mean, dtype=float), np.asarray(std, dtype=float)
    if np.any(std < 0.0):
        raise ValueError("expected_improvement: the standard deviation must be non-negative")
    improvement = f_min - mean
    random = std > 0.0
    z = np.where(random, improvement / np.where(random, std, 1.0), 0.0)
    cdf, pdf = norm.cdf(z), norm.pdf(z)
    ei = np.where(random, np.maximum(improvement * cdf + std * pdf, 0.0), np.maximum(improvement, 0.0))
    d_mean = np.where(random, -cdf, -(improvement > 0.0).astype(float))
    return ei, d_mean, np.where(random, pdf, 0.0)


def probability_of_feasibility(mean, std, lower, upper):
    """``P[lower <= G <= upper]`` for ``G ~ N(mean, std^2)`` (EGODriver's docstring in ego.py, step 3) and its
    partials ``(pf, d_pf/d_mean, d_pf/d_std)``. Infinite bounds make it one-sided; ``std = 0`` is
    deterministic (1 inside the bounds, 0 outside)."""
    mean, std = np.asarray(mean, dtype=float), np.asarray(std, dtype=float)
    if np.any(std < 0.0):
        raise ValueError("probability_of_feasibility: the standard deviation must be non-negative")
    if np.any(np.asarray(lower) > np.asarray(upper)):
        raise ValueError(f"probability_of_feasibility: lower bound {lower} exceeds upper bound {upper}")
    random = std > 0.0
    safe_std = np.where(random, std, 1.0)
    pf, d_mean, d_std = np.zeros_like(mean), np.zeros_like(mean), np.zeros_like(mean)
    # Phi((bound - mean)/std): the upper bound adds P[G <= upper], the lower one takes away P[G < lower];
    # deterministically Phi is 1 when mean lies below the bound, 0 above it
    for bound, sign, below in ((upper, 1.0, mean <= upper), (lower, -1.0, mean < lower)):
        z = np.where(random, (bound - mean) / safe_std, np.where(below, np.inf, -np.inf))
        finite = np.isfinite(z)
        z_finite = np.where(finite, z, 0.0)
        pdf = np.where(finite, norm.pdf(z_finite), 0.0)
        pf += sign * norm.cdf(z)
        d_mean -= sign * np.where(random, pdf / safe_std, 0.0)
        d_std -= sign * np.where(random, pdf * z_finite / safe_std, 0.0)
    return np.clip(pf, 0.0, 1.0), d_mean, d_std


def gaussian_prediction(surrogate: SMTSurrogate, u, gradient: bool = False):
    """Kriging mean and standard deviation (n, ny) at points ``u`` (n, nx) and, with ``gradient``,
    their Jacobians (n, ny, nx); ``ds = d(s^2) / (2 s)`` where ``s > 0``, else 0."""
    mean, std = surrogate.predict(u), np.sqrt(surrogate.predict_variance(u))
    if not gradient:
        return mean, std, None, None
    d_mean = surrogate.linearize(u)
    d_variance = surrogate.linearize_variance(u)
    d_std = np.where(std[..., None] > 0.0, d_variance / (2.0 * np.where(std > 0.0, std, 1.0))[..., None], 0.0)
    return mean, std, d_mean, d_std


def theta_in_bounds(theta, kriging_options: dict):
    """``theta`` clipped into the KRG ``theta_bounds`` (SMT replaces an out-of-bounds ``theta0``,
    even one off by round-off, with a random start)."""
    low, high = build_smt_model("KRG", kriging_options).options["theta_bounds"]
    return list(np.clip(np.atleast_1d(theta), low, high))


def leave_one_out_errors(x, y, kriging_options: dict | None = None, theta=None) -> np.ndarray:
    """Cross-validated errors ``y_hat_{-i}(x_i) - y_i`` (n,) of SMT KRG refitted without point
    ``i``, with the hyperparameters ``theta`` held fixed (estimated once from all points if not
    given), as Jones et al. (1998) validate their kriging.

    Parameters
    ----------
    x : array_like
        Training inputs (n, nx).
    y : array_like
        Training outputs (n,).
    kriging_options : dict, optional
        Options of SMT KRG (``corr``, ``poly``, ...).
    theta : array_like, optional
        Correlation hyperparameters to hold fixed.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float).ravel()
    if x.ndim != 2 or x.shape[0] != y.size or y.size < 3:
        raise ValueError(f"leave_one_out_errors: need x (n, nx) and y (n,) with n >= 3, got {x.shape} and {y.shape}")
    options = dict(kriging_options or {})
    if theta is None:
        full = SMTSurrogate("KRG", **options)
        full.train(x, y)
        model = full.trained_models[0]
        if isinstance(model, float):
            return np.zeros_like(y)
        theta = model.optimal_theta
    options.update(theta0=theta_in_bounds(theta, options), hyper_opt="NoOp")
    errors = np.empty_like(y)
    for i in range(len(y)):
        keep = np.arange(len(y)) != i
        model = SMTSurrogate("KRG", **options)
        model.train(x[keep], y[keep])
        errors[i] = model.predict(x[i])[0, 0] - y[i]
    return errors


@dataclasses.dataclass(frozen=True)
class EGOEvaluation:
    """One true run of the model (an entry of ``EGOHistory.evaluations``)."""

    index: int
    phase: str                          # "initial", "infill" or "polish"
    x: dict                             # design variables, model units
    objective: float                    # model units; NaN when the run failed
    expected_improvement: float         # the maximised criterion a(u) of an infill (driver-scaled); NaN otherwise
    best_objective: float               # best feasible objective of all runs so far, this one included (model units)
    success: bool
    feasible: bool
    message: str
    unit_x: np.ndarray                  # position in the unit cube of the bounds
    driver_objective: float             # the minimised, driver-scaled objective
    driver_constraints: np.ndarray      # driver-scaled constraint components


@dataclasses.dataclass(frozen=True)
class SurrogateValidation:
    """Leave-one-out errors of the final objective kriging (driver-scaled objective units), and
    the same relative to the range (max - min) of its training data."""

    method: str
    num_points: int
    data_range: float
    rmse: float
    max_abs_error: float
    errors: np.ndarray = dataclasses.field(repr=False, compare=False)

    @property
    def relative_rmse(self) -> float:
        return self.rmse / (self.data_range or 1.0)

    @property
    def relative_max_error(self) -> float:
        return self.max_abs_error / (self.data_range or 1.0)


@dataclasses.dataclass
class EGOHistory:
    """Every true evaluation, why EGO stopped, the surrogate's validation and the polish messages."""

    evaluations: list = dataclasses.field(default_factory=list)
    stop_reason: str = ""
    validation: SurrogateValidation | None = None
    polish_messages: list = dataclasses.field(default_factory=list)

    def in_phase(self, *phases: str) -> list:
        unknown = set(phases) - set(PHASES)
        if unknown:
            raise ValueError(f"EGOHistory: unknown phases {sorted(unknown)}; phases are {PHASES}")
        return [entry for entry in self.evaluations if entry.phase in phases]

    @property
    def num_failed(self) -> int:
        return sum(not entry.success for entry in self.evaluations)

    @staticmethod
    def best_of(entries) -> EGOEvaluation | None:
        """The successful feasible entry of least driver-scaled objective (None if there is none)."""
        usable = [entry for entry in entries if entry.success and entry.feasible]
        return min(usable, key=lambda entry: entry.driver_objective) if usable else None

    @property
    def best(self) -> EGOEvaluation | None:
        """The best successful feasible evaluation of all phases (None if there is none)."""
        return self.best_of(self.evaluations)

    @property
    def surrogate_best(self) -> EGOEvaluation | None:
        """The best successful feasible evaluation of the initial and infill phases: the EGO optimum."""
        return self.best_of(self.in_phase("initial", "infill"))

    def summary(self) -> str:
        """A few lines: evaluations per phase, the EGO and polished optima, stop reason, validation."""
        counts = ", ".join(f"{len(self.in_phase(phase))} {phase}" for phase in PHASES)
        lines = [f"evaluations: {counts} ({self.num_failed} failed)", f"EGO stopped: {self.stop_reason}"]
        for label, entry in (("EGO best", self.surrogate_best), ("polished best", self.best)):
            if entry is not None:
                point = ", ".join(f"{name}={np.array2string(value, precision=6)}" for name, value in entry.x.items())
                lines.append(f"{label}: objective {entry.objective:.8g} at {point}")
        if self.validation is not None:
            v = self.validation
            lines.append(f"surrogate {v.method} ({v.num_points} points): rmse {v.rmse:.3g} "
                         f"({100 * v.relative_rmse:.3g} % of the range {v.data_range:.6g}), "
                         f"max |error| {v.max_abs_error:.3g}")
        lines.extend(f"polish: {message}" for message in self.polish_messages)
        return "\n".join(lines)


class InfillCriterion:
    """The infill criterion ``a(u)`` of the EGODriver docstring in ego.py (step 3) and its gradient: EI of the
    ``objective`` kriging below ``f_min`` (omitted when ``f_min`` is None) times
    ``P[lower <= G <= upper]`` of each bounded one-output kriging in ``bounded``, a list of
    ``(SMTSurrogate, lower, upper)`` (constraint components, success indicator)."""

    def __init__(self, objective: SMTSurrogate, f_min: float | None, bounded=()):
        if f_min is None and not bounded:
            raise ValueError("InfillCriterion: needs f_min or at least one bounded kriging")
        self.objective, self.f_min, self.bounded = objective, f_min, list(bounded)

    def __call__(self, u, gradient: bool = False):
        """``a`` (n,) at unit-cube points ``u`` (n, nx); with ``gradient`` also ``da/du`` (n, nx)."""
        factors = []                                           # (value (n,), gradient (n, nx) or None)
        if self.f_min is not None:
            mean, std, d_mean, d_std = gaussian_prediction(self.objective, u, gradient)
            ei, de_dm, de_ds = expected_improvement(mean[:, 0], std[:, 0], self.f_min)
            factors.append((ei, de_dm[:, None] * d_mean[:, 0] + de_ds[:, None] * d_std[:, 0] if gradient else None))
        for model, lower, upper in self.bounded:
            mean, std, d_mean, d_std = gaussian_prediction(model, u, gradient)
            pf, dp_dm, dp_ds = probability_of_feasibility(mean[:, 0], std[:, 0], lower, upper)
            factors.append((pf, dp_dm[:, None] * d_mean[:, 0] + dp_ds[:, None] * d_std[:, 0] if gradient else None))
        values = np.array([value for value, _ in factors])
        value = np.prod(values, axis=0)
        if not gradient:
            return value
        # product rule: d(prod_j a_j) = sum_j d(a_j) prod_{k != j} a_k
        grad = sum(g * np.prod(np.delete(values, j, axis=0), axis=0)[:, None] for j, (_, g) in enumerate(factors))
        return value, grad
