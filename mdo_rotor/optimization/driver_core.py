"""What the drivers of this package share: the design variables and constraints as flat vectors,
one model evaluation whose failed analysis is a result, and its recording.

``GRGDriver``, ``SAODriver`` and ``EGODriver`` are thin OpenMDAO drivers over numpy kernels; each
derives from :class:`DriverCore`, which gives

- :meth:`DriverCore._flat_design`: the design variables flattened in driver scaling, with
  labels (``name`` or ``name[k]``), bounds (unbounded entries infinite; a negative scaler's
  swapped bounds put back in order) and ``d(scaled x)/d(model x)``;
- :meth:`DriverCore._constraint_rows`: the constraints as rows ``r <= 0`` (each finite upper
  bound ``c - u``, each finite lower bound ``l - c``, constraint by constraint, upper before
  lower) followed by equalities ``c - t = 0``, in driver scaling;
- :meth:`DriverCore._model_case`: one run of the model as a context: an ``AnalysisError`` (a
  trim that did not converge) becomes ``success = False`` with its message, the caller may add to
  the message, and the case is recorded with both when the block ends.

Driver scaling is OpenMDAO's: ``ref``/``ref0``/``scaler``/``adder`` and units of
``add_design_var``, ``add_objective`` and ``add_constraint``.
"""

from __future__ import annotations

import contextlib
import numbers
from dataclasses import dataclass

import numpy as np
from openmdao.core.analysis_error import AnalysisError
from openmdao.core.driver import Driver, RecordingDebugging

UNBOUNDED = 1.0e29           # |bound| at or beyond this is no bound (OpenMDAO's INF_BOUND is 1e30)


def bound_array(value, size, default):
    """A bound as a float array of ``size``; None, infinite and |value| >= 1e29 entries become
    ``default``."""
    if value is None:
        return np.full(size, default, dtype=float)
    array = np.broadcast_to(np.asarray(value, dtype=float), (size,)).copy()
    array[~np.isfinite(array) | (np.abs(array) >= UNBOUNDED)] = default
    return array


def affine(meta, size):
    """``(slope, intercept)`` arrays of ``size`` with driver-scaled value = slope * model value +
    intercept: OpenMDAO converts units first, ``(v + unit_adder) unit_scaler``, then scales,
    ``(. + total_adder) total_scaler``."""
    def entry(key, default):
        value = meta.get(key)
        return np.full(size, default) if value is None else np.broadcast_to(np.asarray(value, float), (size,)).copy()

    unit_scaler, unit_adder = entry("unit_scaler", 1.0), entry("unit_adder", 0.0)
    total_scaler, total_adder = entry("total_scaler", 1.0), entry("total_adder", 0.0)
    return unit_scaler * total_scaler, (unit_adder * unit_scaler + total_adder) * total_scaler


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def check_fraction_in_unit_interval(name, value):
    """Option check (``check_valid``): a number strictly between 0 and 1."""
    if not (_is_number(value) and 0.0 < value < 1.0):
        raise ValueError(f"option '{name}' must lie strictly between 0 and 1; got {value!r}")


def check_fraction_up_to_one(name, value):
    """Option check: a number in (0, 1]."""
    if not (_is_number(value) and 0.0 < value <= 1.0):
        raise ValueError(f"option '{name}' must lie in (0, 1]; got {value!r}")


def check_positive(name, value):
    """Option check: a positive, finite number."""
    if not (_is_number(value) and value > 0.0 and np.isfinite(value)):
        raise ValueError(f"option '{name}' must be a positive number; got {value!r}")


def check_non_negative(name, value):
    """Option check: a non-negative, finite number."""
    if not (_is_number(value) and value >= 0.0 and np.isfinite(value)):
        raise ValueError(f"option '{name}' must be a non-negative number; got {value!r}")


@dataclass(frozen=True)
class FlatDesign:
    """The design variables as one vector in driver scaling: ``names`` and ``sizes`` of the
    variables, ``labels`` of the entries, ``lower`` and ``upper`` bounds (infinite when unbounded)
    and ``slope`` = d(scaled x)/d(model x) per entry."""

    names: tuple
    sizes: tuple
    labels: tuple
    lower: np.ndarray
    upper: np.ndarray
    slope: np.ndarray


@dataclass(frozen=True)
class ConstraintRows:
    """The constraints as rows of the flat constraint vector ``c`` (driver scaling): row ``i``
    is ``sign[i] (c[index[i]] - bound[i])``; the first ``n_inequality`` rows are ``<= 0``, the
    others ``= 0``. ``labels`` name each row ``constraint[k] upper|lower|equals``."""

    index: np.ndarray
    sign: np.ndarray
    bound: np.ndarray
    n_inequality: int
    labels: tuple

    def of(self, flat) -> np.ndarray:
        """The rows at the flat constraint values ``flat``."""
        return self.sign * (np.asarray(flat, dtype=float)[self.index] - self.bound)

    def violation(self, rows) -> float:
        """Largest violation of rows (an inequality's excess over zero, an equality's |residual|)."""
        n_in = self.n_inequality
        return float(max(np.max(rows[:n_in], initial=0.0), np.max(np.abs(rows[n_in:]), initial=0.0)))


@dataclass
class ModelCase:
    """The outcome of :meth:`DriverCore._model_case`: ``success``, ``message`` (the caller may
    change both before the case is recorded) and ``error`` (the ``AnalysisError``, if any)."""

    success: bool = True
    message: str = ""
    error: AnalysisError | None = None


COMMON_SUPPORTS = {"optimization": True, "gradients": True, "multiple_objectives": False,
                   "integer_design_vars": False, "distributed_design_vars": False}


class DriverCore(Driver):
    """Base of the package's drivers (see the module docstring). A driver states what it
    supports beyond :data:`COMMON_SUPPORTS` in ``SUPPORTS``; ``history`` and ``message`` (why it
    stopped) start empty."""

    SUPPORTS: dict = {}

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for key, value in {**COMMON_SUPPORTS, **self.SUPPORTS}.items():
            self.supports[key] = value
        self.supports._read_only = True
        self.history: list = []
        self.message = ""
        self._case_success, self._case_message = 1, ""

    def _get_recorder_metadata(self, case_name):
        return {"name": case_name, "timestamp": None, "success": self._case_success, "msg": self._case_message}

    # -- flat vectors -----------------------------------------------------------------------------

    def _flat_design(self) -> FlatDesign:
        bounds = self._autoscaler.get_bounds_scaling("design_var")
        lower, upper, labels, slopes = [], [], [], []
        for name, meta in self._designvars.items():
            size = meta["size"]
            low = bound_array(bounds[name].lower, size, -np.inf)
            high = bound_array(bounds[name].upper, size, np.inf)
            lower.append(np.minimum(low, high))              # a negative scaler swaps them
            upper.append(np.maximum(low, high))
            slopes.append(affine(meta, size)[0])
            labels += [name if size == 1 else f"{name}[{k}]" for k in range(size)]
        if not labels:
            raise RuntimeError(f"{self.msginfo}: the problem has no design variables")
        return FlatDesign(tuple(self._designvars), tuple(meta["size"] for meta in self._designvars.values()),
                          tuple(labels), np.concatenate(lower), np.concatenate(upper), np.concatenate(slopes))

    def _constraint_rows(self) -> ConstraintRows:
        bounds = self._autoscaler.get_bounds_scaling("constraint")
        inequality, equality = [], []          # (flat index, sign, scaled bound, label)
        offset = 0
        for name, meta in self._cons.items():
            size = meta["size"]
            label = (lambda k: name) if size == 1 else (lambda k: f"{name}[{k}]")
            if meta["equals"] is not None:
                target = bound_array(bounds[name].equals, size, np.nan)
                equality += [(offset + k, 1.0, target[k], f"{label(k)} equals") for k in range(size)]
            else:
                for sign, kind, value in ((1.0, "upper", bounds[name].upper), (-1.0, "lower", bounds[name].lower)):
                    bound = bound_array(value, size, np.inf)
                    inequality += [(offset + k, sign, bound[k], f"{label(k)} {kind}")
                                   for k in range(size) if np.isfinite(bound[k])]
            offset += size
        rows = inequality + equality
        return ConstraintRows(np.array([r[0] for r in rows], dtype=int), np.array([r[1] for r in rows], dtype=float),
                              np.array([r[2] for r in rows], dtype=float), len(inequality),
                              tuple(r[3] for r in rows))

    def _flat_constraints(self, driver_scaling: bool = True) -> np.ndarray:
        """Every constraint entry in the order of ``_cons``, flattened."""
        values = self.get_constraint_values(driver_scaling=driver_scaling)
        if not self._cons:
            return np.zeros(0)
        return np.concatenate([np.atleast_1d(values[name]).ravel() for name in self._cons]).astype(float)

    def _objective_value(self, driver_scaling: bool = True) -> float:
        """The (single) objective at the model's point."""
        return float(np.ravel(next(iter(self.get_objective_values(driver_scaling=driver_scaling).values())))[0])

    def _set_scaled_design(self, x) -> None:
        """Set the design variables from the flat driver-scaled vector ``x``."""
        self._vectors["design_var"].set_data(np.asarray(x, dtype=float), driver_scaling=True)
        self._set_design_vars(driver_scaling=True)

    # -- model evaluation -------------------------------------------------------------------------

    @contextlib.contextmanager
    def _model_case(self, name: str, record: bool = True, role: str = "", relevant_only: bool = False):
        """Run the model at its current design variables as case ``name``.

        Yields a :class:`ModelCase` once the model has run: ``success`` False and ``message``
        ``"AnalysisError: ..."`` (after ``role: `` when given) if the analysis failed, else
        ``message`` = ``role``. With ``record`` the case is recorded when the block ends, with the
        ``success`` and ``message`` the block leaves, and ``iter_count`` advances. With
        ``relevant_only`` only the systems between the design variables and the driver's
        responses run (OpenMDAO's relevance); otherwise the whole model, so that outputs that are
        no responses (a trim's power, read for a report) are current too."""
        case = ModelCase(message=role)
        recording = RecordingDebugging(name, self.iter_count, self) if record else contextlib.nullcontext()
        relevance = self._problem().model._relevance.nonlinear_active("iter") if relevant_only \
            else contextlib.nullcontext()
        with recording:
            try:
                with relevance:
                    self._run_solve_nonlinear()
            except AnalysisError as error:
                self._problem().model._clear_iprint()
                case.success, case.error = False, error
                case.message = f"{role}: AnalysisError: {error}" if role else f"AnalysisError: {error}"
            yield case
            self._case_success, self._case_message = int(case.success), case.message
        if record:
            self.iter_count += 1
