"""Min Sum-beta (Eqs. 3-4) and the K-S function (Eqs. 5-6, the draw-down factor switched from 250
to 500) of study C on the sequential approximate optimizer with two-point exponential
approximations (Eqs. 32-33), from the reference blade, with the library's multiobjective runner."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdo_rotor.api import (Constraint, MultiobjectiveSetup, Objective, SAODriver, implied_targets, json_ready,
                           run_formulation, switch_rho_when_feasible)

from . import analysis
from .paper import METHODS, TABLE_5

SAO_SETTINGS = {"approximation": "exponential", "move_limit": 0.1, "move_limit_type": "range", "move_limit_min": 1e-3,
                "move_limit_shrink": 0.5,
                "tol": 1e-3, "converge_cycles": 3, "feasibility_tol": 1e-3}
MAX_CYCLES = {"full": 30, "quick": 6}
KS_RHO = (250.0, 500.0)                  # Ch. V: "two different values ... 250 and 500"
FIRST_FREQUENCY = TABLE_5["first_frequency"]["lower"]            # f_1 >= 1/rev
ROOT_BOUND = TABLE_5["alpha_1"]["upper"]                          # alpha_k <= -0.001
WEIGHT_LIMIT = TABLE_5["weight"]["upper"]                         # W <= 194 lb
SWEEP_BOUND = float(np.tan(np.radians(15.0)))                     # |eps| <= zeta = tan 15 deg (digest 2.C)
MIN_TIP_CHORD_FT = 0.3                                            # not in the report: a buildable tip
# f_1 is the lowest hover mode (per rev), the cruise roots' real parts are in 1/s
OBJECTIVES = (Objective("responses.figure_of_merit", maximize=True),
              Objective("responses.propulsive_efficiency", maximize=True))
RECORDED = ("responses.weight", "responses.hover_frequencies", "responses.cruise_real_parts",
            "responses.hover_CT_sigma", "geometry.solidity", "geometry.mean_chord", "responses.tip_chord")


def objective_names() -> dict:
    """The results file's names of the two objectives."""
    return {"responses.figure_of_merit": "figure_of_merit", "responses.propulsive_efficiency": "propulsive_efficiency"}


def constraints() -> list:
    """Table 5's constraints, normalized by their bounds (f_1: the four lowest hover modes, W) and,
    for the six cruise roots whose bound is -0.001 1/s, by 1 1/s (the roots' own scale); and a
    tip chord of at least 0.3 ft."""
    return [Constraint("responses.hover_frequencies", lower=FIRST_FREQUENCY, ref=FIRST_FREQUENCY,
                       size=analysis.HOVER_MODES),
            Constraint("responses.cruise_real_parts", upper=ROOT_BOUND, ref=1.0, size=analysis.CRUISE_MODES,
                       units="1/s"),
            Constraint("responses.weight", upper=WEIGHT_LIMIT, ref=WEIGHT_LIMIT, units="lbm"),
            Constraint("responses.tip_chord", lower=MIN_TIP_CHORD_FT, ref=MIN_TIP_CHORD_FT, units="ft")]


def design_bounds(reference: dict) -> dict:
    """``{name: (lower, upper, ref)}`` of the 22 design variables (the design group's units). The
    report gives only |eps| <= tan 15 deg; the others (digest section 6): c0 in [0.08, 0.25] and
    the higher chord coefficients within about twice the reference's, the twist coefficients
    within a span that holds both optima, walls from 0.05 in to 1.3 times the reference, each
    leading-edge weight from 0.1 to 3 times the reference's."""
    walls, masses = reference["wall_thickness_root"], reference["nonstructural_mass"][:, 0]
    return {"chord_coefficients": (np.array([0.08, -0.30, -0.80, -0.80]), np.array([0.25, 0.10, 0.20, 0.20]),
                                   np.array([0.121, 0.152, 0.487, 0.461])),
            "twist_coefficients": (np.array([-5.0, -50.0, -20.0, -40.0]), np.array([5.0, -10.0, 50.0, 5.0]),
                                   np.array([1.0, 36.82, 7.43, 17.79])),
            "sweep_coefficients": (np.full(2, -SWEEP_BOUND), np.full(2, SWEEP_BOUND), np.full(2, 0.1)),
            "wall_thickness_root": (np.full(2, 0.05), 1.3 * walls, walls),
            "leading_edge_mass": (0.1 * masses, 3.0 * masses, masses)}


def add_design_variables(model, bounds: dict) -> None:
    """The 22 variables on the design group's outputs; the leading-edge weights are the first
    column of ``nonstructural_mass`` (the skin and honeycomb, the second, stay fixed)."""
    for name, (lower, upper, ref) in bounds.items():
        if name == "leading_edge_mass":
            model.add_design_var("design.nonstructural_mass", indices=np.arange(0, 2 * analysis.NUM_SEGMENTS, 2),
                                 flat_indices=True, lower=lower, upper=upper, ref=ref)
        else:
            model.add_design_var(f"design.{name}", lower=lower, upper=upper, ref=ref)


def reference_analysis(quick: bool = False) -> dict:
    """The reference blade analysed: ``objectives`` ({objective name: value}) and ``values``
    (:func:`analysis.report_values`)."""
    problem = analysis.analysed_reference(quick, "chattopadhyay_c_reference")
    return json_ready({"objectives": {o.name: float(problem.get_val(o.name)[0]) for o in OBJECTIVES},
                       "values": analysis.report_values(problem)})


def min_sum_beta_targets(reference_objectives: dict) -> dict:
    """Eq. 4's targets implied by Table 5's Min Sum-beta optimum (FOM 0.853 and eta 0.787 from
    0.662 and 0.647, beta_1 = 0.006 and beta_2 = 0.010 in Table 5's order, FOM then eta; both
    maximized), applied to our reference objectives."""
    names = {"responses.figure_of_merit": ("figure_of_merit", "beta_1"),
             "responses.propulsive_efficiency": ("propulsive_efficiency", "beta_2")}
    change = {name: 100.0 * (TABLE_5[row]["min_sum_beta"] / TABLE_5[row]["reference"] - 1.0)
              for name, (row, _) in names.items()}
    beta = {name: TABLE_5[column]["min_sum_beta"] for name, (_, column) in names.items()}
    return implied_targets(dict(reference_objectives), change, beta, maximized=tuple(names))


def setup(quick: bool) -> MultiobjectiveSetup:
    """The 22 design variables from the reference, the two objectives, Table 5's constraints;
    total derivatives by forward differences of the whole model (the Floquet analysis has no
    analytic derivatives yet; 22 analyses per cycle)."""
    def build(label):
        problem = analysis.build_problem(quick, name=f"chattopadhyay_c_{label}")
        add_design_variables(problem.model, design_bounds(analysis.reference_design()))
        problem.model.approx_totals(method="fd", step=1e-6, step_calc="rel_avg")
        return problem

    def prepare(problem):
        analysis.set_flight_conditions(problem)
        analysis.set_design(problem, analysis.reference_design())

    def driver():
        return SAODriver(maxiter=MAX_CYCLES["quick" if quick else "full"], **SAO_SETTINGS)

    return MultiobjectiveSetup(build, prepare, OBJECTIVES, tuple(constraints()), driver, RECORDED,
                               analysis.report_values)


def run_method(method: str, quick: bool, out_dir, reference: dict) -> dict:
    """One formulation from the reference to its optimum, recorded in ``out_dir/<method>_cases.sql``
    (:func:`~mdo_rotor.api.run_formulation`), with its design in Table 6's units."""
    if method not in METHODS:
        raise ValueError(f"method: unknown formulation {method!r}; expected one of {METHODS}")
    beta = TABLE_5["beta_1"]
    result = run_formulation(setup(quick), method, Path(out_dir) / f"{method}_cases.sql", reference["objectives"],
                             targets=min_sum_beta_targets(reference["objectives"]),
                             beta={"beta_initial": beta["reference"], "beta_lower": beta["lower"],
                                   "beta_upper": beta["upper"]}, rho=switch_rho_when_feasible(*KS_RHO))
    result["design_si"] = result.pop("design")
    return result
