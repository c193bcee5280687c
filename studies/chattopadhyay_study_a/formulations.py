"""The three multiobjective formulations of study A on the sequential approximate optimizer: the
modified global criterion (Eqs. 1-2, with its two single-objective pre-runs), Min Sum-beta
(Eqs. 3-4) and the K-S function (Eqs. 5-6, rho = 200), each from the calibrated reference blade,
linear approximations with move limits (Eqs. 17-18) and the graph's total derivatives; every
cycle and every analysis recorded."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import openmdao.api as om

from mdo_rotor.api import (SAODriver, constraint_margins, epsilon_constraint, global_criterion, json_ready,
                           ks_envelope, min_sum_beta, recorded_cycles, run_epsilon_sweep, run_global_criterion)

from . import analysis
from .paper import METHODS, PUBLISHED, TABLE_1

# The report's optimizer settings where it gives them (move limits "initially 10-25 %", down to
# 0.1 %), the rest chosen (README: optimizer)
SAO_SETTINGS = {"approximation": "linear", "move_limit": 0.15, "move_limit_min": 1e-3, "move_limit_shrink": 0.5,
                "tol": 1e-3, "converge_cycles": 3, "feasibility_tol": 1e-3}
MAX_CYCLES = {"full": 40, "quick": 12}
# The Pareto front beyond the report: f_z minimized with f_x at most these fractions of its reference
FRONT_LEVELS = {"full": (0.45, 0.55, 0.65, 0.75, 0.85, 0.95), "quick": (0.5, 0.8)}
RECORDED = ["f_z", "f_x", *analysis.LOAD_CONSTRAINTS, "window_frequencies", "thrust", "blade_mass",
            "blade_inertia_about_root", "segment_stress"]


def min_sum_beta_targets(reference_objectives: dict) -> dict:
    """The targets F~_k of Eq. 4, which the report does not print: at its Min Sum-beta optimum each
    Eq. 4 constraint is active, ``F_k = F~_k (1 + beta_k)``, so its printed changes and final betas
    give ``F~_k = F_k,ref (1 + change_k) / (1 + beta_k)`` (digest 1.2: 0.921 and 0.831 of the
    reference), applied to our reference objectives."""
    change = PUBLISHED["objective_change_percent"]["min_sum_beta"]
    beta = {"f_z": TABLE_1["beta_1"]["min_sum_beta"], "f_x": TABLE_1["beta_2"]["min_sum_beta"]}
    return {name: reference_objectives[name] * (1.0 + change[name] / 100.0) / (1.0 + beta[name])
            for name in analysis.OBJECTIVES}


def _driver(quick: bool, recorder_path: Path, **options) -> SAODriver:
    driver = SAODriver(maxiter=MAX_CYCLES["quick" if quick else "full"], **SAO_SETTINGS, **options)
    driver.recording_options["includes"] = list(RECORDED)
    driver.add_recorder(om.SqliteRecorder(str(recorder_path)))
    return driver


def _formulation_problem(method: str, quick: bool, calibration: dict, reference: dict, recorder_path: Path):
    """The model with the formulation of ``method`` and its driver, set up at the reference."""
    problem = analysis.build_problem(quick, calibration["nonstructural_mass"], name=f"chattopadhyay_a_{method}")
    model = problem.model
    analysis.add_design_variables(model, analysis.design_bounds(analysis.reference_design(),
                                                                calibration["nonstructural_mass"]))
    constraints = analysis.constraints(reference["loads"])
    if method == "global_criterion":
        formulation = global_criterion(problem, analysis.objectives(), constraints)
        problem.driver = _driver(quick, recorder_path, composite_objective=formulation)
    elif method == "min_sum_beta":
        beta = TABLE_1["beta_1"]
        formulation = min_sum_beta(problem, analysis.objectives(), min_sum_beta_targets(reference["loads"]),
                                   constraints, beta_initial=beta["reference"], beta_lower=beta["lower"],
                                   beta_upper=beta["upper"])
        problem.driver = _driver(quick, recorder_path)
    elif method == "ks":
        formulation = ks_envelope(problem, analysis.objectives(), constraints,
                                  rho=PUBLISHED["settings"]["ks_rho"], constraints_to_driver=True)
        problem.driver = _driver(quick, recorder_path, composite_objective=formulation)
        problem.driver.options["cycle_callback"] = formulation.update_normalisation
    elif method == "pareto_front":
        objectives = analysis.objectives()
        formulation = epsilon_constraint(problem, objectives, constraints, primary=0)
        problem.driver = _driver(quick, recorder_path)
    else:
        raise ValueError(f"method: unknown formulation {method!r}; expected one of {METHODS}")
    problem.setup()
    analysis.set_flight_condition(problem)
    analysis.set_design(problem, {**analysis.reference_design(),
                                  "nonstructural_mass": calibration["nonstructural_mass"]})
    return problem, formulation, constraints


def reference_analysis(quick: bool = False) -> dict:
    """The calibrated reference blade (:func:`analysis.calibrate`) analysed: ``calibration``,
    ``loads`` (the six root loads, N and N m, our reference values), ``values`` (the report's
    units, :func:`analysis.report_values`), ``design`` (Table 2's units)."""
    calibration = analysis.calibrate(quick)
    problem = analysis.build_problem(quick, calibration["nonstructural_mass"], name="chattopadhyay_a_reference")
    problem.setup()
    analysis.set_flight_condition(problem)
    design = {**analysis.reference_design(), "nonstructural_mass": calibration["nonstructural_mass"]}
    analysis.set_design(problem, design)
    problem.run_model()
    loads = {name: float(problem.get_val(name)[0]) for name in analysis.LOADS}
    return json_ready({"calibration": calibration, "loads": loads, "values": analysis.report_values(problem),
                       "design": analysis.design_in_report_units(design)})


def run_method(method: str, quick: bool, out_dir, reference: dict) -> dict:
    """One formulation from the reference to its optimum (README: optimizer), recorded in
    ``out_dir/<method>_cases.sql``. Returns ``success`` (the driver's verdict: converged and
    feasible), ``message``, ``objective_change_percent``, ``objectives_lb``, ``constraints``,
    ``max_constraint_violation`` (normalized; at most 0 when feasible), ``values`` (report units),
    ``design`` (Table 2's units), ``cycles``, ``analyses``, ``history`` (per cycle), ``seconds``
    and, for the global criterion, its ``ideal`` single-objective optima."""
    if method not in METHODS:
        raise ValueError(f"method: unknown formulation {method!r}; expected one of {METHODS}")
    path = Path(out_dir) / f"{method}_cases.sql"
    path.parent.mkdir(parents=True, exist_ok=True)
    problem, formulation, constraints = _formulation_problem(method, quick, reference["calibration"], reference,
                                                             path)
    started = time.perf_counter()
    extra = {}
    if method == "global_criterion":
        result = run_global_criterion(problem, formulation)
        extra["ideal"] = {name: float(value) / analysis.LBF
                          for name, value in zip(analysis.OBJECTIVES, result.ideal_values)}
        extra["ideal_success"] = list(result.ideal_success)
        success = bool(result.success)
    else:
        success = bool(problem.run_driver().success)
    problem.run_model()
    seconds = time.perf_counter() - started
    driver = problem.driver
    table, worst = constraint_margins(problem, constraints)
    objectives = {name: float(problem.get_val(name)[0]) for name in analysis.OBJECTIVES}
    design = {name: np.asarray(problem.get_val(name)).tolist() if name == "nonstructural_mass"
              else float(problem.get_val(name)[0]) for name in analysis.DESIGN_VARIABLES}
    values = analysis.report_values(problem)
    problem.cleanup()
    history, analyses = recorded_cycles(path, {name: "lbf" for name in analysis.OBJECTIVES})
    return json_ready({
        "method": method, "success": success, "message": driver.message,
        "objective_change_percent": {name: 100.0 * (objectives[name] / reference["loads"][name] - 1.0)
                                     for name in analysis.OBJECTIVES},
        "objectives_lb": {name: value / analysis.LBF for name, value in objectives.items()},
        "constraints": table, "max_constraint_violation": worst, "values": values, "design_si": design,
        "design": analysis.design_in_report_units(design), "cycles": len(history), "analyses": analyses,
        "history": history, "seconds": seconds, **extra})


def run_pareto_front(quick: bool, out_dir, reference: dict) -> dict:
    """The Pareto front of f_z and f_x by the epsilon-constraint method (beyond the report): f_z
    minimized under the 21 constraints with f_x at most each of ``FRONT_LEVELS`` times its
    reference value, each point from the reference, recorded in ``out_dir/pareto_front_cases.sql``.
    Returns ``levels`` and ``points`` (per level: ``objective_change_percent``, ``success``,
    ``max_constraint_violation`` over the 21 constraints, ``design``), ``seconds``."""
    path = Path(out_dir) / "pareto_front_cases.sql"
    path.parent.mkdir(parents=True, exist_ok=True)
    problem, formulation, constraints = _formulation_problem("pareto_front", quick, reference["calibration"],
                                                             reference, path)
    levels = FRONT_LEVELS["quick" if quick else "full"]
    started = time.perf_counter()
    points = []
    for level, point in zip(levels, run_epsilon_sweep(problem, formulation,
                                                      [fraction * reference["loads"]["f_x"] for fraction in levels])):
        analysis.set_design(problem, point.design)
        problem.run_model()
        _, worst = constraint_margins(problem, constraints)
        points.append({"level": level, "success": point.success,
                       "objective_change_percent": {name: 100.0 * (value / reference["loads"][name] - 1.0)
                                                    for name, value in zip(analysis.OBJECTIVES, point.objectives)},
                       "max_constraint_violation": max(worst, point.max_margin),
                       "design": analysis.design_in_report_units({name: np.asarray(value).tolist()
                                                                  if name == "nonstructural_mass" else float(value[0])
                                                                  for name, value in point.design.items()})})
    problem.cleanup()
    return json_ready({"levels": list(levels), "points": points, "seconds": time.perf_counter() - started})
