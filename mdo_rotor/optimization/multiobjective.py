"""Multiobjective formulations of seed 001, chapter III (Chattopadhyay & McCarthy): the modified
global criterion (Eqs. 1-2), Min Sum-beta (Eqs. 3-4) and the Kreisselmeier-Steinhauser (K-S)
envelope of reduced objectives (Eqs. 5-6), for ``NOBJ`` objectives ``F_k`` and inequality
constraints ``g_j <= 0``, as builders on any OpenMDAO problem.

Each builder takes a problem (or its model) before ``setup``, the objectives (promoted names of
scalar outputs: a string is minimized, ``Objective(name, maximize=True)`` maximized) and the
constraints (:class:`Constraint`). It adds one subsystem holding the formulation's components,
connects the objectives and constraints to it, declares the single objective, the constraints
and any pseudo design variables, and returns an object describing the formulation. The user's
design variables stay as they are; any gradient driver (``ScipyOptimizeDriver``, ``SAODriver``)
solves the result.

- :func:`global_criterion` -> :class:`GlobalCriterion`; :func:`run_global_criterion` performs
  the ``NOBJ`` single-objective pre-runs (Eq. 1's ``F_k(Phi_k*)``) and then minimizes Eq. 1.
- :func:`min_sum_beta` -> :class:`MinSumBeta` (pseudo design variables ``beta_k``); one
  ``run_driver`` solves it.
- :func:`ks_envelope` -> :class:`KSEnvelope` (on ``om.KSComp``); :func:`run_ks_cycles` runs the
  outer cycles: freeze ``F_k0`` and ``g_max`` (Eq. 5) at the cycle's start design, optionally
  change the draw-down factor ``rho``, optimize, repeat. Under ``SAODriver`` pass
  :meth:`KSEnvelope.update_normalisation` as its ``cycle_callback`` instead.

Maximized objectives: the seed minimizes only. Here a maximized ``F_k`` enters every formulation
as the minimization of ``-F_k``, with each relative term divided by a magnitude (``|F_k0|``,
``|F~_k|``), so that maximizing ``F`` and minimizing ``-F`` are the same problem.

Constraint normalisation (the seed gives only the objectives'): an upper bound ``U`` gives
``g = (f - U) / ref``, a lower bound ``L`` gives ``g = (L - f) / ref``, with ``ref = |bound|`` by
default (``f / U - 1`` and ``1 - f / L`` for positive bounds); this is the form the K-S envelope
aggregates and ``g_max`` measures. The driver sees the constraints as OpenMDAO constraints with
the given bounds (and ``ref`` when given).

Objectives and constraints must be outputs of the model: a bound on a design variable itself is
a side constraint (``add_design_var(lower=..., upper=...)``).
"""

from __future__ import annotations

import numbers
import warnings
from dataclasses import dataclass, field

import numpy as np
import openmdao.api as om
from openmdao.components.ks_comp import KSfunction

DEFAULT_RHO = 200.0      # seed 001, ch. III conclusion 6: "rho = 200 proved to be most effective"
_NUMERICAL_ZERO = 1e-10  # an individual optimum below this fraction of the objective's start value counts as zero


@dataclass(frozen=True)
class BetaSettings:
    """Start value and bounds of the Min Sum-beta pseudo design variables ``beta_k``."""
    initial: float
    lower: float
    upper: float | None


# Seed 001, Tables 1, 3 and 5 (beta initial, lower, upper) of studies A (ch. III), B (ch. IV) and C (ch. V).
SEED_BETA_SETTINGS = {
    "A": BetaSettings(0.10, 0.0005, 0.1050),
    "B": BetaSettings(0.100, 0.005, 0.105),
    "C": BetaSettings(0.150, 0.001, 0.200),
}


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

class ReducedObjectivesComp(_FormulationComp):
    """The K-S envelope's vector ``g_3`` (seed 001, Eq. 5 and the text after it): the normalised
    inequality constraints followed by the reduced objectives

        F_k* = s_k (F_k - F_k0) / |F_k0| - g_max                                      (Eq. 5)

    with ``s_k = +1`` for a minimized objective (``F_k / F_k0 - 1 - g_max`` for ``F_k0 > 0``, the
    seed's form) and ``s_k = -1`` for a maximized one (``1 - F_k / F_k0 - g_max`` for
    ``F_k0 > 0``: a relative gain counts as a relative reduction). ``objective_reference``
    (``F_k0``) and ``max_constraint`` (``g_max``) are inputs frozen for a cycle by
    :meth:`KSEnvelope.update_normalisation`. Output ``g`` has shape ``(1, M)``,
    ``M = NCON + NOBJ`` (``NCON`` counting each bounded side of each entry)."""

    def setup(self):
        objectives, constraints = self.options["objectives"], self.options["constraints"]
        self._add_response_inputs()
        self.add_input("objective_reference", val=np.ones(len(objectives)), desc="F_k0, frozen for the cycle")
        self.add_input("max_constraint", val=0.0, desc="g_max, the largest normalised constraint, frozen for the cycle")
        self._sides = [c.sides() for c in constraints]
        self.num_constraint_entries = sum(c.size * len(s) for c, s in zip(constraints, self._sides))
        self.width = self.num_constraint_entries + len(objectives)
        self.add_output("g", shape=(1, self.width), desc="normalised constraints, then reduced objectives (Eq. 5)")

    def setup_partials(self):
        self._check_sources()
        n_obj, row = len(self.options["objectives"]), 0
        for j, (constraint, sides) in enumerate(zip(self.options["constraints"], self._sides)):
            size = constraint.size
            rows = np.concatenate([row + s * size + np.arange(size) for s in range(len(sides))])
            cols = np.tile(np.arange(size), len(sides))
            values = np.concatenate([sign / scale for _, sign, _, scale in sides])
            self.declare_partials("g", f"constraint_{j}", rows=rows, cols=cols, val=values)
            row += size * len(sides)
        reduced = self.num_constraint_entries + np.arange(n_obj)
        for k in range(n_obj):
            self.declare_partials("g", f"objective_{k}", rows=[reduced[k]], cols=[0])
        self.declare_partials("g", "objective_reference", rows=reduced, cols=np.arange(n_obj))
        self.declare_partials("g", "max_constraint", rows=reduced, cols=np.zeros(n_obj, dtype=int),
                              val=-np.ones(n_obj))

    def _reference(self, inputs):
        reference = inputs["objective_reference"]
        if np.any(reference == 0.0):
            k = int(np.nonzero(reference == 0.0)[0][0])
            raise ValueError(f"{self.msginfo}: objective '{self.options['objectives'][k].name}' has F_k0 = 0; "
                             f"Eq. 5 divides by it")
        return reference

    def compute(self, inputs, outputs):
        objectives, constraints = self.options["objectives"], self.options["constraints"]
        reference = self._reference(inputs)
        signs = np.array([o.sign for o in objectives])
        magnitude = np.sign(reference.real) * reference            # |F_k0|, complex-step safe
        reduced = signs * (self._objective_inputs(inputs) - reference) / magnitude - inputs["max_constraint"][0]
        entries = normalised_constraints(constraints, [inputs[f"constraint_{j}"] for j in range(len(constraints))])
        outputs["g"] = np.concatenate([entries, reduced])[None, :]

    def compute_partials(self, inputs, partials):
        objectives = self.options["objectives"]
        reference = self._reference(inputs)
        signs = np.array([o.sign for o in objectives])
        values = self._objective_inputs(inputs)
        sign_reference = np.sign(reference.real)
        for k in range(len(objectives)):
            partials["g", f"objective_{k}"] = signs[k] * sign_reference[k] / reference[k]
        # s (F - F0)/|F0| = s sgn(F0) (F/F0 - 1), so d/dF0 = -s sgn(F0) F / F0^2
        partials["g", "objective_reference"] = -signs * sign_reference * values / reference**2


@dataclass
class KSEnvelope(_Formulation):
    """The K-S formulation (seed 001, Eqs. 5-6) added by :func:`ks_envelope`: objective
    ``<name>.ks.KS``, the envelope (``aggregate``, an ``om.KSComp``) of the ``width = M`` entries
    of ``<name>.terms.g``. ``constraints`` are the inequality constraints folded into it.
    ``reference`` and ``max_constraint_start`` hold the ``F_k0`` and ``g_max`` frozen by the last
    :meth:`update_normalisation`; ``rho`` is the current draw-down factor."""
    aggregate: om.KSComp | None = field(default=None, repr=False)
    rho: float = DEFAULT_RHO
    width: int = 0
    reference: np.ndarray | None = None
    max_constraint_start: float | None = None

    def set_rho(self, rho):
        """Change the draw-down factor (``om.KSComp`` reads its ``rho`` option at every
        evaluation, so this needs no new ``setup``)."""
        self.rho = _positive_rho(rho)
        self.aggregate.options["rho"] = self.rho

    def update_normalisation(self, problem, rho=None):
        """Start a cycle at the model's current point (evaluated there): freeze ``F_k0`` (the
        objectives) and ``g_max`` (the largest normalised inequality constraint, 0 without any),
        and set ``rho`` when given. The envelope changes with them: evaluate the model again
        before reading it. Usable as ``SAODriver``'s ``cycle_callback``."""
        if problem.model.iter_count == 0:
            raise RuntimeError("the model has not been evaluated: run problem.run_model() first")
        if rho is not None:
            self.set_rho(rho)
        reference = self.objective_values(problem)
        for objective, value in zip(self.objectives, reference):
            if not np.isfinite(value) or value == 0.0:
                raise ValueError(f"objective '{objective.name}' is {value} at the start of the cycle; Eq. 5 "
                                 f"normalises by it, so it must be finite and non-zero")
        g_max = self.max_constraint(problem)
        problem.set_val(f"{self.path}.objective_reference", reference)
        problem.set_val(f"{self.path}.max_constraint", g_max)
        self.reference, self.max_constraint_start = reference, g_max

    @property
    def responses(self) -> list[str]:
        """For ``SAODriver``'s ``composite_objective``: the envelope's entries ``g_3``, which the
        driver approximates (Eqs. 17-18 or 32-33) and aggregates exactly by :meth:`compose`."""
        return [f"{self.path}.g"]

    def compose(self, values):
        """Eq. 6 of ``values`` (the entries ``g_3``) and its gradient, by OpenMDAO's KS function
        (the one ``om.KSComp`` evaluates)."""
        g = np.asarray(values, dtype=float).reshape(1, -1)
        value = float(KSfunction.compute(g, self.rho)[0, 0])
        return value, KSfunction.derivatives(g, self.rho)[0][0]

    def envelope_terms(self, problem) -> np.ndarray:
        """The aggregated vector ``g_3`` at the model's current point."""
        return np.asarray(problem.get_val(f"{self.path}.g")).ravel().copy()

    def value(self, problem) -> float:
        """The K-S objective (Eq. 6) at the model's current point."""
        return float(np.asarray(problem.get_val(f"{self.aggregate.pathname}.KS")).ravel()[0])


def ks_envelope(problem, objectives, constraints=(), *, rho=DEFAULT_RHO, constraints_to_driver=False,
                name="ks_envelope") -> KSEnvelope:
    """Add the K-S formulation to ``problem`` (an ``om.Problem`` or its model, before setup):
    subsystem ``name`` with ``terms`` (:class:`ReducedObjectivesComp`, Eq. 5) and ``ks``
    (``om.KSComp``, Eq. 6: ``KS = f_max + ln(sum_m exp(rho (g_m - f_max))) / rho``, so that
    ``max g <= KS <= max g + ln(M) / rho``), the objective ``<name>.ks.KS`` and the equality
    constraints (not aggregated) for the driver. Inequality constraints are folded into the
    envelope (the seed's ``g_3``); with ``constraints_to_driver`` the driver also enforces them
    (the seed does not say which it did). ``rho`` is the draw-down factor (seed: 200 in ch. III,
    250 and 500 in ch. V). Run the cycles with :func:`run_ks_cycles`."""
    model = _model_of(problem)
    objectives, constraints = _objectives(objectives), _constraints(constraints)
    rho = _positive_rho(rho)
    if not isinstance(constraints_to_driver, bool):
        raise ValueError(f"constraints_to_driver must be True or False; got {constraints_to_driver!r}")
    folded = tuple(c for c in constraints if c.equals is None)
    width = sum(c.size * len(c.sides()) for c in folded) + len(objectives)   # a zero bound without ref fails here
    group = om.Group()
    terms = group.add_subsystem("terms", ReducedObjectivesComp(objectives=objectives, constraints=folded,
                                                               formulation=f"K-S envelope '{name}'"))
    aggregate = group.add_subsystem("ks", om.KSComp(width=width, rho=rho))
    group.connect("terms.g", "ks.g")
    model.add_subsystem(name, group)
    _connect(model, f"{name}.terms", objectives, folded)
    model.add_objective(f"{name}.ks.KS")
    _add_driver_constraints(model, [c for c in constraints if c.equals is not None or constraints_to_driver])
    return KSEnvelope(objectives, folded, terms, aggregate=aggregate, rho=rho, width=width)


@dataclass
class KSCycle:
    """One outer K-S cycle: the draw-down factor, the normalisation frozen at its start
    (``objective_reference`` = ``F_k0``, ``max_constraint_start`` = ``g_max``), and at its end
    the objectives ``F_k``, the largest normalised constraint, the envelope (Eq. 6), the design
    and whether the driver reported success."""
    cycle: int
    rho: float
    objective_reference: np.ndarray
    max_constraint_start: float
    objectives: np.ndarray
    max_constraint: float
    ks: float
    design: dict
    driver_success: bool


@dataclass
class KSCycleResult:
    """What :func:`run_ks_cycles` did: one :class:`KSCycle` per cycle, and why it stopped."""
    history: list[KSCycle]
    converged: bool
    message: str

    @property
    def objectives(self) -> np.ndarray:
        """``F_k`` at the last cycle's end (the model is left there)."""
        return self.history[-1].objectives.copy()


def switch_rho_when_feasible(early=250.0, late=500.0, feasibility_tol=0.0):
    """A draw-down schedule for :func:`run_ks_cycles`: ``early`` until a cycle ends feasible
    (largest normalised constraint ``<= feasibility_tol``), ``late`` from then on. Seed 001
    (ch. V, Study C) used "two different values of the factor (rho), 250 and 500" without the
    switching rule; this rule is an assumption."""
    early, late = _positive_rho(early), _positive_rho(late)

    def schedule(cycle, history):
        return late if any(entry.max_constraint <= feasibility_tol for entry in history) else early

    return schedule


def _rho_for_cycle(rho, cycle, history, current):
    if rho is None:
        return current
    if callable(rho):
        return _positive_rho(rho(cycle, list(history)))
    if isinstance(rho, (list, tuple, np.ndarray)):
        if len(rho) == 0:
            raise ValueError("the rho schedule is empty; give at least one value")
        return _positive_rho(rho[min(cycle, len(rho) - 1)])
    return _positive_rho(rho)


def run_ks_cycles(problem, envelope, *, max_cycles=20, rho=None, tol=1e-3, converge_cycles=2) -> KSCycleResult:
    """Run the K-S outer cycles of seed 001 (Eq. 5: "F_k0 represents the value of F_k calculated
    at the beginning of each iteration"; g_max "is held to be constant for each iteration") with
    ``problem``'s driver, from the model's current design:

    1. evaluate the model at the cycle's start design;
    2. set the cycle's draw-down factor and freeze ``F_k0`` and ``g_max`` there;
    3. ``run_driver`` (minimize Eq. 6 with that normalisation; the driver starts from there);
    4. record a :class:`KSCycle` at the driver's final design, which starts the next cycle.

    ``rho``: ``None`` keeps the envelope's, a number sets it, a sequence gives one value per
    cycle (its last repeated), a callable ``rho(cycle, history) -> float`` chooses it (e.g.
    :func:`switch_rho_when_feasible`). Converged when, for ``converge_cycles`` consecutive cycles,
    every objective changed by at most ``tol`` relative to ``|F_k0|`` and the largest normalised
    constraint by at most ``tol``.

    Feasibility: with the constraints only in the envelope, a cycle trades violation against the
    reduced objectives, so it may end with a constraint as high as ``|g_max| + ln(M) / rho`` (the
    envelope cannot rise above its value at the cycle start); the next cycle, normalised there,
    pulls back, so the largest constraint oscillates about zero as it converges (the seed's
    "highly oscillatory" K-S histories, ch. V, Fig. 32) to a residual of order ``ln(M) / rho``.
    Check ``max_constraint``, or build the envelope with ``constraints_to_driver=True``."""
    if not isinstance(envelope, KSEnvelope):
        raise TypeError(f"run_ks_cycles needs the KSEnvelope returned by ks_envelope; got {envelope!r}")
    for label, value, lowest in (("max_cycles", max_cycles, 1), ("converge_cycles", converge_cycles, 1)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < lowest:
            raise ValueError(f"{label} must be a positive integer; got {value!r}")
    if isinstance(tol, bool) or not (isinstance(tol, numbers.Real) and tol >= 0.0):
        raise ValueError(f"tol must be a non-negative number; got {tol!r}")
    history, quiet = [], 0
    problem.run_model()
    for cycle in range(max_cycles):
        envelope.update_normalisation(problem, rho=_rho_for_cycle(rho, cycle, history, envelope.rho))
        success = _driver_success(problem.run_driver())
        problem.run_model()               # the driver's final design, whatever the driver: next cycle's start
        entry = KSCycle(cycle, envelope.rho, envelope.reference.copy(), envelope.max_constraint_start,
                        envelope.objective_values(problem), envelope.max_constraint(problem),
                        envelope.value(problem), _design_snapshot(problem), success)
        history.append(entry)
        if not (np.all(np.isfinite(entry.objectives)) and np.isfinite(entry.ks)):
            return KSCycleResult(history, False, f"non-finite objectives or envelope at the end of cycle {cycle}")
        change = np.max(np.abs(entry.objectives - entry.objective_reference) / np.abs(entry.objective_reference))
        quiet = quiet + 1 if (change <= tol and abs(entry.max_constraint - entry.max_constraint_start) <= tol) else 0
        if quiet >= converge_cycles:
            return KSCycleResult(history, True, f"converged: objectives and constraints changed by at most {tol:g} "
                                                f"in the last {converge_cycles} cycles")
    return KSCycleResult(history, False, f"max_cycles ({max_cycles}) reached")


# -- Min Sum-beta (Eqs. 3-4) -------------------------------------------------------------------

class TargetDeviationComp(_FormulationComp):
    """Min Sum-beta (seed 001, Eqs. 3-4, after Weller & Davis, the seed's Ref. 16): the objective
    ``sum_beta = sum_k beta_k`` (Eq. 3) and the constraints ``beta_margin_k = d_k - beta_k <= 0``
    with the relative deviation from the target ``F~_k``

        d_k = s_k (F_k - F~_k) / |F~_k|                                                 (Eq. 4)

    (``s_k = +1`` minimized: the seed's ``(F_k - F~_k)/F~_k`` for a positive target; ``s_k = -1``
    maximized: ``(F~_k - F_k)/|F~_k|``, the shortfall below the target). ``beta`` is the input the
    pseudo design variables drive."""

    def initialize(self):
        super().initialize()
        self.options.declare("targets", types=np.ndarray, desc="target F~_k of each objective")
        self.options.declare("beta_initial", types=np.ndarray, desc="starting beta_k")

    def setup(self):
        n = len(self.options["objectives"])
        self._add_response_inputs()
        self.add_input("beta", val=self.options["beta_initial"], desc="pseudo design variables beta_k")
        self.add_output("sum_beta", desc="the Min Sum-beta objective (Eq. 3)")
        self.add_output("deviation", shape=n, desc="relative deviation from the target (Eq. 4, left side)")
        self.add_output("beta_margin", shape=n, desc="deviation - beta, <= 0 (Eq. 4)")

    def setup_partials(self):
        self._check_sources()
        n = len(self.options["objectives"])
        scale = self._scale()
        self.declare_partials("sum_beta", "beta", val=np.ones((1, n)))
        self.declare_partials("beta_margin", "beta", rows=np.arange(n), cols=np.arange(n), val=-np.ones(n))
        for k in range(n):
            for output in ("deviation", "beta_margin"):
                self.declare_partials(output, f"objective_{k}", rows=[k], cols=[0], val=scale[k])

    def _scale(self):
        signs = np.array([o.sign for o in self.options["objectives"]])
        return signs / np.abs(self.options["targets"])

    def compute(self, inputs, outputs):
        deviation = self._scale() * (self._objective_inputs(inputs) - self.options["targets"])
        outputs["deviation"] = deviation
        outputs["beta_margin"] = deviation - inputs["beta"]
        outputs["sum_beta"] = np.sum(inputs["beta"])


@dataclass
class MinSumBeta(_Formulation):
    """The Min Sum-beta formulation added by :func:`min_sum_beta`: design variable
    ``<name>.targets.beta``, objective ``<name>.targets.sum_beta``, constraints
    ``<name>.targets.beta_margin <= 0`` plus the problem's constraints; one ``run_driver``
    solves it."""
    targets: np.ndarray | None = None

    def beta(self, problem) -> np.ndarray:
        """The pseudo design variables ``beta_k`` at the model's current point."""
        return np.asarray(problem.get_val(f"{self.path}.beta")).copy()

    def deviation(self, problem) -> np.ndarray:
        """The relative deviations ``d_k`` of Eq. 4 at the model's current point."""
        return np.asarray(problem.get_val(f"{self.path}.deviation")).copy()


def min_sum_beta(problem, objectives, targets, constraints=(), *, beta_initial=0.1, beta_lower=0.0,
                 beta_upper=None, name="min_sum_beta") -> MinSumBeta:
    """Add Min Sum-beta to ``problem`` (an ``om.Problem`` or its model, before setup):
    subsystem ``name`` with ``targets`` (:class:`TargetDeviationComp`), the pseudo design
    variables ``beta_k`` (``NOBJ`` more design variables), the objective ``sum_k beta_k``
    (Eq. 3), the constraints of Eq. 4 and the problem's constraints (``g_2``,
    ``M = NCON + NOBJ``).

    ``targets``: one finite non-zero ``F~_k`` per objective (a sequence in the objectives' order,
    or a dict by name); the seed leaves them to the user. Targets the design cannot reach (beyond
    the Pareto front) make every Eq. 4 constraint active at the optimum, which is then the
    Pareto point minimizing ``sum_k s_k F_k / |F~_k|``; reachable targets leave ``beta`` on its
    lower bound and the point need not be Pareto optimal. ``beta_initial``, ``beta_lower``,
    ``beta_upper`` (scalars or one per objective; ``None`` for no upper bound): the defaults bound
    nothing but ``beta >= 0``; the seed's own values are in :data:`SEED_BETA_SETTINGS`, and an
    upper bound the targets cannot meet makes the problem infeasible."""
    model = _model_of(problem)
    objectives, constraints = _objectives(objectives), _constraints(constraints)
    n = len(objectives)
    if isinstance(targets, dict):
        unknown = sorted(set(targets) - {o.name for o in objectives})
        if unknown:
            raise ValueError(f"targets given for {unknown}, which are not objectives")
        missing = [o.name for o in objectives if o.name not in targets]
        if missing:
            raise ValueError(f"no target for objective(s) {missing}")
        targets = [targets[o.name] for o in objectives]
    targets = np.asarray(targets, dtype=float).ravel()
    if targets.size != n:
        raise ValueError(f"{targets.size} targets for {n} objectives; give one per objective")
    if np.any(~np.isfinite(targets)) or np.any(targets == 0.0):
        raise ValueError(f"targets must be finite and non-zero (Eq. 4 divides by them); got {targets.tolist()}")
    beta = {}
    for label, value in (("beta_initial", beta_initial), ("beta_lower", beta_lower), ("beta_upper", beta_upper)):
        if value is None and label != "beta_upper":
            raise ValueError(f"{label} is needed")
        array = np.full(n, np.inf) if value is None else np.asarray(value, dtype=float)
        try:
            beta[label] = np.broadcast_to(array, (n,)).copy()
        except ValueError:
            raise ValueError(f"{label} has shape {array.shape}; give a scalar or one value per objective") from None
        if np.any(np.isnan(beta[label])) or (label != "beta_upper" and not np.all(np.isfinite(beta[label]))):
            raise ValueError(f"{label} must be finite; got {beta[label].tolist()}")
    if np.any(beta["beta_lower"] > beta["beta_upper"]):
        raise ValueError(f"beta_lower {beta['beta_lower'].tolist()} exceeds beta_upper {beta['beta_upper'].tolist()}")
    if np.any(beta["beta_initial"] < beta["beta_lower"]) or np.any(beta["beta_initial"] > beta["beta_upper"]):
        raise ValueError(f"beta_initial {beta['beta_initial'].tolist()} lies outside [beta_lower, beta_upper]")
    group = om.Group()
    component = group.add_subsystem("targets", TargetDeviationComp(objectives=objectives, targets=targets,
                                                                    beta_initial=beta["beta_initial"],
                                                                    formulation=f"Min Sum-beta '{name}'"))
    model.add_subsystem(name, group)
    _connect(model, f"{name}.targets", objectives, ())
    model.add_design_var(f"{name}.targets.beta", lower=beta["beta_lower"],
                         upper=None if beta_upper is None else beta["beta_upper"])
    model.add_objective(f"{name}.targets.sum_beta")
    model.add_constraint(f"{name}.targets.beta_margin", upper=0.0)
    _add_driver_constraints(model, constraints)
    return MinSumBeta(objectives, constraints, component, targets=targets)


# -- modified global criterion (Eqs. 1-2) ------------------------------------------------------

def criterion(values, ideal):
    """Eq. 1 ``F~_1`` of the objectives ``values`` about the individual optima ``ideal``, and its
    derivatives with respect to both (zero at ``F~_1 = 0``, where the root is not
    differentiable). Complex-step safe."""
    values, ideal = np.ravel(values), np.ravel(ideal)
    relative = (values - ideal) / ideal
    value = np.sqrt(np.sum(relative**2))
    d_relative = relative / value if value.real > 0.0 else np.zeros_like(relative)
    return value, d_relative / ideal, -d_relative * values / ideal**2


def stage_objective(values, ideal, weights):
    """``sum_k w_k F_k + w_c F~_1`` (``weights = [w_1..w_NOBJ, w_c]``) and its gradient with
    respect to the ``F_k``."""
    values, weights = np.ravel(values), np.ravel(weights)
    value, d_values, _ = criterion(values, ideal)
    return weights[:-1] @ values + weights[-1] * value, weights[:-1] + weights[-1] * d_values


class GlobalCriterionComp(_FormulationComp):
    """The modified global criterion (seed 001, Eq. 1, after Chattopadhyay & Chiu, the seed's
    Ref. 24)

        F~_1 = sqrt( sum_k [ (F_k - F_k(Phi_k*)) / F_k(Phi_k*) ]^2 )                    (Eq. 1)

    with ``ideal`` the individually optimized values ``F_k(Phi_k*)`` (a maximized objective needs
    no sign: the terms are squared), and the driver's objective
    ``stage_objective = sum_k w_k F_k + w_c F~_1``: the weights select one objective for each
    pre-run and the criterion afterwards, so one ``setup`` serves every stage."""

    def setup(self):
        n = len(self.options["objectives"])
        self._add_response_inputs()
        self.add_input("ideal", val=np.ones(n), desc="individually optimized values F_k(Phi_k*)")
        self.add_input("stage_weights", val=np.r_[np.zeros(n), 1.0],
                       desc="weights of the objectives and of the criterion in stage_objective")
        self.add_output("criterion", desc="Eq. 1")
        self.add_output("stage_objective", desc="the driver's objective for the current stage")
        self.add_output("objective_values", shape=n, desc="the objectives F_k (for a composite objective)")

    def setup_partials(self):
        self._check_sources()
        n = len(self.options["objectives"])
        for k in range(n):
            self.declare_partials(["criterion", "stage_objective"], f"objective_{k}")
            self.declare_partials("objective_values", f"objective_{k}", rows=[k], cols=[0], val=1.0)
        self.declare_partials(["criterion", "stage_objective"], "ideal")
        self.declare_partials("stage_objective", "stage_weights")

    def _ideal(self, inputs):
        ideal = inputs["ideal"]
        if np.any(ideal == 0.0):
            k = int(np.nonzero(ideal == 0.0)[0][0])
            raise ValueError(f"{self.msginfo}: the individual optimum of objective "
                             f"'{self.options['objectives'][k].name}' is 0; Eq. 1 divides by it")
        return ideal

    def compute(self, inputs, outputs):
        values, ideal = self._objective_inputs(inputs), self._ideal(inputs)
        outputs["criterion"] = criterion(values, ideal)[0]
        outputs["stage_objective"] = stage_objective(values, ideal, inputs["stage_weights"])[0]
        outputs["objective_values"] = values

    def compute_partials(self, inputs, partials):
        values, ideal = self._objective_inputs(inputs), self._ideal(inputs)
        value, d_values, d_ideal = criterion(values, ideal)
        weights = inputs["stage_weights"]
        for k in range(values.size):
            partials["criterion", f"objective_{k}"] = d_values[k]
            partials["stage_objective", f"objective_{k}"] = weights[k] + weights[-1] * d_values[k]
        partials["criterion", "ideal"] = d_ideal[None, :]
        partials["stage_objective", "ideal"] = weights[-1] * d_ideal[None, :]
        partials["stage_objective", "stage_weights"] = np.r_[values, value][None, :]


@dataclass
class GlobalCriterion(_Formulation):
    """The modified global criterion added by :func:`global_criterion`: objective
    ``<name>.criterion.stage_objective``; :func:`run_global_criterion` performs the stages.
    ``ideal`` and ``weights`` mirror the component's inputs as the last stage set them."""
    ideal: np.ndarray | None = None
    weights: np.ndarray | None = None

    def __post_init__(self):
        n = len(self.objectives)
        self.ideal = np.ones(n) if self.ideal is None else self.ideal
        self.weights = np.r_[np.zeros(n), 1.0] if self.weights is None else self.weights

    def set_stage(self, problem, weights, ideal=None):
        """Set the stage objective's weights (and the individual optima) in the model."""
        self.weights = np.asarray(weights, dtype=float).copy()
        problem.set_val(f"{self.path}.stage_weights", self.weights)
        if ideal is not None:
            self.ideal = np.asarray(ideal, dtype=float).copy()
            problem.set_val(f"{self.path}.ideal", self.ideal)

    def criterion(self, problem) -> float:
        """Eq. 1 at the model's current point."""
        return float(np.asarray(problem.get_val(f"{self.path}.criterion")).ravel()[0])

    @property
    def responses(self) -> list[str]:
        """For ``SAODriver``'s ``composite_objective``: the objectives ``F_k``, which the driver
        approximates and composes exactly into the stage objective by :meth:`compose`."""
        return [f"{self.path}.objective_values"]

    def compose(self, values):
        """The current stage objective of ``values`` (the ``F_k``) and its gradient."""
        value, gradient = stage_objective(np.asarray(values, dtype=float), self.ideal, self.weights)
        return float(value), gradient


def global_criterion(problem, objectives, constraints=(), *, name="global_criterion") -> GlobalCriterion:
    """Add the modified global criterion to ``problem`` (an ``om.Problem`` or its model, before
    setup): subsystem ``name`` with ``criterion`` (:class:`GlobalCriterionComp`, Eq. 1), the
    driver objective ``<name>.criterion.stage_objective`` and the constraints (Eq. 2,
    ``g_1j <= 0``) for the driver. Run it with :func:`run_global_criterion`."""
    model = _model_of(problem)
    objectives, constraints = _objectives(objectives), _constraints(constraints)
    group = om.Group()
    component = group.add_subsystem("criterion", GlobalCriterionComp(objectives=objectives,
                                                                     formulation=f"global criterion '{name}'"))
    model.add_subsystem(name, group)
    _connect(model, f"{name}.criterion", objectives, ())
    model.add_objective(f"{name}.criterion.stage_objective")
    _add_driver_constraints(model, constraints)
    return GlobalCriterion(objectives, constraints, component)


@dataclass
class GlobalCriterionResult:
    """What :func:`run_global_criterion` found: the individual optima ``F_k(Phi_k*)``
    (``ideal_values``) with their designs and driver success (empty when the ideals were given),
    and at the criterion's optimum the objectives, Eq. 1, the design and driver success."""
    ideal_values: np.ndarray
    ideal_designs: list[dict]
    ideal_success: list[bool]
    objective_values: np.ndarray
    criterion: float
    design: dict
    success: bool


def run_global_criterion(problem, formulation, ideal_values=None) -> GlobalCriterionResult:
    """Seed 001, Eqs. 1-2 with ``problem``'s driver and constraints: from the model's current
    design, optimize each objective alone (the ``NOBJ`` prior optimizations giving
    ``F_k(Phi_k*)``; each objective divided by its starting magnitude, a maximized one negated),
    then minimize Eq. 1 from the same start. ``ideal_values`` (one per objective) skips the
    pre-runs. The model is left at the criterion's optimum."""
    if not isinstance(formulation, GlobalCriterion):
        raise TypeError(f"run_global_criterion needs the GlobalCriterion returned by global_criterion; "
                        f"got {formulation!r}")
    n = len(formulation.objectives)
    problem.run_model()
    start = _design_snapshot(problem)
    magnitude = np.abs(formulation.objective_values(problem))
    magnitude[magnitude == 0.0] = 1.0
    designs, success = [], []
    if ideal_values is None:
        ideal = np.zeros(n)
        for k, objective in enumerate(formulation.objectives):
            weights = np.zeros(n + 1)
            weights[k] = objective.sign / magnitude[k]
            _restore_design(problem, start)
            formulation.set_stage(problem, weights)
            success.append(_driver_success(problem.run_driver()))
            problem.run_model()
            ideal[k] = formulation.objective_values(problem)[k]
            designs.append(_design_snapshot(problem))
        failed = [o.name for o, ok in zip(formulation.objectives, success) if not ok]
        if failed:
            warnings.warn(f"the driver reported failure in the single-objective pre-run of {failed}; the global "
                          f"criterion uses those results as F_k(Phi_k*) anyway", RuntimeWarning, stacklevel=2)
    else:
        ideal = np.asarray(ideal_values, dtype=float).ravel()
        if ideal.size != n:
            raise ValueError(f"{ideal.size} ideal values for {n} objectives; give one per objective")
    for objective, value, scale in zip(formulation.objectives, ideal, magnitude):
        if not np.isfinite(value) or abs(value) <= _NUMERICAL_ZERO * scale:
            raise ValueError(f"the individual optimum of objective '{objective.name}' is {value:.6g}, zero to within "
                             f"{_NUMERICAL_ZERO:g} of its starting magnitude {scale:.6g}; Eq. 1 divides by it, so it "
                             f"must be finite and clearly non-zero (shift the objective, e.g. F + c)")
    formulation.set_stage(problem, np.r_[np.zeros(n), 1.0], ideal=ideal)
    _restore_design(problem, start)
    final_success = _driver_success(problem.run_driver())
    problem.run_model()
    return GlobalCriterionResult(ideal.copy(), designs, success, formulation.objective_values(problem),
                                 formulation.criterion(problem), _design_snapshot(problem), final_success)
