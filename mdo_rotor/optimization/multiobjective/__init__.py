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
- :func:`epsilon_constraint` -> :class:`EpsilonConstraint` (beyond the seed: one objective
  minimized, the others held below levels); :func:`run_epsilon_sweep` traces the Pareto front.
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

from .base import (
    DEFAULT_RHO,
    Constraint,
    Objective,
    normalised_constraints,
)
from .global_criterion import (
    GlobalCriterion,
    GlobalCriterionComp,
    GlobalCriterionResult,
    criterion,
    global_criterion,
    run_global_criterion,
    stage_objective,
)
from .ks import (
    KSCycle,
    KSCycleResult,
    KSEnvelope,
    ReducedObjectivesComp,
    ks_envelope,
    run_ks_cycles,
    switch_rho_when_feasible,
)
from .epsilon_constraint import (
    EpsilonConstraint,
    EpsilonLevelsComp,
    EpsilonPoint,
    epsilon_constraint,
    run_epsilon_sweep,
)
from .min_sum_beta import (
    BetaSettings,
    MinSumBeta,
    TargetDeviationComp,
    min_sum_beta,
)

__all__ = [
    "DEFAULT_RHO",
    "BetaSettings",
    "Constraint",
    "EpsilonConstraint",
    "EpsilonLevelsComp",
    "EpsilonPoint",
    "GlobalCriterion",
    "GlobalCriterionComp",
    "GlobalCriterionResult",
    "KSCycle",
    "KSCycleResult",
    "KSEnvelope",
    "MinSumBeta",
    "Objective",
    "ReducedObjectivesComp",
    "TargetDeviationComp",
    "criterion",
    "epsilon_constraint",
    "global_criterion",
    "ks_envelope",
    "min_sum_beta",
    "normalised_constraints",
    "run_epsilon_sweep",
    "run_global_criterion",
    "run_ks_cycles",
    "stage_objective",
    "switch_rho_when_feasible",
]
