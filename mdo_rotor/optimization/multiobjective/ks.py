"""The Kreisselmeier-Steinhauser envelope of reduced objectives (seed 001, Eqs. 5-6) and its outer cycles."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field

import numpy as np
import openmdao.api as om
from openmdao.components.ks_comp import KSfunction

from .base import (
    DEFAULT_RHO,
    _add_driver_constraints,
    _connect,
    _constraints,
    _design_snapshot,
    _driver_success,
    _Formulation,
    _FormulationComp,
    _model_of,
    _objectives,
    _positive_rho,
    normalised_constraints,
)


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
        success = _driver_success(problem.run_driver(case_prefix=f"K-S cycle {cycle}"))   # cases named apart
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

