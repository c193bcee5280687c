"""Multiobjective formulations run on one analysis, the way a study compares them: each
formulation (the modified global criterion, Min Sum-beta, the K-S function, or the
epsilon-constraint front) added to a fresh model of the same analysis, solved by the same kind of
driver from the same start, recorded, and summarized alike (objective changes, constraint
margins, design, cycles, analyses).

A study describes its problem once, as a :class:`MultiobjectiveSetup`; :func:`run_formulation`
and :func:`run_front` do the rest.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import openmdao.api as om

from ..optimization.multiobjective.base import _design_snapshot, _restore_design
from ..optimization.multiobjective import (DEFAULT_RHO, epsilon_constraint, global_criterion, ks_envelope,
                                           min_sum_beta, run_epsilon_sweep, run_global_criterion, run_ks_cycles)
from ..utils.checks import choice
from .output import json_ready
from .responses import constraint_margins, recorded_cycles

FORMULATIONS = ("global_criterion", "min_sum_beta", "ks")


@dataclass(frozen=True)
class MultiobjectiveSetup:
    """What every formulation of a study shares.

    Attributes
    ----------
    build : callable
        ``build(name)``: the analysis model with its design variables, not set up (a new problem
        each call; ``name`` labels it).
    prepare : callable
        ``prepare(problem)`` after set-up: the flight condition and the start design.
    objectives, constraints : sequence
        :class:`~mdo_rotor.api.Objective` and :class:`~mdo_rotor.api.Constraint` of the problem.
    driver : callable
        ``driver()``: a new driver. An :class:`~mdo_rotor.api.SAODriver` is given the
        formulation's ``composite_objective`` and, for K-S, the ``cycle_callback`` that freezes
        F_k0 and g_max at each cycle; with any other driver K-S runs its outer cycles by
        :func:`~mdo_rotor.api.run_ks_cycles`.
    recorded : sequence of str
        Outputs the driver records besides its design variables and responses.
    describe : callable, optional
        ``describe(problem)``: the study's own account of the model's current point (its units).
    """

    build: Callable
    prepare: Callable
    objectives: tuple
    constraints: tuple
    driver: Callable
    recorded: tuple = ()
    describe: Callable | None = field(default=None)


def implied_targets(reference: dict, change_percent: dict, beta: dict, maximized=()) -> dict:
    """Min Sum-beta targets a published optimum implies: at that optimum each Eq. 4 constraint of
    seed 001 is active, ``F_k = F~_k (1 + s_k beta_k)`` (``s_k = +1`` minimized, ``-1`` for the
    names in ``maximized``: the optimum falls short of its target by beta), so its printed change
    and final beta give ``F~_k = F_k,ref (1 + change_k/100) / (1 + s_k beta_k)`` (applied to
    ``reference``, ours). The objectives must be positive (Eq. 4 divides by the target); others
    are refused."""
    bad = [name for name, value in reference.items() if not value > 0.0]
    if bad:
        raise ValueError(f"implied_targets: the reference objectives must be positive; {bad} are not")
    unknown = set(maximized) - set(reference)
    if unknown:
        raise ValueError(f"implied_targets: maximized objectives {sorted(unknown)} are not in the reference")
    return {name: reference[name] * (1.0 + change_percent[name] / 100.0)
            / (1.0 + (-1.0 if name in maximized else 1.0) * beta[name]) for name in reference}


def _design(problem) -> dict:
    """The design variables as plain numbers (a scalar for one entry) for a results file."""
    return {name: float(value.ravel()[0]) if value.size == 1 else value.tolist()
            for name, value in _design_snapshot(problem).items()}


def _recording_driver(setup: MultiobjectiveSetup, recorder_path: Path, **options):
    """A new driver with the options it takes (an :class:`~mdo_rotor.api.SAODriver` composes the
    formulation itself; another driver sees its objective as a model output), recording."""
    driver = setup.driver()
    for name, value in options.items():
        if name in driver.options:
            driver.options[name] = value
    driver.recording_options["includes"] = [o.name for o in setup.objectives] + list(setup.recorded)
    driver.add_recorder(om.SqliteRecorder(str(recorder_path)))
    return driver


def _formulation_problem(setup: MultiobjectiveSetup, method: str, recorder_path: Path, *, targets=None,
                         beta=None, rho=DEFAULT_RHO, primary=0):
    """A new model of the analysis with the formulation of ``method`` and its driver, set up and
    prepared."""
    problem = setup.build(method)
    objectives, constraints = list(setup.objectives), list(setup.constraints)
    if method == "global_criterion":
        formulation = global_criterion(problem, objectives, constraints)
        problem.driver = _recording_driver(setup, recorder_path, composite_objective=formulation)
    elif method == "min_sum_beta":
        if targets is None:
            raise ValueError("min_sum_beta: targets are needed (one per objective)")
        beta = dict(beta or {})
        formulation = min_sum_beta(problem, objectives, targets, constraints, **beta)
        problem.driver = _recording_driver(setup, recorder_path)
    elif method == "ks":
        formulation = ks_envelope(problem, objectives, constraints, rho=rho(0, []) if callable(rho) else rho,
                                  constraints_to_driver=True)
        problem.driver = _recording_driver(setup, recorder_path, composite_objective=formulation,
                                           cycle_callback=_ks_cycle_start(formulation, rho))
    else:                                           # the front
        formulation = epsilon_constraint(problem, objectives, constraints, primary=primary)
        problem.driver = _recording_driver(setup, recorder_path)
    problem.setup()
    setup.prepare(problem)
    return problem, formulation


@dataclass(frozen=True)
class CycleStart:
    """A K-S cycle's start as a draw-down schedule sees it: the largest normalised constraint
    there, which is the previous cycle's end (what :class:`~mdo_rotor.api.KSCycle` holds under
    :func:`~mdo_rotor.api.run_ks_cycles`)."""
    max_constraint: float


def _ks_cycle_start(formulation, rho):
    """The SAO driver's cycle callback: freeze F_k0 and g_max and, for a schedule ``rho(cycle,
    history)`` (e.g. :func:`~mdo_rotor.api.switch_rho_when_feasible`), set the cycle's draw-down
    factor from the starts so far."""
    if not callable(rho):
        return formulation.update_normalisation
    starts = []

    def begin(problem):
        starts.append(CycleStart(float(formulation.max_constraint(problem))))
        # the ends of the cycles before this one: the starts after the first
        formulation.update_normalisation(problem, rho=rho(len(starts) - 1, starts[1:]))
        schedule.append((formulation.rho, starts[-1].max_constraint))

    schedule = formulation.schedule = []
    return begin


def _changes(objectives, values, reference: dict) -> dict:
    return {o.name: 100.0 * (value / reference[o.name] - 1.0) for o, value in zip(objectives, values)}


def run_formulation(setup: MultiobjectiveSetup, method: str, recorder_path, reference: dict, *, targets=None,
                    beta=None, rho=DEFAULT_RHO) -> dict:
    """One formulation (``"global_criterion"`` with its single-objective pre-runs,
    ``"min_sum_beta"`` with ``targets`` and ``beta`` (``beta_initial``, ``beta_lower``,
    ``beta_upper``), ``"ks"`` with ``rho`` (a number, or a schedule ``rho(cycle, history)`` of
    the cycle starts so far, each with its ``max_constraint``), its F_k0 and g_max frozen at each
    cycle's start and the constraints also passed to the driver) from the start to its optimum, recorded in
    ``recorder_path``. ``reference``: the objectives at the start ({name: value}, the
    objectives' units).

    Returns ``method``, ``success`` (the driver's verdict on the last run), ``message``,
    ``objectives``, ``objective_change_percent``, ``constraints`` and
    ``max_constraint_violation`` (:func:`~mdo_rotor.api.constraint_margins`), ``design``,
    ``values`` (``describe``), ``cycles`` and ``history`` (every recorded cycle, each with its
    objectives and design), ``analyses`` (exact analyses recorded), ``seconds``, for the global
    criterion ``ideal`` (the single-objective optima) and ``ideal_success``, and for K-S with a
    schedule on the sequential approximate optimizer ``rho_per_cycle`` and
    ``max_constraint_per_cycle`` (the largest normalised constraint at each cycle's start)."""
    method = choice(method, FORMULATIONS, "method", "formulation")
    path = Path(recorder_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    problem, formulation = _formulation_problem(setup, method, path, targets=targets, beta=beta, rho=rho)
    started, extra = time.perf_counter(), {}
    if method == "global_criterion":
        result = run_global_criterion(problem, formulation)
        success = bool(result.success)
        extra = {"ideal": dict(zip((o.name for o in setup.objectives), result.ideal_values.tolist())),
                 "ideal_success": list(result.ideal_success)}
    elif method == "ks" and "cycle_callback" not in problem.driver.options:
        cycles = run_ks_cycles(problem, formulation, rho=rho if callable(rho) else None)
        success = bool(cycles.converged and cycles.history[-1].driver_success)
        extra = {"ks_cycles": len(cycles.history), "ks_message": cycles.message}
    else:
        success = bool(problem.run_driver().success)
        if getattr(formulation, "schedule", None) is not None:
            extra = {"rho_per_cycle": [rho for rho, _ in formulation.schedule],
                     "max_constraint_per_cycle": [start for _, start in formulation.schedule]}
    problem.run_model()
    seconds = time.perf_counter() - started
    values = formulation.objective_values(problem)
    table, worst = constraint_margins(problem, setup.constraints)
    message = getattr(problem.driver, "message", None) or extra.get("ks_message", "")
    summary = {"method": method, "success": success, "message": message,
               "objectives": dict(zip((o.name for o in setup.objectives), values.tolist())),
               "objective_change_percent": _changes(setup.objectives, values, reference),
               "constraints": table, "max_constraint_violation": worst, "design": _design(problem),
               "values": setup.describe(problem) if setup.describe else None}
    problem.cleanup()
    history, analyses = recorded_cycles(path, {o.name: o.units for o in setup.objectives}, design=True)
    return json_ready({**summary, "cycles": len(history), "analyses": analyses, "history": history,
                       "seconds": seconds, **extra})


def run_front(setup: MultiobjectiveSetup, recorder_path, reference: dict, levels, *, primary: int = 0) -> dict:
    """The Pareto front by the epsilon-constraint method: objective ``primary`` minimized under
    the constraints with the other objective at most each of ``levels`` (fractions of its
    ``reference`` value; two objectives), each point from the start, recorded in
    ``recorder_path``. Returns ``levels``, ``points`` (per level: ``level``, ``success``,
    ``objective_change_percent``, ``max_constraint_violation`` (the constraints' and the level's),
    ``design``) and ``seconds``."""
    if len(setup.objectives) != 2:
        raise ValueError(f"run_front traces the front of two objectives; the setup has {len(setup.objectives)}")
    other = setup.objectives[1 - primary]
    path = Path(recorder_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    problem, formulation = _formulation_problem(setup, "front", path, primary=primary)
    started, points = time.perf_counter(), []
    for level, point in zip(levels, run_epsilon_sweep(problem, formulation,
                                                      [fraction * reference[other.name] for fraction in levels])):
        _restore_design(problem, point.design)
        problem.run_model()
        _, worst = constraint_margins(problem, setup.constraints)
        points.append({"level": float(level), "success": point.success,
                       "objective_change_percent": _changes(setup.objectives, point.objectives, reference),
                       "max_constraint_violation": max(worst, point.max_margin), "design": _design(problem)})
    problem.cleanup()
    return json_ready({"levels": [float(level) for level in levels], "points": points,
                       "seconds": time.perf_counter() - started})
