"""The interface shared by the project's surrogates, with SMT's verbs (Bouhlel et al., SMT,
Advances in Engineering Software 135, 2019), so that one component (:class:`SurrogateComp`)
and one set of tests serve them all.

Conventions
-----------
Points ``x`` are arrays (n, k): n points of the ``k = num_inputs`` input values each, in the
surrogate's physical input units (never coded); one point is (1, k). A 1-D array is refused, so
that k values of one point cannot be mistaken for k points of one input.

- ``predict_values(x)`` -> (n, m): the ``m = num_outputs`` responses at each point, in the
  output units (m = 1 for a scalar response such as a response surface).
- ``predict_derivatives(x, kx)`` -> (n, m): ``d y / d x[:, kx]`` at each point, in output units
  per unit of input ``kx`` (0 <= kx < k).
- ``predict_jacobian(x)`` -> (n, m, k): every ``predict_derivatives`` column at once.

Real points give real arrays; a surrogate whose kernel is complex-step safe keeps complex points
complex (the response surface), so that OpenMDAO's complex step can check its partials.

How a surrogate is made depends on its kind:

- trained from data (:class:`TrainableSurrogate`: ``StrainANN``, ``SMTSurrogate``): SMT's
  ``set_training_values(xt, yt)`` with ``xt`` (nt, k) and ``yt`` (nt, m), optionally
  ``set_training_derivatives(xt, dyt_dxt, kx)`` with ``dyt_dxt`` (nt, m), then ``train()``;
- built from coefficients (``QuadraticResponseSurface``): published coefficients go to the
  constructor, fitted ones come from ``fit_response_surface(x, y)`` or ``fit_recorded_cases``.

A class of another library that follows these conventions can join with
``Surrogate.register(cls)``; it then needs ``num_inputs``, ``num_outputs``, ``is_trained``,
``predict_values`` and ``predict_derivatives``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np


class Surrogate(ABC):
    """A surrogate of ``m`` responses of ``k`` inputs (shapes and units: module docstring)."""

    @property
    @abstractmethod
    def num_inputs(self) -> int | None:
        """Input values per point, k (None while a surrogate trained from data is untrained)."""

    @property
    @abstractmethod
    def num_outputs(self) -> int | None:
        """Responses per point, m (None while a surrogate trained from data is untrained)."""

    @property
    def is_trained(self) -> bool:
        """Whether the surrogate can predict (always, for one built from coefficients)."""
        return True

    @property
    def surrogate_label(self) -> str:
        """How error messages name the surrogate."""
        return type(self).__name__

    @abstractmethod
    def predict_values(self, x) -> np.ndarray:
        """Responses (n, m) at points ``x`` (n, k)."""

    @abstractmethod
    def predict_derivatives(self, x, kx: int) -> np.ndarray:
        """Derivatives (n, m) of the responses with respect to input ``kx`` at points ``x`` (n, k)."""

    def predict_jacobian(self, x) -> np.ndarray:
        """Derivatives (n, m, k) of the responses with respect to every input at points ``x`` (n, k)."""
        x = self._interface_points(x)
        return np.stack([self.predict_derivatives(x, kx) for kx in range(self.num_inputs)], axis=-1)

    def _interface_points(self, x) -> np.ndarray:
        """``x`` as an array (n, k), float unless complex; ValueError on any other shape."""
        k = self.num_inputs
        if k is None:
            raise RuntimeError(f"{self.surrogate_label} is not trained, so it cannot predict")
        x = np.asarray(x)
        if x.dtype.kind not in "biufc":
            raise ValueError(f"{self.surrogate_label}: points must be numbers, got dtype {x.dtype}")
        if x.ndim != 2 or x.shape[1] != k:
            raise ValueError(f"{self.surrogate_label}: points must have shape (n, {k}) (one row per point; "
                             f"a single point is (1, {k})), got shape {x.shape}")
        return x if x.dtype.kind == "c" else x.astype(float, copy=False)

    def _input_index(self, kx) -> int:
        """``kx`` as an input index in [0, k); ValueError otherwise."""
        k = self.num_inputs
        if isinstance(kx, bool) or not isinstance(kx, (int, np.integer)) or not 0 <= kx < (k or 0):
            raise ValueError(f"{self.surrogate_label}: the input index kx must be an integer in [0, {k}), "
                             f"got {kx!r}")
        return int(kx)


class TrainableSurrogate(Surrogate):
    """A surrogate trained from data with SMT's verbs: ``set_training_values`` then ``train``."""

    @abstractmethod
    def set_training_values(self, xt, yt) -> None:
        """Store training points ``xt`` (nt, k) and their responses ``yt`` (nt, m) (or (nt,) for m = 1)."""

    @abstractmethod
    def train(self) -> None:
        """Fit the surrogate to the stored training data."""


__all__ = ["Surrogate", "TrainableSurrogate"]
