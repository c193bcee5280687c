"""OpenMDAO surrogate model backed by any SMT surrogate (KRG, KPLS, QP, RBF, GENN, ...), usable as
the ``default_surrogate`` or a per-output ``surrogate`` of ``om.MetaModelUnStructuredComp``, which
then gets analytic partials from SMT's derivative prediction.

Arrays follow SMT: training inputs ``x`` (n, nx) and outputs ``y`` (n, ny). Every output column
gets its own SMT model, trained from a fresh copy of one untrained prototype (SMT's kriging is
built for one output at a time, and a fresh copy makes a fit independent of earlier fits); a column
whose training values are all equal is predicted by that constant, without SMT. For kriging-type
models the prediction variance s^2(x) (seed 003 digest, section 1.3) and its gradient are
available as well.

:class:`SMTSurrogate` also has the project's surrogate interface (:mod:`interface`, SMT's own
verbs): ``set_training_values(xt, yt)`` + ``train()``, ``predict_values`` and
``predict_derivatives``, so that :class:`SurrogateComp` can wrap it as well as the metamodel.
"""

from __future__ import annotations

import contextlib
import copy

import numpy as np
import smt.surrogate_models as smt_models
from openmdao.surrogate_models.surrogate_model import SurrogateModel
from smt.surrogate_models.surrogate_model import SurrogateModel as SMTModel

from .interface import TrainableSurrogate

try:                                   # installed with scikit-learn, an SMT dependency
    from threadpoolctl import threadpool_limits
except ImportError:                    # pragma: no cover
    threadpool_limits = None


def single_threaded_blas():
    """Context limiting BLAS to one thread: surrogate matrices are small (n of order 100), and BLAS
    threads only add overhead there (a tenfold slowdown of SMT's KRG fit on two shared cores)."""
    return threadpool_limits(limits=1, user_api="blas") if threadpool_limits else contextlib.nullcontext()


def smt_model_names() -> tuple[str, ...]:
    """Names of the SMT surrogate classes of this installation (those needing optional
    dependencies, such as GPX, are listed but fail when built without them)."""
    return tuple(name for name in smt_models.__all__
                 if isinstance(getattr(smt_models, name), type) and issubclass(getattr(smt_models, name), SMTModel))


def build_smt_model(model, smt_options: dict | None = None) -> SMTModel:
    """An untrained SMT surrogate from a class name (case-insensitive) with its options, or a copy of
    an untrained instance; printing is off unless ``print_global`` is given."""
    smt_options = dict(smt_options or {})
    if isinstance(model, SMTModel):
        if smt_options:
            raise ValueError(f"SMTSurrogate: options {sorted(smt_options)} were given with an SMT instance; "
                             "set them on the instance or pass the model by name")
        return copy.deepcopy(model)
    if not isinstance(model, str):
        raise TypeError(f"SMTSurrogate: model must be an SMT class name or an SMT surrogate instance, "
                        f"not {type(model).__name__}")
    names = {name.upper(): name for name in smt_model_names()}
    if model.upper() not in names:
        raise ValueError(f"SMTSurrogate: unknown SMT model {model!r}; available: {', '.join(names.values())}")
    name = names[model.upper()]
    smt_options.setdefault("print_global", False)
    try:
        return getattr(smt_models, name)(**smt_options)
    except AssertionError as error:            # SMT's way of rejecting an undeclared option
        raise ValueError(f"SMTSurrogate: SMT model {name} rejects the options {smt_options}: {error}") from None
    except (ValueError, TypeError, RuntimeError) as error:
        raise ValueError(f"SMTSurrogate: SMT model {name} cannot be built with {smt_options}: {error}") from None


class SMTSurrogate(SurrogateModel, TrainableSurrogate):
    """OpenMDAO ``SurrogateModel`` wrapping an SMT surrogate, trained by OpenMDAO's ``train(x, y)``
    or by SMT's ``set_training_values(xt, yt)`` then ``train()``.

    Parameters
    ----------
    model : str or smt.surrogate_models.surrogate_model.SurrogateModel
        SMT class name ("KRG", "KPLS", "QP", "RBF", "GENN", ...; case-insensitive) or an untrained
        SMT instance, which is copied (the caller's instance is never trained).
    eval_rmse : bool
        When True, ``predict`` returns ``(mean, rmse)`` with ``rmse = sqrt(s^2)`` of a kriging-type
        model, as OpenMDAO's ``KrigingSurrogate`` does (the metamodel keeps it in the output's
        metadata under ``"rmse"``).
    **smt_options
        Options of the SMT model when ``model`` is a name, e.g. ``theta0=[1e-2]``, ``poly="linear"``.
    """

    def __init__(self, model="KRG", eval_rmse: bool = False, **smt_options):
        super().__init__(eval_rmse=eval_rmse)
        self._prototype = build_smt_model(model, smt_options)
        self.model_name = type(self._prototype).__name__
        if eval_rmse and not self.supports("variances"):
            raise ValueError(f"SMTSurrogate: eval_rmse needs a model with a prediction variance; "
                             f"{self.model_name} has none (use KRG, KPLS, KPLSK, ...)")
        self._columns: list = []               # per output column: a trained SMT model or a float constant
        self._num_inputs = None
        self._training = None                  # (xt, yt) of set_training_values

    def _declare_options(self):
        self.options.declare("eval_rmse", types=bool, default=False,
                             desc="predict returns (mean, rmse) with the kriging standard deviation")

    def supports(self, capability: str) -> bool:
        """Whether the SMT model provides ``capability`` ("derivatives", "variances",
        "variance_derivatives", ...)."""
        return bool(self._prototype.supports.get(capability, False))

    @property
    def num_inputs(self) -> int | None:
        """Inputs per point nx of the training data (None before training)."""
        return self._num_inputs

    @property
    def num_outputs(self) -> int | None:
        """Output columns ny of the training data (None before training)."""
        return len(self._columns) if self.trained else None

    @property
    def is_trained(self) -> bool:
        return self.trained

    @property
    def surrogate_label(self) -> str:
        return f"SMTSurrogate ({self.model_name})"

    def set_training_values(self, xt, yt):
        """Store training inputs ``xt`` (n, nx) and outputs ``yt`` (n,) or (n, ny) for ``train()``
        (checked there)."""
        self._training = (np.array(xt, dtype=float), np.array(yt, dtype=float))

    @property
    def trained_models(self) -> list:
        """The trained SMT model of each output column (a float for a constant column)."""
        return list(self._columns)

    def train(self, x=None, y=None):
        """Fit one SMT model per output column to ``x`` (n, nx) and ``y`` (n,) or (n, ny), or, called
        without arguments, to the values of ``set_training_values``."""
        if x is None and y is None:
            if self._training is None:
                raise ValueError(f"SMTSurrogate ({self.model_name}): no training values; call "
                                 "set_training_values(xt, yt) before train(), or pass train(x, y)")
            x, y = self._training
        elif x is None or y is None:
            raise ValueError(f"SMTSurrogate ({self.model_name}): train takes both x and y, or neither "
                             "(after set_training_values)")
        x = np.asarray(x, dtype=float)
        x = x[:, None] if x.ndim == 1 else x
        y = np.asarray(y, dtype=float)
        y = y[:, None] if y.ndim == 1 else y.reshape(y.shape[0], -1)
        if x.ndim != 2 or x.shape[0] != y.shape[0]:
            raise ValueError(f"SMTSurrogate ({self.model_name}): training inputs {x.shape} and outputs {y.shape} "
                             "must have the same number of points (rows)")
        if x.shape[0] < 2:
            raise ValueError(f"SMTSurrogate ({self.model_name}): at least 2 training points are needed, "
                             f"got {x.shape[0]}")
        for label, values in (("inputs", x), ("outputs", y)):
            if not np.all(np.isfinite(values)):
                raise ValueError(f"SMTSurrogate ({self.model_name}): training {label} contain NaN or infinite values "
                                 f"(rows {np.flatnonzero(~np.all(np.isfinite(values), axis=1)).tolist()})")
        columns = []
        for column in y.T:
            if np.ptp(column) == 0.0:
                columns.append(float(column[0]))
                continue
            model = copy.deepcopy(self._prototype)
            model.set_training_values(x, column[:, None])
            with single_threaded_blas():
                model.train()
            columns.append(model)
        self._columns, self._num_inputs = columns, x.shape[1]    # replaced only after every fit succeeded
        super().train(x, y)

    def predict(self, x):
        """Mean prediction (n, ny) at ``x`` (nx,) or (n, nx); with ``eval_rmse`` also the rmse."""
        super().predict(x)
        points = self._points(x)
        mean = self._mean(points)
        if self.options["eval_rmse"]:
            return mean, np.sqrt(self.predict_variance(points))
        return mean

    def predict_values(self, x):
        """Mean prediction (n, ny) at points ``x`` (n, nx) (interface verb: never the rmse)."""
        super().predict(x)
        return self._mean(self._interface_points(x))

    def predict_derivatives(self, x, kx: int):
        """d(mean)/d(x[:, kx]) (n, ny) at points ``x`` (n, nx), from SMT's derivative prediction."""
        super().predict(x)
        self._require("derivatives", "derivatives")
        points, kx = self._interface_points(x), self._input_index(kx)
        return np.column_stack([np.zeros(len(points)) if isinstance(model, float)
                                else model.predict_derivatives(points, kx)[:, 0] for model in self._columns])

    def _mean(self, points):
        return np.column_stack([np.full(len(points), model) if isinstance(model, float)
                                else model.predict_values(points)[:, 0] for model in self._columns])

    def predict_variance(self, x):
        """Kriging prediction variance s^2 (n, ny), clipped at zero (round-off at training points)."""
        super().predict(x)
        self._require("variances", "prediction variance")
        points = self._points(x)
        variance = np.column_stack([np.zeros(len(points)) if isinstance(model, float)
                                    else model.predict_variances(points)[:, 0] for model in self._columns])
        return np.maximum(variance, 0.0)

    def linearize(self, x):
        """Jacobian d(mean)/dx: (ny, nx) at one point ``x`` (nx,), (n, ny, nx) at points (n, nx)."""
        super().predict(x)
        self._require("derivatives", "derivatives")
        return self._jacobian(x, "predict_derivatives")

    def linearize_variance(self, x):
        """Jacobian d(s^2)/dx, shaped as ``linearize``."""
        super().predict(x)
        self._require("variance_derivatives", "variance derivatives")
        return self._jacobian(x, "predict_variance_derivatives")

    def _jacobian(self, x, method: str):
        points = self._points(x)
        jac = np.zeros((len(points), len(self._columns), self._num_inputs))
        for i, model in enumerate(self._columns):
            if isinstance(model, float):
                continue
            if method == "predict_variance_derivatives" and len(points) == 1:
                jac[0, i] = model.predict_variance_gradient(points[0]).ravel()   # one call for all inputs
                continue
            for k in range(self._num_inputs):
                jac[:, i, k] = getattr(model, method)(points, k)[:, 0]
        return jac[0] if np.ndim(x) == 1 else jac

    def _points(self, x):
        points = np.atleast_2d(np.asarray(x, dtype=float))
        if points.ndim != 2 or points.shape[1] != self._num_inputs:
            raise ValueError(f"SMTSurrogate ({self.model_name}): prediction points have shape {np.shape(x)}, "
                             f"expected ({self._num_inputs},) or (n, {self._num_inputs})")
        return points

    def _require(self, capability: str, what: str):
        if not self.supports(capability):
            raise ValueError(f"SMTSurrogate: SMT model {self.model_name} provides no {what} "
                             f"(SMT supports['{capability}'] is False)")


__all__ = ["SMTSurrogate", "build_smt_model", "single_threaded_blas", "smt_model_names"]
