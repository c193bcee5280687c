"""Min Sum-beta (Weller & Davis; seed 001, Eqs. 3-4): pseudo design variables beta_k bounding each
objective's relative deviation from its target."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import openmdao.api as om

from .base import (
    _add_driver_constraints,
    _connect,
    _constraints,
    _Formulation,
    _FormulationComp,
    _model_of,
    _objectives,
)


@dataclass(frozen=True)
class BetaSettings:
    """Start value and bounds of the Min Sum-beta pseudo design variables ``beta_k``."""
    initial: float
    lower: float
    upper: float | None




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
    nothing but ``beta >= 0``; the seed's own values (its Tables 1, 3 and 5) belong to its studies, and an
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

