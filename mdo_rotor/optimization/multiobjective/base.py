"""What every multiobjective formulation shares: objectives, normalised constraints, the formulation's
component and builder bases (see the package docstring)."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field

import numpy as np
import openmdao.api as om

DEFAULT_RHO = 200.0      # seed 001, ch. III conclusion 6: "rho = 200 proved to be most effective"
_NUMERICAL_ZERO = 1e-10  # an individual optimum below this fraction of the objective's start value counts as zero




@dataclass(frozen=True)
class Objective:
    """One objective: the promoted name of a scalar output, minimized unless ``maximize``;
    ``units`` converts it on the way into the formulation (default: the source's units)."""
    name: str
    maximize: bool = False
    units: str | None = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"objective name must be a non-empty string; got {self.name!r}")
        if not isinstance(self.maximize, bool):
            raise ValueError(f"objective '{self.name}': maximize must be True or False; got {self.maximize!r}")

    @property
    def sign(self) -> float:
        """+1 for a minimized objective, -1 for a maximized one."""
        return -1.0 if self.maximize else 1.0


@dataclass(frozen=True, eq=False)
class Constraint:
    """One constraint on the output ``name`` (``size`` entries): ``lower <= f <= upper`` or
    ``f = equals``. ``ref`` normalises it (default ``|bound|``; needed for a zero bound in the
    K-S envelope) and scales it for the driver when given."""
    name: str
    lower: float | np.ndarray | None = None
    upper: float | np.ndarray | None = None
    equals: float | np.ndarray | None = None
    ref: float | None = None
    size: int = 1
    units: str | None = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"constraint name must be a non-empty string; got {self.name!r}")
        if self.equals is not None and (self.lower is not None or self.upper is not None):
            raise ValueError(f"constraint '{self.name}': equals conflicts with lower/upper; give one or the other")
        if self.equals is None and self.lower is None and self.upper is None:
            raise ValueError(f"constraint '{self.name}' has no bound: give lower, upper or equals")
        if isinstance(self.size, bool) or not isinstance(self.size, (int, np.integer)) or self.size < 1:
            raise ValueError(f"constraint '{self.name}': size must be a positive integer; got {self.size!r}")
        if self.ref is not None and not (isinstance(self.ref, numbers.Real) and np.isfinite(self.ref)
                                         and self.ref > 0.0):
            raise ValueError(f"constraint '{self.name}': ref must be a positive number; got {self.ref!r}")
        for label in ("lower", "upper", "equals"):
            value = getattr(self, label)
            if value is not None:
                try:
                    array = np.broadcast_to(np.asarray(value, dtype=float), (self.size,))
                except ValueError:
                    raise ValueError(f"constraint '{self.name}': {label} has shape {np.shape(value)}, "
                                     f"not broadcastable to its size {self.size}") from None
                if not np.all(np.isfinite(array)):
                    raise ValueError(f"constraint '{self.name}': {label} must be finite")
        if self.lower is not None and self.upper is not None and np.any(self.bound("lower") > self.bound("upper")):
            raise ValueError(f"constraint '{self.name}': lower exceeds upper")

    def bound(self, label) -> np.ndarray:
        """The ``lower``, ``upper`` or ``equals`` bound broadcast to the constraint's size."""
        return np.broadcast_to(np.asarray(getattr(self, label), dtype=float), (self.size,)).copy()

    def sides(self):
        """The inequality sides ``(label, sign, bound, scale)`` of ``g = sign (f - bound) / scale``
        (upper side first)."""
        sides = []
        for label, sign in (("upper", 1.0), ("lower", -1.0)):
            if getattr(self, label) is None:
                continue
            bound = self.bound(label)
            scale = np.full(self.size, float(self.ref)) if self.ref is not None else np.abs(bound)
            if np.any(scale == 0.0):
                raise ValueError(f"constraint '{self.name}': its {label} bound is zero, so ref is needed to "
                                 f"normalise it")
            sides.append((label, sign, bound, scale))
        return sides


def normalised_constraints(constraints, values) -> np.ndarray:
    """The inequality constraints as ``g <= 0`` entries (upper side then lower side of each
    constraint, in order), normalised as in the module docstring."""
    entries = [sign * (np.asarray(value).ravel() - bound) / scale
               for c, value in zip(constraints, values) for _, sign, bound, scale in c.sides()]
    return np.concatenate(entries) if entries else np.zeros(0)


# -- input checks and wiring -------------------------------------------------------------------

def _model_of(target) -> om.Group:
    if isinstance(target, om.Problem):
        return target.model
    if isinstance(target, om.Group):
        return target
    raise TypeError(f"a multiobjective builder needs an om.Problem or its model (an om.Group); got {target!r}")


def _objectives(items) -> tuple[Objective, ...]:
    if isinstance(items, (str, Objective)):
        items = [items]
    try:
        items = list(items)
    except TypeError:
        raise TypeError(f"objectives must be a list of names or Objective objects; got {items!r}") from None
    objectives = tuple(item if isinstance(item, Objective) else Objective(item) for item in items)
    if not objectives:
        raise ValueError("the objective list is empty: a multiobjective formulation needs at least one objective")
    names = [o.name for o in objectives]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError(f"objective {', '.join(repr(d) for d in duplicates)} is given more than once")
    return objectives


def _constraints(items) -> tuple[Constraint, ...]:
    if isinstance(items, Constraint):
        items = [items]
    constraints = tuple(items)
    for item in constraints:
        if not isinstance(item, Constraint):
            raise TypeError(f"constraints must be Constraint objects; got {item!r}")
    names = [c.name for c in constraints]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError(f"constraint {', '.join(repr(d) for d in duplicates)} is given more than once; give "
                         f"both bounds in one Constraint")
    return constraints


def _positive_rho(rho) -> float:
    if isinstance(rho, bool) or not (isinstance(rho, numbers.Real) and np.isfinite(rho) and rho > 0.0):
        raise ValueError(f"rho (the K-S draw-down factor) must be a positive finite number; got {rho!r}")
    return float(rho)


class _FormulationComp(om.ExplicitComponent):
    """Base of the formulation components: inputs ``objective_k`` (scalars) and
    ``constraint_j`` (their sizes) fed from the user's outputs, checked at set-up."""

    def initialize(self):
        self.options.declare("objectives", types=tuple, recordable=False, desc="Objective specs")
        self.options.declare("constraints", types=tuple, default=(), recordable=False, desc="Constraint specs")
        self.options.declare("formulation", types=str, default="multiobjective formulation",
                             desc="name used in error messages")

    def _add_response_inputs(self):
        for k, objective in enumerate(self.options["objectives"]):
            self.add_input(f"objective_{k}", val=1.0, units=objective.units, desc=f"objective '{objective.name}'")
        for j, constraint in enumerate(self.options["constraints"]):
            self.add_input(f"constraint_{j}", val=np.ones(constraint.size), units=constraint.units,
                           desc=f"constraint '{constraint.name}'")

    def _check_sources(self):
        """Every response input must be fed by a model output (an unconnected input gets an
        automatic source with a default value, which would silently optimize a constant)."""
        pairs = [(f"objective_{k}", "objective", o.name) for k, o in enumerate(self.options["objectives"])]
        pairs += [(f"constraint_{j}", "constraint", c.name) for j, c in enumerate(self.options["constraints"])]
        for input_name, kind, user_name in pairs:
            if self.get_source(input_name).startswith("_auto_ivc."):
                raise ValueError(f"{self.options['formulation']}: {kind} '{user_name}' is not an output of the model "
                                 f"(it names an input, e.g. a design variable; objectives and constraints must be "
                                 f"computed outputs, and a bound on a design variable belongs in add_design_var)")

    def _objective_inputs(self, inputs) -> np.ndarray:
        return np.array([inputs[f"objective_{k}"][0] for k in range(len(self.options["objectives"]))])


def _connect(model, path, objectives, constraints):
    for k, objective in enumerate(objectives):
        model.connect(objective.name, f"{path}.objective_{k}")
    for j, constraint in enumerate(constraints):
        model.connect(constraint.name, f"{path}.constraint_{j}")


def _add_driver_constraints(model, constraints):
    for c in constraints:
        model.add_constraint(c.name, lower=c.lower, upper=c.upper, equals=c.equals, ref=c.ref, units=c.units)


def _driver_success(result) -> bool:
    """``run_driver``'s ``DriverResult.success`` (OpenMDAO 3.3x and later)."""
    return bool(result.success)


def _design_snapshot(problem) -> dict:
    """The design variables' full values (promoted name -> model units)."""
    names = {meta["name"] for meta in problem.model.get_design_vars(get_sizes=False).values()}
    return {name: np.array(problem.get_val(name), dtype=float, copy=True) for name in sorted(names)}


def _restore_design(problem, snapshot):
    for name, value in snapshot.items():
        problem.set_val(name, value)


@dataclass
class _Formulation:
    """What a builder added: its objectives and constraints and its component."""
    objectives: tuple[Objective, ...]
    constraints: tuple[Constraint, ...]
    component: om.ExplicitComponent = field(repr=False)

    @property
    def path(self) -> str:
        if not self.component.pathname:
            raise RuntimeError("the problem is not set up yet: call problem.setup() first")
        return self.component.pathname

    def objective_values(self, problem) -> np.ndarray:
        """``F_k`` at the model's current point (in each Objective's units)."""
        return np.array([float(np.atleast_1d(problem.get_val(f"{self.path}.objective_{k}"))[0])
                         for k in range(len(self.objectives))])

    def constraint_values(self, problem) -> list[np.ndarray]:
        """The constraint outputs at the model's current point, as connected to the formulation."""
        return [np.atleast_1d(problem.get_val(f"{self.path}.constraint_{j}")).copy()
                for j in range(len(self.constraints))]

    def max_constraint(self, problem) -> float:
        """The largest normalised inequality constraint at the model's current point (0 without
        any); ``<= 0`` is feasible."""
        entries = normalised_constraints(self.constraints, self.constraint_values(problem))
        return float(entries.max()) if entries.size else 0.0


# -- K-S envelope (Eqs. 5-6) -------------------------------------------------------------------

