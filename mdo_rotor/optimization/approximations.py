"""Separable function approximations of sequential approximate optimization, built from the
value and gradient of each function at the current design ``x0`` (and, for the two-point
exponential, the gradient at the previous design ``x1``). Pure numpy.

Every approximation here is one form with an exponent ``p_n`` per variable (and per function),
the two-point exponential approximation of seed 001 (Chattopadhyay & McCarthy, Eq. 32; Fadel,
Riley & Barthelemy, "Two point exponential approximation method for structural optimization",
Structural Optimization 2, 1990, 117-124):

    F~(x) = F(x0) + sum_n [ (x_n / x0_n)^p_n - 1 ] (x0_n / p_n) dF/dx_n(x0)          (Eq. 32)

- ``p_n = 1`` is the linear Taylor series ``F(x0) + sum_n dF/dx_n (x_n - x0_n)`` (Eqs. 17-18);
- ``p_n = -1`` is the reciprocal series (linear in ``1/x_n``),
  ``F(x0) + sum_n dF/dx_n x0_n (x_n - x0_n) / x_n``;
- the conservative choice of Starnes & Haftka ("Preliminary design of composite wings for
  buckling, strength and displacement constraints", J. Aircraft 16(8), 1979) takes, term by
  term, the larger of the two: ``p_n = -1`` where ``x0_n dF/dx_n < 0``, else ``p_n = 1`` (the
  two terms differ by ``dF/dx_n (x_n - x0_n)^2 / x_n``), so the approximate feasible region of a
  constraint ``g <= 0`` lies inside those of both series;
- the two-point exponents fit the gradient at the previous design,

      p_n = ln[ dF/dx_n(x1) / dF/dx_n(x0) ] / ln( x1_n / x0_n ) + 1                    (Eq. 33)

  (the seed prints the denominator as ``log(d phi_1n / d phi_0n)``, read as the ratio of the
  variables), clipped to ``[p_min, p_max]`` (the seed's ``[-1, 1]``). Where Eq. 33 is singular
  (no previous design, a zero or sign-changing gradient, ``x1_n = x0_n``, ``x1_n / x0_n <= 0``)
  the term is linear, as the seed prescribes.

Every form matches ``F`` and its gradient at ``x0``. The two-point form is exact, once two
designs are known, for ``F = a + sum_n c_n x_n^q_n`` with ``q_n`` within the exponent bounds
(with ``x_n^q_n`` read as ``|x_n|^q_n`` for negative variables): the gradient ratio of such a
term is ``(x1_n / x0_n)^(q_n - 1)``, so Eq. 33 returns ``p_n = q_n`` and Eq. 32 is then the term
itself. A linear function has gradient ratio 1 and gets ``p_n = 1``: the linear series, exact.
At ``p_n = 0`` (a removable singularity of Eq. 32, reached by ``F = ln x``) the term is its
limit ``x0_n dF/dx_n ln(x_n / x0_n)``, continuous in ``p_n``; the seed's "care must be taken to
avoid such points" is read as the singular points listed above, where the term is linear.

A non-linear term needs ``x_n / x0_n > 0``: ``eligible`` marks the variables allowed one (by
default those with ``x0_n != 0``); the others are linear. Shapes: ``m`` functions of ``n``
variables; values ``(m,)``, gradients ``(m, n)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

KINDS = ("linear", "reciprocal", "conservative", "exponential")   # the names :func:`build` takes


@dataclass(frozen=True)
class SeparableApproximation:
    """``m`` functions approximated about ``x0`` by Eq. 32 with exponents ``exponents[i, n]``
    (1 marks a linear term)."""

    x0: np.ndarray
    values: np.ndarray
    gradients: np.ndarray
    exponents: np.ndarray

    def __post_init__(self):
        m, n = self.values.size, self.x0.size
        if self.gradients.shape != (m, n) or self.exponents.shape != (m, n):
            raise ValueError(f"gradients {self.gradients.shape} and exponents {self.exponents.shape} must both be "
                             f"({m}, {n}) for {m} functions of {n} variables")
        if np.any((self.exponents != 1.0) & (self.x0 == 0.0)[None, :]):
            raise ValueError("a non-linear term (exponent != 1) needs x0 != 0")

    @property
    def is_linear(self) -> bool:
        return bool(np.all(self.exponents == 1.0))

    def _ratio(self, x):
        x = np.asarray(x, dtype=float)
        if x.shape != self.x0.shape:
            raise ValueError(f"design vector of shape {x.shape}; the approximation is about one of shape "
                             f"{self.x0.shape}")
        nonlinear = self.exponents != 1.0
        columns = np.any(nonlinear, axis=0)
        ratio = np.ones_like(self.x0)
        ratio[columns] = x[columns] / self.x0[columns]
        if np.any(ratio[columns] <= 0.0):
            bad = np.nonzero(columns & (ratio <= 0.0))[0]
            raise ValueError(f"the approximation is undefined at variables {bad.tolist()}: x/x0 <= 0 "
                             f"where a term is non-linear")
        return x, ratio, nonlinear

    def __call__(self, x) -> np.ndarray:
        """The approximate values ``F~(x)`` (m,)."""
        x, ratio, nonlinear = self._ratio(x)
        terms = self.gradients * (x - self.x0)[None, :]
        if np.any(nonlinear):
            p = self.exponents
            log_ratio = np.broadcast_to(np.log(ratio), p.shape)
            safe_p = np.where(p == 0.0, 1.0, p)
            shape = np.where(p == 0.0, log_ratio, np.expm1(p * log_ratio) / safe_p)   # ((x/x0)^p - 1)/p
            curved = self.gradients * self.x0[None, :] * shape
            terms = np.where(nonlinear, curved, terms)
        return self.values + terms.sum(axis=1)

    def gradient(self, x) -> np.ndarray:
        """``dF~/dx`` (m, n): ``dF/dx_n(x0) (x_n / x0_n)^(p_n - 1)``."""
        x, ratio, nonlinear = self._ratio(x)
        factor = np.where(nonlinear, np.exp((self.exponents - 1.0) * np.log(ratio)[None, :]), 1.0)
        return self.gradients * factor


def _checked(x0, values, gradients):
    x0 = np.atleast_1d(np.asarray(x0, dtype=float))
    values = np.atleast_1d(np.asarray(values, dtype=float))
    gradients = np.atleast_2d(np.asarray(gradients, dtype=float))
    if x0.ndim != 1:
        raise ValueError(f"x0 must be a vector; got shape {x0.shape}")
    if values.ndim != 1:
        raise ValueError(f"values must be a vector (one per function); got shape {values.shape}")
    if gradients.shape != (values.size, x0.size):
        raise ValueError(f"gradients of shape {gradients.shape} for {values.size} functions of {x0.size} variables; "
                         f"expected ({values.size}, {x0.size})")
    for label, array in (("x0", x0), ("values", values), ("gradients", gradients)):
        if not np.all(np.isfinite(array)):
            raise ValueError(f"{label} has non-finite entries")
    return x0, values, gradients


def _eligible(x0, eligible):
    mask = x0 != 0.0
    if eligible is not None:
        eligible = np.asarray(eligible, dtype=bool)
        if eligible.shape != x0.shape:
            raise ValueError(f"eligible has shape {eligible.shape}; expected {x0.shape}")
        mask &= eligible
    return mask


def linear(x0, values, gradients) -> SeparableApproximation:
    """The first-order Taylor series (seed 001, Eqs. 17-18)."""
    x0, values, gradients = _checked(x0, values, gradients)
    return SeparableApproximation(x0, values, gradients, np.ones_like(gradients))


def reciprocal(x0, values, gradients, eligible=None) -> SeparableApproximation:
    """The reciprocal series: Eq. 32 with ``p_n = -1`` for every eligible variable."""
    x0, values, gradients = _checked(x0, values, gradients)
    mask = _eligible(x0, eligible)
    return SeparableApproximation(x0, values, gradients, np.where(mask[None, :], -1.0, np.ones_like(gradients)))


def conservative(x0, values, gradients, eligible=None) -> SeparableApproximation:
    """Starnes & Haftka's conservative approximation: per term, reciprocal where
    ``x0_n dF/dx_n < 0`` and linear elsewhere (the larger of the two terms)."""
    x0, values, gradients = _checked(x0, values, gradients)
    mask = _eligible(x0, eligible)[None, :] & (x0[None, :] * gradients < 0.0)
    return SeparableApproximation(x0, values, gradients, np.where(mask, -1.0, 1.0))


def two_point_exponents(x0, gradients, x_previous, gradients_previous, bounds=(-1.0, 1.0),
                        eligible=None) -> np.ndarray:
    """Eq. 33 exponents ``(m, n)``, clipped to ``bounds``; 1 (linear) where Eq. 33 is singular."""
    x0 = np.atleast_1d(np.asarray(x0, dtype=float))
    x1 = np.atleast_1d(np.asarray(x_previous, dtype=float))
    g0 = np.atleast_2d(np.asarray(gradients, dtype=float))
    g1 = np.atleast_2d(np.asarray(gradients_previous, dtype=float))
    if x1.shape != x0.shape or g1.shape != g0.shape or g0.shape[1] != x0.size:
        raise ValueError(f"previous design {x1.shape} and gradients {g1.shape} do not match the current "
                         f"design {x0.shape} and gradients {g0.shape}")
    p_min, p_max = exponent_bounds(bounds)
    with np.errstate(divide="ignore", invalid="ignore"):
        design_ratio = x1 / x0
        gradient_ratio = g1 / g0
        regular = (_eligible(x0, eligible) & np.isfinite(design_ratio) & (design_ratio > 0.0)
                   & (design_ratio != 1.0))[None, :]
        regular = regular & np.isfinite(gradient_ratio) & (gradient_ratio > 0.0)
        exponents = np.log(gradient_ratio) / np.log(design_ratio)[None, :] + 1.0
    return np.where(regular, np.clip(exponents, p_min, p_max), 1.0)


def two_point_exponential(x0, values, gradients, x_previous=None, gradients_previous=None,
                          bounds=(-1.0, 1.0), eligible=None) -> SeparableApproximation:
    """The two-point exponential approximation (Eqs. 32-33); linear without a previous design."""
    x0, values, gradients = _checked(x0, values, gradients)
    if x_previous is None or gradients_previous is None:
        return SeparableApproximation(x0, values, gradients, np.ones_like(gradients))
    exponents = two_point_exponents(x0, gradients, x_previous, gradients_previous, bounds, eligible)
    return SeparableApproximation(x0, values, gradients, exponents)


def build(kind, x0, values, gradients, x_previous=None, gradients_previous=None, bounds=(-1.0, 1.0),
          eligible=None) -> SeparableApproximation:
    """The approximation named ``kind`` (one of ``KINDS``)."""
    if kind == "linear":
        return linear(x0, values, gradients)
    if kind == "reciprocal":
        return reciprocal(x0, values, gradients, eligible)
    if kind == "conservative":
        return conservative(x0, values, gradients, eligible)
    if kind == "exponential":
        return two_point_exponential(x0, values, gradients, x_previous, gradients_previous, bounds, eligible)
    raise ValueError(f"unknown approximation {kind!r}; choose one of {', '.join(KINDS)}")


def exponent_bounds(bounds):
    """``(p_min, p_max)`` as floats from a pair of numbers with ``p_min <= p_max`` (the seed's
    clipping range is ``(-1, 1)``); ValueError naming the problem otherwise."""
    try:
        p_min, p_max = (float(b) for b in bounds)
    except (TypeError, ValueError):
        raise ValueError(f"exponent bounds must be two numbers (p_min, p_max); got {bounds!r}") from None
    if not (np.isfinite(p_min) and np.isfinite(p_max)):
        raise ValueError(f"exponent bounds ({p_min}, {p_max}) must be finite")
    if not p_min <= p_max:
        raise ValueError(f"exponent bounds ({p_min}, {p_max}): p_min must not exceed p_max")
    return p_min, p_max
