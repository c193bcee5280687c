"""The epsilon-constraint method: one objective minimized, every other held below a level, the
levels swept to trace the Pareto front (Haimes, Lasdon and Wismer 1971; Miettinen, *Nonlinear
Multiobjective Optimization*, 1999, section 3.2). Beyond seed 001, whose three formulations each
give one compromise: the front shows what each of them trades.

For objectives ``F_1 .. F_n`` (signs ``s_k``: +1 minimized, -1 maximized) and a primary ``p``:

    minimize   s_p F_p
    subject to (s_k F_k - e_k) / |e_k| <= 0,   k != p,   and the problem's constraints.

Every solution with an active level constraint is weakly Pareto optimal, and with a unique
solution Pareto optimal (Miettinen, Theorems 3.2.1-3.2.4); unlike a weighted sum it reaches the
non-convex parts of a front.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import _add_driver_constraints, _connect, _constraints, _design_snapshot, _driver_success, \
    _Formulation, _FormulationComp, _model_of, _objectives, _restore_design


class EpsilonLevelsComp(_FormulationComp):
    """``primary = s_p F_p`` (the driver's objective) and ``margins`` (one per other objective,
    ``(s_k F_k - e_k)/|e_k| <= 0``) from the objectives and the input ``levels`` (``e_k``, in the
    minimized sense ``s_k F_k``, the objectives' units). Analytic partials."""

    def initialize(self):
        super().initialize()
        self.options.declare("primary", types=int, default=0, lower=0, desc="index of the minimized objective")

    def setup(self):
        objectives, primary = self.options["objectives"], self.options["primary"]
        if primary >= len(objectives):
            raise ValueError(f"{self.options['formulation']}: primary {primary} is not an objective index "
                             f"(there are {len(objectives)})")
        self._add_response_inputs()
        self.others = [k for k in range(len(objectives)) if k != primary]
        self.add_input("levels", val=np.ones(len(self.others)), desc="e_k of the other objectives, minimized sense")
        self.add_output("primary", val=0.0, desc="s_p F_p, the minimized objective")
        self.add_output("margins", val=np.zeros(len(self.others)), desc="(s_k F_k - e_k)/|e_k| <= 0")

    def setup_partials(self):
        self._check_sources()
        objectives, primary = self.options["objectives"], self.options["primary"]
        self.declare_partials("primary", f"objective_{primary}", val=objectives[primary].sign)
        for row, k in enumerate(self.others):
            self.declare_partials("margins", f"objective_{k}", rows=[row], cols=[0])
        self.declare_partials("margins", "levels", rows=np.arange(len(self.others)), cols=np.arange(len(self.others)))

    def _levels(self, inputs):
        levels = inputs["levels"]
        if np.any(levels == 0.0):
            raise ValueError(f"{self.options['formulation']}: a level is zero; the margins divide by it (shift "
                             f"the objective, e.g. F + c)")
        return levels

    def compute(self, inputs, outputs):
        objectives, levels = self.options["objectives"], self._levels(inputs)
        outputs["primary"] = objectives[self.options["primary"]].sign * inputs[f"objective_{self.options['primary']}"]
        values = np.array([objectives[k].sign * inputs[f"objective_{k}"][0] for k in self.others])
        outputs["margins"] = (values - levels) / np.abs(levels)

    def compute_partials(self, inputs, partials):
        objectives, levels = self.options["objectives"], self._levels(inputs)
        values = np.array([objectives[k].sign * inputs[f"objective_{k}"][0] for k in self.others])
        for row, k in enumerate(self.others):
            partials["margins", f"objective_{k}"] = objectives[k].sign / abs(levels[row])
        # d/de [(v - e)/|e|] = -1/|e| - (v - e) sgn(e)/e^2 = -v sgn(e)/e^2
        partials["margins", "levels"] = -values * np.sign(levels) / levels**2


@dataclass
class EpsilonConstraint(_Formulation):
    """The epsilon-constraint formulation added by :func:`epsilon_constraint`: objective
    ``<name>.primary``, constraints ``<name>.margins <= 0`` and the problem's."""
    primary: int = 0

    def set_levels(self, problem, levels):
        """Set the levels ``e_k`` of the objectives other than the primary (their own sense and units:
        an upper bound on a minimized objective, a lower bound on a maximized one)."""
        others = [k for k in range(len(self.objectives)) if k != self.primary]
        levels = np.asarray(levels, dtype=float).ravel()
        if levels.size != len(others) or not np.all(np.isfinite(levels)) or np.any(levels == 0.0):
            raise ValueError(f"levels: expected {len(others)} finite non-zero values (one per objective other than "
                             f"'{self.objectives[self.primary].name}'), got {levels.tolist()}")
        signs = np.array([self.objectives[k].sign for k in others])
        problem.set_val(f"{self.path}.levels", signs * levels)


def epsilon_constraint(problem, objectives, constraints=(), *, primary=0, name="epsilon_constraint"):
    """Add the epsilon-constraint formulation to ``problem`` (an ``om.Problem`` or its model,
    before setup): subsystem ``name`` (an :class:`EpsilonLevelsComp`), the driver objective
    ``<name>.primary``, the level constraints ``<name>.margins <= 0`` and
    the problem's ``constraints``. ``primary`` is the index of the minimized (or maximized)
    objective. Sweep the levels with :func:`run_epsilon_sweep`."""
    model = _model_of(problem)
    objectives, constraints = _objectives(objectives), _constraints(constraints)
    if len(objectives) < 2:
        raise ValueError(f"the epsilon-constraint method needs at least two objectives; got {len(objectives)}")
    if isinstance(primary, bool) or not isinstance(primary, int) or not 0 <= primary < len(objectives):
        raise ValueError(f"primary: expected an objective index in 0..{len(objectives) - 1}, got {primary!r}")
    component = model.add_subsystem(name, EpsilonLevelsComp(objectives=objectives, primary=primary,
                                                            formulation=f"epsilon constraint '{name}'"))
    _connect(model, name, objectives, ())
    model.add_objective(f"{name}.primary")
    model.add_constraint(f"{name}.margins", upper=0.0)
    _add_driver_constraints(model, constraints)
    return EpsilonConstraint(objectives, constraints, component, primary=primary)


@dataclass
class EpsilonPoint:
    """One point of a sweep: the ``levels``, the objectives there, the design, the driver's
    ``success`` and the largest level margin (``<= 0`` when the levels hold)."""
    levels: np.ndarray
    objectives: np.ndarray
    design: dict
    success: bool
    max_margin: float


def run_epsilon_sweep(problem, formulation, levels, *, warm_start=False) -> list[EpsilonPoint]:
    """Solve the formulation for each entry of ``levels`` (one level per other objective, or a
    scalar with two objectives) with ``problem``'s driver, each from the model's design at the
    call (or, with ``warm_start``, from the previous point's). Each run's recorded cases are
    named apart (``"epsilon <k>"``). The model is left at the last point."""
    if not isinstance(formulation, EpsilonConstraint):
        raise TypeError(f"run_epsilon_sweep needs the EpsilonConstraint returned by epsilon_constraint; "
                        f"got {formulation!r}")
    problem.run_model()
    start, points = _design_snapshot(problem), []
    for k, level in enumerate(levels):
        if not warm_start:
            _restore_design(problem, start)
        formulation.set_levels(problem, np.atleast_1d(level))
        success = _driver_success(problem.run_driver(case_prefix=f"epsilon {k}"))
        problem.run_model()
        margins = np.atleast_1d(problem.get_val(f"{formulation.path}.margins"))
        points.append(EpsilonPoint(np.atleast_1d(np.asarray(level, dtype=float)).copy(),
                                   formulation.objective_values(problem), _design_snapshot(problem), success,
                                   float(np.max(margins))))
    return points
