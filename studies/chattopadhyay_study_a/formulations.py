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

from mdo_rotor.api import (SAODriver, global_criterion, json_ready, ks_envelope, min_sum_beta, run_global_criterion)

from . import analysis
from .paper import METHODS, PUBLISHED, TABLE_1

# The report's optimizer settings where it gives them (move limits "initially 10-25 %", down to
# 0.1 %), the rest chosen (README: optimizer)
SAO_SETTINGS = {"approximation": "linear", "move_limit": 0.15, "move_limit_min": 1e-3, "move_limit_shrink": 0.5,
                "tol": 1e-3, "converge_cycles": 3, "feasibility_tol": 1e-3}
MAX_CYCLES = {"full": 40, "quick": 12}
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


def _constraint_table(problem, constraints) -> tuple[list, float]:
    """Per constraint side: ``name``, ``side``, ``value``, ``bound`` (SI) and the normalized margin
    ``-(g)`` (``g = +-(f - bound)/|bound|``, positive inside), with the largest normalized violation."""
    rows, worst = [], -np.inf
    for constraint in constraints:
        value = np.atleast_1d(problem.get_val(constraint.name)).astype(float)
        for side, sign, bound, scale in constraint.sides():
            g = sign * (value - bound) / scale
            worst = max(worst, float(np.max(g)))
            rows.append({"name": constraint.name, "side": side, "value": value.tolist(), "bound": bound.tolist(),
                         "normalized_margin": (-g).tolist()})
    return rows, worst


def _recorded_cycles(recorder_path: Path) -> tuple[list, int]:
    """The recorded cycle points (the SAO driver's ``cycle k:`` cases) in order, each with its run
    (the global criterion's ``f_z alone``, ``f_x alone`` and ``global criterion``; the case names'
    prefix), its message and the two objectives (lb), and the number of exact analyses recorded
    (every other case)."""
    reader = om.CaseReader(str(recorder_path))
    history, analyses = [], 0
    for case in reader.get_cases("driver", recurse=False):
        if not (case.msg or "").startswith("cycle"):
            analyses += 1
            continue
        history.append({"case": case.name, "run": case.name.partition("rank0:")[0].rstrip("_") or "optimization",
                        "message": case.msg,
                        **{name: float(np.ravel(case.get_val(name))[0]) / analysis.LBF
                           for name in analysis.OBJECTIVES}})
    return history, analyses


def run_method(method: str, quick: bool, out_dir, reference: dict) -> dict:
    """One formulation from the reference to its optimum (README: optimizer), recorded in
    ``out_dir/<method>_cases.sql``. Returns ``success`` (the driver's verdict: converged and
    feasible), ``message``, ``objective_change_percent``, ``objectives_lb``, ``constraints``,
    ``max_constraint_violation`` (normalized; at most 0 when feasible), ``values`` (report units),
    ``design`` (Table 2's units), ``cycles``, ``analyses``, ``history`` (per cycle), ``seconds``
    and, for the global criterion, its ``ideal`` single-objective optima."""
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
    table, worst = _constraint_table(problem, constraints)
    objectives = {name: float(problem.get_val(name)[0]) for name in analysis.OBJECTIVES}
    design = {name: np.asarray(problem.get_val(name)).tolist() if name == "nonstructural_mass"
              else float(problem.get_val(name)[0]) for name in analysis.DESIGN_VARIABLES}
    values = analysis.report_values(problem)
    problem.cleanup()
    history, analyses = _recorded_cycles(path)
    return json_ready({
        "method": method, "success": success, "message": driver.message,
        "objective_change_percent": {name: 100.0 * (objectives[name] / reference["loads"][name] - 1.0)
                                     for name in analysis.OBJECTIVES},
        "objectives_lb": {name: value / analysis.LBF for name, value in objectives.items()},
        "constraints": table, "max_constraint_violation": worst, "values": values, "design_si": design,
        "design": analysis.design_in_report_units(design), "cycles": len(history), "analyses": analyses,
        "history": history, "seconds": seconds, **extra})
