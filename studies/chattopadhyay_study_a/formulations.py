"""The three multiobjective formulations of study A on the sequential approximate optimizer: the
modified global criterion (Eqs. 1-2, with its two single-objective pre-runs), Min Sum-beta
(Eqs. 3-4) and the K-S function (Eqs. 5-6, rho = 200), each from the calibrated reference blade,
linear approximations with move limits (Eqs. 17-18) and the graph's total derivatives; every
cycle and every analysis recorded."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import (MultiobjectiveSetup, SAODriver, implied_targets, json_ready, run_formulation,
                           run_front)

from . import analysis
from .paper import METHODS, PUBLISHED, TABLE_1

# The report's optimizer settings where it gives them (move limits "initially 10-25 %", down to
# 0.1 %), the rest chosen (README: optimizer)
SAO_SETTINGS = {"approximation": "linear", "move_limit": 0.15, "move_limit_min": 1e-3, "move_limit_shrink": 0.5,
                "tol": 1e-3, "converge_cycles": 3, "feasibility_tol": 1e-3}
MAX_CYCLES = {"full": 40, "quick": 12}
# The Pareto front beyond the report: f_z minimized with f_x at most these fractions of its reference
FRONT_LEVELS = {"full": (0.45, 0.55, 0.65, 0.75, 0.85, 0.95), "quick": (0.5, 0.8)}
RECORDED = [*analysis.LOAD_CONSTRAINTS, "window_frequencies", "thrust", "blade_mass", "blade_inertia_about_root",
            "segment_stress"]


def min_sum_beta_targets(reference_objectives: dict) -> dict:
    """The targets F~_k of Eq. 4, which the report does not print, from its Min Sum-beta optimum
    (:func:`~mdo_rotor.api.implied_targets`: 0.921 and 0.831 of the reference, digest 1.2),
    applied to our reference objectives."""
    beta = {"f_z": TABLE_1["beta_1"]["min_sum_beta"], "f_x": TABLE_1["beta_2"]["min_sum_beta"]}
    return implied_targets({name: reference_objectives[name] for name in analysis.OBJECTIVES},
                           PUBLISHED["objective_change_percent"]["min_sum_beta"], beta)


def setup(quick: bool, reference: dict) -> MultiobjectiveSetup:
    """The problem every formulation shares: the analysis with the 12 design variables, started at
    the calibrated reference, the two objectives, the 21 constraints, the approximate optimizer."""
    calibration = reference["calibration"]
    start = {**analysis.reference_design(), "nonstructural_mass": calibration["nonstructural_mass"]}

    def build(label):
        problem = analysis.build_problem(quick, calibration["nonstructural_mass"], name=f"chattopadhyay_a_{label}")
        analysis.add_design_variables(problem.model, analysis.design_bounds(analysis.reference_design(),
                                                                            calibration["nonstructural_mass"]))
        return problem

    def prepare(problem):
        analysis.set_flight_condition(problem)
        analysis.set_design(problem, start)

    def driver():
        return SAODriver(maxiter=MAX_CYCLES["quick" if quick else "full"], **SAO_SETTINGS)

    return MultiobjectiveSetup(build, prepare, tuple(analysis.objectives()),
                               tuple(analysis.constraints(reference["loads"])), driver, tuple(RECORDED),
                               analysis.report_values)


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
    ``out_dir/<method>_cases.sql``: :func:`~mdo_rotor.api.run_formulation` (objectives in N),
    with ``design_si`` and ``design`` in Table 2's units, and for the global criterion its
    ``ideal`` single-objective optima."""
    if method not in METHODS:
        raise ValueError(f"method: unknown formulation {method!r}; expected one of {METHODS}")
    beta = TABLE_1["beta_1"]
    result = run_formulation(setup(quick, reference), method, Path(out_dir) / f"{method}_cases.sql",
                             reference["loads"], targets=min_sum_beta_targets(reference["loads"]),
                             beta={"beta_initial": beta["reference"], "beta_lower": beta["lower"],
                                   "beta_upper": beta["upper"]}, rho=PUBLISHED["settings"]["ks_rho"])
    result["design_si"] = result.pop("design")
    result["design"] = analysis.design_in_report_units(result["design_si"])
    return result


def run_pareto_front(quick: bool, out_dir, reference: dict) -> dict:
    """The Pareto front of f_z and f_x by the epsilon-constraint method (beyond the report): f_z
    minimized under the 21 constraints with f_x at most each of ``FRONT_LEVELS`` times its
    reference value, each point from the reference, recorded in ``out_dir/pareto_front_cases.sql``
    (:func:`~mdo_rotor.api.run_front`), each design in Table 2's units."""
    front = run_front(setup(quick, reference), Path(out_dir) / "pareto_front_cases.sql", reference["loads"],
                      FRONT_LEVELS["quick" if quick else "full"])
    for point in front["points"]:
        point["design"] = analysis.design_in_report_units(point["design"])
    return front
