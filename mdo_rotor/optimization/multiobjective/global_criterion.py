"""The modified global criterion (seed 001, Eqs. 1-2) and its single-objective pre-runs."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import openmdao.api as om

from .base import (
    _NUMERICAL_ZERO,
    _add_driver_constraints,
    _connect,
    _constraints,
    _design_snapshot,
    _driver_success,
    _Formulation,
    _FormulationComp,
    _model_of,
    _objectives,
    _restore_design,
)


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
    pre-runs. The model is left at the criterion's optimum. Each run's recorded cases are named
    apart by their prefix (``"<objective> alone"``, ``"global criterion"``), so that no run's
    cases overwrite another's in a shared recorder."""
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
            success.append(_driver_success(problem.run_driver(case_prefix=f"{objective.name} alone")))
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
    final_success = _driver_success(problem.run_driver(case_prefix="global criterion"))
    problem.run_model()
    return GlobalCriterionResult(ideal.copy(), designs, success, formulation.objective_values(problem),
                                 formulation.criterion(problem), _design_snapshot(problem), final_success)
