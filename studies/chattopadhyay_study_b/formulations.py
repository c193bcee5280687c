"""Min Sum-beta (Eqs. 3-4) and the K-S function (Eqs. 5-6) of study B on the sequential
approximate optimizer, from the reference blade, with the library's multiobjective runner."""

from __future__ import annotations

from pathlib import Path

from mdo_rotor.api import MultiobjectiveSetup, SAODriver, implied_targets, json_ready, run_formulation

from . import analysis
from .paper import METHODS, TABLE_3

SAO_SETTINGS = {"approximation": "linear", "move_limit": 0.15, "move_limit_min": 1e-3, "move_limit_shrink": 0.5,
                "tol": 1e-3, "converge_cycles": 3, "feasibility_tol": 1e-3}
MAX_CYCLES = {"full": 40, "quick": 12}
KS_RHO = 200.0                           # not stated for study B; study A's (digest 1.3)


def reference_analysis(quick: bool = False) -> dict:
    """The reference blade analysed: ``loads`` (N, N m), ``power_coefficient``, ``values`` (the
    report's units) and ``design`` (Table 4's units)."""
    problem = analysis.build_problem(quick, name="chattopadhyay_b_reference")
    problem.setup()
    analysis.set_flight_condition(problem)
    analysis.set_design(problem, analysis.reference_design())
    problem.run_model()
    return json_ready({"loads": {name: float(problem.get_val(name)[0]) for name in analysis.LOADS},
                       "power_coefficient": float(problem.get_val("CP")[0]),
                       "values": analysis.report_values(problem),
                       "design": analysis.design_in_report_units(analysis.reference_design())})


def min_sum_beta_targets(reference_objectives: dict) -> dict:
    """Eq. 4's targets implied by Table 3's Min Sum-beta optimum (f_z 0.171 and m_z 1.37 against
    0.201 and 1.43, beta 0.058 and 0.056), applied to our reference objectives."""
    change = {name: 100.0 * (TABLE_3[name]["min_sum_beta"] / TABLE_3[name]["reference"] - 1.0)
              for name in analysis.OBJECTIVES}
    beta = {"f_z": TABLE_3["beta_1"]["min_sum_beta"], "m_z": TABLE_3["beta_2"]["min_sum_beta"]}
    return implied_targets({name: reference_objectives[name] for name in analysis.OBJECTIVES}, change, beta)


def setup(quick: bool, reference: dict) -> MultiobjectiveSetup:
    """The 32 design variables from the reference, the two objectives, Table 3's constraints."""
    def build(label):
        problem = analysis.build_problem(quick, name=f"chattopadhyay_b_{label}")
        analysis.add_design_variables(problem.model, analysis.design_bounds(analysis.reference_design()))
        return problem

    def prepare(problem):
        analysis.set_flight_condition(problem)
        analysis.set_design(problem, analysis.reference_design())

    def driver():
        return SAODriver(maxiter=MAX_CYCLES["quick" if quick else "full"], **SAO_SETTINGS)

    return MultiobjectiveSetup(build, prepare, tuple(analysis.objectives()),
                               tuple(analysis.constraints(reference["loads"], reference["power_coefficient"])),
                               driver, ("CP", "thrust", "blade_mass", "blade_inertia_about_root", "x_e"),
                               analysis.report_values)


def run_method(method: str, quick: bool, out_dir, reference: dict) -> dict:
    """One formulation from the reference to its optimum, recorded in ``out_dir/<method>_cases.sql``
    (:func:`~mdo_rotor.api.run_formulation`), with its design in Table 4's units."""
    if method not in METHODS:
        raise ValueError(f"method: unknown formulation {method!r}; expected one of {METHODS}")
    beta = TABLE_3["beta_1"]
    result = run_formulation(setup(quick, reference), method, Path(out_dir) / f"{method}_cases.sql",
                             reference["loads"], targets=min_sum_beta_targets(reference["loads"]),
                             beta={"beta_initial": beta["reference"], "beta_lower": beta["lower"],
                                   "beta_upper": beta["upper"]}, rho=KS_RHO)
    result["design_si"] = result.pop("design")
    result["design"] = analysis.design_in_report_units(result["design_si"])
    return result
