"""Polynomial response surfaces: least-squares fits, fit statistics and coefficient tables (pure
numpy; reading recorded cases: :mod:`recorded_cases`; the OpenMDAO component:
:mod:`response_surface_comp`).

In coded variables ``z = (x - c)/h`` (centre ``c``, half-range ``h`` per factor) the second-order
model of Murugan & Ganguli (J. Aircraft 42(4), 2005, Eq. 5; Myers & Montgomery, Response Surface
Methodology, Wiley 1995, ch. 2) is

    y = b0 + sum_i b_i z_i + sum_{i<j} b_ij z_i z_j + sum_i b_ii z_i^2              (1)

with ``p = 1 + 2k + k(k-1)/2`` terms, in the seed's order: intercept, linear terms, interactions
``(1,2), (1,3), ..., (k-1,k)``, pure quadratic terms. Written with the symmetric matrix ``B``
(``B_ii = b_ii``, ``B_ij = b_ij/2``), ``y = b0 + b.z + z'Bz``, ``dy/dz = b + 2Bz``, and
``dy/dx = (b + 2Bz)/h``. ``"linear"`` and ``"interaction"`` models keep the first ``1 + k`` and
``1 + k + k(k-1)/2`` terms.

Least squares on ``n`` cases, basis matrix ``X`` (n, p), gives ``b = (X'X)^-1 X'y`` (2), residuals
``e = y - Xb``, ``SSE = e'e``, ``SST = sum (y - mean y)^2``, and (Myers & Montgomery, ch. 2):

    R^2 = 1 - SSE/SST                                                                 (3)
    R^2_adj = 1 - (SSE/(n - p)) / (SST/(n - 1))                                       (4)
    rms_error = sqrt(SSE/(n - p))            (residual standard error)                (5)
    h_i = [X (X'X)^-1 X']_ii                 (leverage)                               (6)
    PRESS = sum (e_i/(1 - h_i))^2            (leave-one-out residuals; Allen, 1974)   (7)
    R^2_pred = 1 - PRESS/SST                                                          (8)

A case with ``h_i = 1`` is fitted exactly whatever its value and cannot be left out (the others do
not determine the model without it): PRESS and ``R^2_pred`` are then undefined (NaN) and the
case is listed in ``unit_leverage_cases``. The centre run of the 25-run CCD (k = 4, alpha = 2) is one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .interface import Surrogate

MODELS = ("linear", "interaction", "quadratic")
UNIT_LEVERAGE = 1.0 - 1e-9
RANK_TOLERANCE = 1e-10


def num_terms(num_factors: int, model: str = "quadratic") -> int:
    """Number of coefficients of Eq. (1) (or of its linear / interaction truncation)."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    k = num_factors
    return {"linear": 1 + k, "interaction": 1 + k + k * (k - 1) // 2, "quadratic": 1 + 2 * k + k * (k - 1) // 2}[model]


def _interaction_pairs(k: int):
    return [(i, j) for i in range(k) for j in range(i + 1, k)]


def basis_matrix(coded, model: str = "quadratic") -> np.ndarray:
    """Basis of Eq. (1) at coded points ``coded`` (n, k): columns ``1, z_i, z_i z_j (i<j), z_i^2``."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    z = np.atleast_2d(coded)
    n, k = z.shape
    columns = [np.ones(n, dtype=z.dtype), *z.T]
    if model in ("interaction", "quadratic"):
        columns += [z[:, i] * z[:, j] for i, j in _interaction_pairs(k)]
    if model == "quadratic":
        columns += list(z.T**2)
    return np.column_stack(columns)


def _normalize_inputs(inputs) -> tuple[tuple[str, int], ...]:
    """``["a", "b"]``, ``[("a", 2), "b"]`` or ``{"a": 2, "b": 1}`` -> ``(("a", 2), ("b", 1))``."""
    items = inputs.items() if isinstance(inputs, dict) else inputs
    normalized = []
    for item in items:
        name, size = (item, 1) if isinstance(item, str) else item
        if not isinstance(name, str) or not name:
            raise ValueError(f"input names must be non-empty strings, got {name!r}")
        if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or size < 1:
            raise ValueError(f"input '{name}' must have a positive integer size, got {size!r}")
        normalized.append((name, int(size)))
    names = [name for name, _ in normalized]
    if len(set(names)) != len(names):
        raise ValueError(f"input names repeat: {names}")
    if not normalized:
        raise ValueError("a response surface needs at least one input")
    return tuple(normalized)


def _factor_labels(variables) -> list[str]:
    """``a`` for a scalar, ``a[0], a[1], ...`` for the entries of a vector."""
    return [name if size == 1 else f"{name}[{i}]" for name, size in variables for i in range(size)]


@dataclass(frozen=True, eq=False)
class FitStatistics:
    """Goodness of a least-squares fit, Eqs. (3)-(8). NaN where a statistic is undefined
    (``n = p``, a constant response, or a case of unit leverage for PRESS)."""

    num_cases: int
    num_terms: int
    r_squared: float
    adjusted_r_squared: float
    rms_error: float
    press: float
    predicted_r_squared: float
    loo_rms_error: float                 # sqrt(PRESS/n), the typical leave-one-out error
    residuals: np.ndarray                # e_i (n,)
    leverage: np.ndarray                 # h_i (n,)
    loo_residuals: np.ndarray            # e_i/(1 - h_i) (n,), NaN where h_i = 1
    unit_leverage_cases: tuple[int, ...]


def fit_statistics(basis: np.ndarray, y: np.ndarray, coefficients: np.ndarray) -> FitStatistics:
    """Eqs. (3)-(8) of a fit with basis matrix ``basis`` (n, p), data ``y`` (n,) and least-squares
    coefficients (p,). Leverages from a thin QR factorisation, ``h_i = sum_j Q_ij^2``."""
    n, p = basis.shape
    residuals = y - basis @ coefficients
    sse, sst = float(residuals @ residuals), float(np.sum((y - y.mean()) ** 2))
    dof = n - p
    q, _ = np.linalg.qr(basis)
    leverage = np.sum(q**2, axis=1)
    unit = tuple(int(i) for i in np.flatnonzero(leverage >= UNIT_LEVERAGE))
    with np.errstate(divide="ignore", invalid="ignore"):
        loo = np.where(leverage >= UNIT_LEVERAGE, np.nan, residuals / (1.0 - leverage))
        press = float(np.sum(loo**2)) if not unit else np.nan
        r2 = 1.0 - sse / sst if sst > 0 else np.nan
        r2_adj = 1.0 - (sse / dof) / (sst / (n - 1)) if sst > 0 and dof > 0 else np.nan
        r2_pred = 1.0 - press / sst if sst > 0 else np.nan
    return FitStatistics(num_cases=n, num_terms=p, r_squared=r2, adjusted_r_squared=r2_adj,
                         rms_error=float(np.sqrt(sse / dof)) if dof > 0 else np.nan, press=press,
                         predicted_r_squared=r2_pred, loo_rms_error=float(np.sqrt(press / n)),
                         residuals=residuals, leverage=leverage, loo_residuals=loo, unit_leverage_cases=unit)


class QuadraticResponseSurface(Surrogate):
    """A fitted or published response surface, Eq. (1), of one scalar response.

    Made from coefficients, not trained: published ones go to this constructor, fitted ones come
    from :func:`fit_response_surface` (cases in memory) or ``fit_recorded_cases`` (an OpenMDAO
    case recorder). Besides ``__call__`` and ``gradient`` it has the surrogate interface
    (:mod:`interface`): ``predict_values(x)`` (n, k) -> (n, 1) and ``predict_derivatives(x, kx)``
    -> (n, 1), in the physical variables, complex-step safe.

    Parameters
    ----------
    coefficients : array_like, shape (p,)
        Coefficients in the seed's order (module docstring), in coded variables.
    inputs : list or dict
        Input variables and sizes: ``["a", "b"]``, ``[("a", 2), "b"]`` or ``{"a": 2, "b": 1}``.
        Every entry of a vector input is one factor, labelled ``a[0]``, ``a[1]``, ...
    center, half_range : array_like, shape (k,), optional
        Coding ``z = (x - center)/half_range`` (same units as the inputs). Default 0 and 1: the
        coefficients are in the physical variables.
    model : {"linear", "interaction", "quadratic"}
    name : str
        Label of the response.
    statistics : FitStatistics, optional
        Set by the fits; None for published coefficients.
    input_units : dict, optional
        Units of the inputs (name -> units string), which :class:`ResponseSurfaceComp` declares.
    units : str, optional
        Units of the response.
    """

    def __init__(self, coefficients, inputs, center=None, half_range=None, model: str = "quadratic",
                 name: str = "response", statistics: FitStatistics | None = None,
                 input_units: dict | None = None, units: str | None = None):
        self.inputs = _normalize_inputs(inputs)
        k = sum(size for _, size in self.inputs)
        expected = num_terms(k, model)
        coefficients = np.asarray(coefficients, dtype=float)
        if coefficients.shape != (expected,):
            raise ValueError(f"response surface '{name}': a {model} model in {k} variables has {expected} "
                             f"coefficients, got shape {coefficients.shape}")
        center = np.zeros(k) if center is None else np.broadcast_to(np.asarray(center, dtype=float), (k,)).copy()
        half_range = np.ones(k) if half_range is None else \
            np.broadcast_to(np.asarray(half_range, dtype=float), (k,)).copy()
        if not (np.all(np.isfinite(center)) and np.all(np.isfinite(half_range)) and np.all(half_range != 0.0)):
            raise ValueError(f"response surface '{name}': center must be finite and half_range finite and non-zero")
        if not np.all(np.isfinite(coefficients)):
            raise ValueError(f"response surface '{name}': coefficients must be finite")
        unknown = set(input_units or {}) - {n for n, _ in self.inputs}
        if unknown:
            raise ValueError(f"response surface '{name}': input_units names {sorted(unknown)} are not inputs")
        self.coefficients, self.center, self.half_range = coefficients, center, half_range
        self.model, self.name, self.statistics = model, name, statistics
        self.input_units, self.units = dict(input_units or {}), units

    @property
    def num_factors(self) -> int:
        return self.center.size

    @property
    def factor_labels(self) -> list[str]:
        return _factor_labels(self.inputs)

    @property
    def num_inputs(self) -> int:
        """Factors k (every entry of a vector input counts), the columns of the points."""
        return self.num_factors

    @property
    def num_outputs(self) -> int:
        return 1

    @property
    def surrogate_label(self) -> str:
        return f"response surface '{self.name}'"

    @property
    def coefficient_names(self) -> list[str]:
        """``b0, b1, ..., b12, b13, ..., b11, b22, ...`` (a comma between indices above 9)."""
        k = self.num_factors
        pair = (lambda i, j: f"b{i + 1}{j + 1}") if k < 10 else (lambda i, j: f"b{i + 1},{j + 1}")
        names = ["b0"] + [f"b{i + 1}" for i in range(k)]
        if self.model in ("interaction", "quadratic"):
            names += [pair(i, j) for i, j in _interaction_pairs(k)]
        if self.model == "quadratic":
            names += [pair(i, i) for i in range(k)]
        return names

    def _split(self):
        """Intercept, linear coefficients (k,) and the symmetric matrix B (k, k) of Eq. (1)."""
        k, b = self.num_factors, self.coefficients
        linear, quadratic = b[1:k + 1], np.zeros((k, k))
        if self.model in ("interaction", "quadratic"):
            pairs = _interaction_pairs(k)
            rows, cols = np.array(pairs, dtype=int).reshape(-1, 2).T
            quadratic[rows, cols] = quadratic[cols, rows] = 0.5 * b[k + 1:k + 1 + len(pairs)]
        if self.model == "quadratic":
            quadratic[np.diag_indices(k)] = b[-k:]
        return b[0], linear, quadratic

    def _check_points(self, x):
        x = np.asarray(x)
        if x.shape[-1:] != (self.num_factors,) or x.ndim > 2:
            raise ValueError(f"response surface '{self.name}' takes points of {self.num_factors} values "
                             f"({', '.join(self.factor_labels)}), got shape {x.shape}")
        return x

    def coded(self, x):
        """Coded variables of physical points ``x`` (..., k)."""
        return (self._check_points(x) - self.center) / self.half_range

    def physical(self, coded):
        """Physical variables of coded points ``coded`` (..., k)."""
        return self.center + self.half_range * self._check_points(coded)

    def __call__(self, x):
        """Response at physical points ``x``: (k,) -> float, (n, k) -> (n,). Complex-step safe."""
        z = self.coded(x)
        b0, linear, quadratic = self._split()
        value = b0 + z @ linear + np.einsum("...i,ij,...j->...", z, quadratic, z)
        return value if np.ndim(value) else value[()]

    def gradient(self, x):
        """``dy/dx`` at physical points ``x``: (k,) -> (k,), (n, k) -> (n, k)."""
        z = self.coded(x)
        _, linear, quadratic = self._split()
        return (linear + 2.0 * z @ quadratic) / self.half_range

    def predict_values(self, x) -> np.ndarray:
        """Response (n, 1), in ``units``, at physical points ``x`` (n, k) (interface verb; ``__call__``
        of the same points). Complex-step safe."""
        return self(self._interface_points(x))[:, None]

    def predict_derivatives(self, x, kx: int) -> np.ndarray:
        """``dy/dx_kx`` (n, 1) at physical points ``x`` (n, k): column ``kx`` of ``gradient``."""
        x, kx = self._interface_points(x), self._input_index(kx)
        return self.gradient(x)[:, kx:kx + 1]

    def hessian(self) -> np.ndarray:
        """``d^2y/dx^2`` (k, k), constant."""
        _, _, quadratic = self._split()
        return 2.0 * quadratic / np.outer(self.half_range, self.half_range)

    def definiteness(self) -> str:
        """``"positive definite"`` (a unique minimum), ``"negative definite"`` (a unique
        maximum), ``"indefinite"`` (a saddle) or ``"semidefinite"``, from the eigenvalues of
        :meth:`hessian`; an eigenvalue within 1e-12 of the largest magnitude counts as zero (the
        round-off of the coding)."""
        eigenvalues = np.linalg.eigvalsh(self.hessian())
        zero = 1e-12 * np.max(np.abs(eigenvalues), initial=0.0)
        positive, negative = eigenvalues > zero, eigenvalues < -zero
        if np.all(positive):
            return "positive definite"
        if np.all(negative):
            return "negative definite"
        return "indefinite" if np.any(positive) and np.any(negative) else "semidefinite"

    def recoded(self, center=None, half_range=None) -> QuadraticResponseSurface:
        """The same function in another coding ``z' = (x - center)/half_range``: with
        ``z = a + s z'``, ``a = (center - c)/h``, ``s = half_range/h``, Eq. (1) becomes
        ``b0' = b0 + b.a + a'Ba``, ``b' = s (b + 2Ba)``, ``B' = s B s`` (same model: ``s`` is
        diagonal, so no squares appear in an interaction model)."""
        k = self.num_factors
        new_center = np.zeros(k) if center is None else np.broadcast_to(np.asarray(center, dtype=float), (k,))
        new_half = np.ones(k) if half_range is None else np.broadcast_to(np.asarray(half_range, dtype=float), (k,))
        a, s = (new_center - self.center) / self.half_range, new_half / self.half_range
        b0, linear, quadratic = self._split()
        new_b0 = b0 + linear @ a + a @ quadratic @ a
        new_linear = s * (linear + 2.0 * quadratic @ a)
        new_quadratic = quadratic * np.outer(s, s)
        coefficients = [np.atleast_1d(new_b0), new_linear]
        if self.model in ("interaction", "quadratic"):
            coefficients.append(np.array([2.0 * new_quadratic[i, j] for i, j in _interaction_pairs(k)]))
        if self.model == "quadratic":
            coefficients.append(np.diag(new_quadratic))
        return QuadraticResponseSurface(np.concatenate(coefficients), self.inputs, new_center, new_half, self.model,
                                        self.name, self.statistics, self.input_units, self.units)

    def __repr__(self):
        return (f"QuadraticResponseSurface(name={self.name!r}, model={self.model!r}, "
                f"inputs={[n for n, _ in self.inputs]}, num_terms={self.coefficients.size})")


def _check_rank(basis: np.ndarray, labels: list[str], name: str):
    """Raise if the cases do not determine every term: name the terms of the null space."""
    n, p = basis.shape
    if n < p:
        raise ValueError(f"response surface '{name}': {n} usable cases are too few for the {p} terms of the model "
                         f"(at least {p} distinct cases are needed)")
    _, singular, vt = np.linalg.svd(basis, full_matrices=False)
    rank = int(np.sum(singular > RANK_TOLERANCE * singular[0]))
    if rank < p:
        null = np.abs(vt[rank:]).max(axis=0)
        involved = [label for label, weight in zip(labels, null) if weight > 1e-6]
        raise ValueError(f"response surface '{name}': the cases determine only {rank} of the {p} terms; "
                         f"these terms are confounded: {', '.join(involved)} (a quadratic needs at least three "
                         "distinct levels of every variable, and enough distinct points)")


def _term_labels(factor_labels: list[str], model: str) -> list[str]:
    k = len(factor_labels)
    labels = ["1", *factor_labels]
    if model in ("interaction", "quadratic"):
        labels += [f"{factor_labels[i]}*{factor_labels[j]}" for i, j in _interaction_pairs(k)]
    if model == "quadratic":
        labels += [f"{f}^2" for f in factor_labels]
    return labels


def fit_response_surface(x, y, inputs=None, *, center=None, half_range=None, model: str = "quadratic",
                         name: str = "response", input_units: dict | None = None,
                         units: str | None = None) -> QuadraticResponseSurface:
    """Least-squares fit of Eq. (1) to cases ``x`` (n, k) (physical), ``y`` (n,), Eq. (2).

    The coefficients are returned in the coding ``center``, ``half_range`` (default: physical
    variables). The solve itself uses the cases' own range as coding, so the basis is well scaled
    whatever the physical magnitudes; the statistics do not depend on the coding.

    Raises ValueError for fewer cases than terms, non-finite data, or cases that do not determine
    every term (naming the confounded terms).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or y.shape != (x.shape[0],):
        raise ValueError(f"response surface '{name}': x must be (n, k) and y (n,), got {x.shape} and {y.shape}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError(f"response surface '{name}': x and y must be finite (skip failed cases first)")
    inputs = _normalize_inputs([f"x{i + 1}" for i in range(x.shape[1])] if inputs is None else inputs)
    if sum(size for _, size in inputs) != x.shape[1]:
        raise ValueError(f"response surface '{name}': inputs {inputs} have {sum(s for _, s in inputs)} values, "
                         f"x has {x.shape[1]} columns")
    low, high = x.min(axis=0), x.max(axis=0)
    solve_center = 0.5 * (low + high)
    solve_half = np.where(high > low, 0.5 * (high - low), 1.0)
    basis = basis_matrix((x - solve_center) / solve_half, model)
    _check_rank(basis, _term_labels(_factor_labels(inputs), model), name)
    coefficients = np.linalg.lstsq(basis, y, rcond=None)[0]
    fitted = QuadraticResponseSurface(coefficients, inputs, solve_center, solve_half, model, name,
                                      fit_statistics(basis, y, coefficients), input_units, units)
    return fitted.recoded(center, half_range)


def _format(value: float, digits: int) -> str:
    return "nan" if not np.isfinite(value) else f"{value:.{digits}g}"


def coefficient_table(surfaces, digits: int = 4) -> str:
    """Markdown table of coefficients, one row per surface, in the seed's column order
    (``b0 | b1 ... bk | b12 ... | b11 ...``, the layout of Murugan & Ganguli's Eqs. 15-21)."""
    surfaces = list(surfaces)
    names = surfaces[0].coefficient_names
    if any(s.coefficient_names != names for s in surfaces):
        raise ValueError("a coefficient table needs surfaces of the same model and number of variables")
    header = f"| response | {' | '.join(names)} |\n|---|{'---|' * len(names)}"
    rows = [f"| {s.name} | {' | '.join(_format(c, digits) for c in s.coefficients)} |" for s in surfaces]
    factors = ", ".join(f"x{i + 1} = {label}" for i, label in enumerate(surfaces[0].factor_labels))
    return "\n".join([header, *rows, "", f"Coded variables: {factors}."])


def statistics_table(surfaces, digits: int = 4) -> str:
    """Markdown table of Eqs. (3)-(8) per fitted surface."""
    lines = ["| response | cases | terms | R^2 | adjusted R^2 | predicted R^2 | rms error | LOO rms error |",
             "|---|---|---|---|---|---|---|---|"]
    for s in surfaces:
        st = s.statistics
        if st is None:
            lines.append(f"| {s.name} | published | {s.coefficients.size} | | | | | |")
            continue
        values = (st.r_squared, st.adjusted_r_squared, st.predicted_r_squared, st.rms_error, st.loo_rms_error)
        lines.append(f"| {s.name} | {st.num_cases} | {st.num_terms} | "
                     f"{' | '.join(_format(v, digits) for v in values)} |")
    return "\n".join(lines)
