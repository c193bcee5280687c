"""Seed 001's study A (studies/chattopadhyay_study_a): the calibrated reference blade against the
report's Table 1, the constraint set and the Min Sum-beta targets against the report's own
numbers, the analysis' total derivatives, and the quick study end to end with the report's trend:
every formulation reduces both objectives at a feasible optimum.

Published values: A. Chattopadhyay and T. R. McCarthy, Optimum Design of High-Speed Prop-Rotors
(final report), ch. III, Tables 1-2 and the text (seed 001); derived numbers from the seed 001
digest, sections 1.2, 2.A, 3.1 and 6."""

import json

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.cli import main as mdo_rotor

pytestmark = pytest.mark.filterwarnings("ignore")

TABLE_1_FREQUENCIES = {"f3": (3.05, 3.07, 3.50), "f4": (6.50, 6.76, 6.90), "f5": (9.25, 9.28, 9.50),
                       "f6": (12.50, 12.63, 12.75)}          # lower, reference, upper (per rev)


@pytest.fixture(scope="module")
def analysis(study_module):
    return study_module("chattopadhyay_study_a", "analysis")


@pytest.fixture(scope="module")
def formulations(study_module):
    return study_module("chattopadhyay_study_a", "formulations")


@pytest.fixture(scope="module")
def reference(formulations):
    return formulations.reference_analysis(quick=True)


def test_reference_blade_is_table_1s(reference):
    """Table 1's reference: W = 3.41 lb and AI = 19.75 lb ft^2 (fitted exactly), f3-f6 inside their
    windows and within 2 % of 3.07, 6.76, 9.28, 12.63 /rev, T = 297.10 lb (trimmed), and the root
    centrifugal stress near the digest's 2.0e7 lb/ft^2 (1236 lb over A = (EI_xx + EI_zz)/(E k^2) =
    6.14e-5 ft^2 of titanium at k_r = 0.27 ft), under the 2.5e7 allowable."""
    values = reference["values"]
    assert values["weight_lb"] == pytest.approx(3.41, rel=1e-6)
    assert values["autorotational_inertia_lb_ft2"] == pytest.approx(19.75, rel=1e-6)
    for name, (lower, printed, upper) in TABLE_1_FREQUENCIES.items():
        frequency = values["frequencies_per_rev"][name]
        assert lower - 1e-6 <= frequency <= upper + 1e-6, name
        assert frequency == pytest.approx(printed, rel=0.02), name
    assert values["thrust_lb"] == pytest.approx(297.10, rel=1e-6)
    assert values["segment_stress_lb_per_ft2"][0] == pytest.approx(2.0e7, rel=0.06)
    assert max(values["segment_stress_lb_per_ft2"]) < 2.5e7


def test_the_constraint_set_is_table_1s_21(analysis, reference):
    """NCON = 4 loads + 4 windows x 2 sides + thrust + weight + inertia + 6 stresses = 21 (digest 2.A); the
    load bounds keep Table 1's ratio to the reference (f_r 2.81/2.71, the others 1), so the reference is
    feasible with f_r's margin 1 - 2.71/2.81 and m_x, m_c, m_z active."""
    constraints = analysis.constraints(reference["loads"])
    assert sum(c.size * len(c.sides()) for c in constraints) == 21
    bounds = {c.name: c.upper for c in constraints if c.name in analysis.LOAD_CONSTRAINTS}
    assert bounds["f_r"] / reference["loads"]["f_r"] == pytest.approx(2.81 / 2.71, rel=1e-12)
    for name in ("m_x", "m_c", "m_z"):
        assert bounds[name] == pytest.approx(reference["loads"][name], rel=1e-12)


def test_min_sum_beta_targets_follow_from_the_reports_optimum(formulations):
    """F~ = F_ref (1 + change)/(1 + beta): (1 - 0.072)/1.0074 = 0.921 and (1 - 0.138)/1.0377 = 0.831 of the
    reference (digest 1.2)."""
    targets = formulations.min_sum_beta_targets({"f_z": 1.0, "f_x": 1.0})
    assert targets["f_z"] == pytest.approx(0.921, abs=5e-4)
    assert targets["f_x"] == pytest.approx(0.831, abs=5e-4)


def test_the_reports_optima_lie_inside_the_design_bounds(analysis, reference):
    """Table 2's three optima (root chord, inverse taper, stiffnesses, k_r) are inside the side bounds."""
    from studies.chattopadhyay_study_a.paper import METHODS, TABLE_2

    bounds = analysis.design_bounds(analysis.reference_design(), reference["calibration"]["nonstructural_mass"])
    for method in METHODS:
        design = {name: entry[method] for name, entry in TABLE_2.items()}
        si = {"chord_root": design["c_r"] * analysis.FT, "chord_taper_ratio": design["inverse_taper"],
              "EI_lag_root": design["EI_xxr"] * analysis.LB_FT2, "EI_flap_root": design["EI_zzr"] * analysis.LB_FT2,
              "GJ_root": design["GJ_r"] * analysis.LB_FT2, "gyration_radius_root": design["k_r"] * analysis.FT}
        for name, value in si.items():
            lower, upper, _ = bounds[name]
            assert lower <= value <= upper * (1 + 1e-12), (method, name)


def test_total_derivatives_of_the_objectives_and_constraints(analysis, reference):
    """The graph's totals (what the optimizer uses in place of the report's finite differences) against
    central differences, for the objectives and a frequency, mass and load constraint."""
    problem = analysis.build_problem(True, reference["calibration"]["nonstructural_mass"])
    model = problem.model
    for name in ("chord_taper_ratio", "GJ_root", "nonstructural_mass"):
        model.add_design_var(name)
    model.add_objective("f_z")
    for name in ("f_x", "m_z", "window_frequencies", "blade_inertia_about_root"):
        model.add_constraint(name, upper=1e9)
    problem.setup()
    analysis.set_flight_condition(problem)
    analysis.set_design(problem, {**analysis.reference_design(),
                                  "nonstructural_mass": reference["calibration"]["nonstructural_mass"]})
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=5e-3)


def test_an_unknown_formulation_is_refused(formulations, reference, tmp_path):
    with pytest.raises(ValueError, match="method: unknown formulation 'pareto'"):
        formulations.run_method("pareto", True, tmp_path, reference)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("chattopadhyay_a")
    assert mdo_rotor(["study", "run", "chattopadhyay_a", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_quick_study_writes_its_outputs(study):
    out, results = study
    assert results["status"] == "complete"
    for name in ("report.md", "n2.html", "objective_histories.png", "design_histories.png", "spanwise_properties.png",
                 "pareto_front.png",
                 "global_criterion_cases.sql", "min_sum_beta_cases.sql", "ks_cases.sql", "pareto_front_cases.sql"):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in ("## Summary", "## The reference blade", "## Constraints at the optima (Table 1)",
                    "## Design variables at the optima (Table 2)", "## Beyond the report: the Pareto front"):
        assert section in report
    for key in ("weight_lb", "autorotational_inertia_lb_ft2", "thrust_lb", "frequencies_per_rev"):
        assert key in results["reference"]["values"]


@pytest.mark.parametrize("method", ["global_criterion", "min_sum_beta", "ks"])
def test_every_formulation_reduces_both_objectives_at_a_feasible_optimum(study, method):
    """The report's trend (ch. III, Results; Fig. 5): all three formulations reduce the 4/rev vertical and
    the 3/rev in-plane root shears, at designs that satisfy every constraint (here within the driver's
    0.1 % feasibility tolerance); each cycle is recorded."""
    result = study[1]["methods"][method]
    assert result["objective_change_percent"]["f_z"] < 0.0
    assert result["objective_change_percent"]["f_x"] < 0.0
    assert result["max_constraint_violation"] <= 1e-3
    assert result["cycles"] >= 2 and len(result["history"]) == result["cycles"]
    assert result["analyses"] >= result["cycles"]
    assert np.isfinite([row["normalized_margin"][0] for row in result["constraints"]]).all()


def test_pareto_front_points_hold_their_level(study):
    """Epsilon constraint: each front point keeps f_x at most its level (the level constraint, to the
    driver's 0.1 % tolerance) and reduces f_z from the reference, inside the 21 constraints."""
    for point in study[1]["pareto_front"]["points"]:
        assert point["objective_change_percent"]["f_x"] <= 100 * (point["level"] - 1) + 0.1
        assert point["objective_change_percent"]["f_z"] < 0.0
        assert point["max_constraint_violation"] <= 1e-3
