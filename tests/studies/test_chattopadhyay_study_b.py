"""Seed 001's study B (studies/chattopadhyay_study_b): the reference blade against the report's
Table 3 and its printed geometry, the constraint set, the analysis' total derivatives, and the
quick study end to end with the report's trend.

Published values: A. Chattopadhyay and T. R. McCarthy, Optimum Design of High-Speed Prop-Rotors
(final report), ch. IV, Eqs. 19-25, Tables 3-4 (seed 001); derived numbers from the seed 001
digest, sections 2.B, 3.2 and 7."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_check_totals

pytestmark = pytest.mark.filterwarnings("ignore")


@pytest.fixture(scope="module")
def analysis(study_module):
    return study_module("chattopadhyay_study_b", "analysis")


@pytest.fixture(scope="module")
def reference(analysis):
    problem = analysis.build_problem(True)
    analysis.add_design_variables(problem.model, analysis.design_bounds(analysis.reference_design()))
    problem.setup()
    analysis.set_flight_condition(problem)
    analysis.set_design(problem, analysis.reference_design())
    problem.run_model()
    return problem


def test_reference_blade_is_table_3s(analysis, reference):
    """Table 3's reference: W = 3.18 lb, AI = 18.4 lb ft^2, x_e = 0.0137 in every segment (the section file's
    calibration), T = 282 lb (trimmed, Eq. 25's constant C_T)."""
    values = analysis.report_values(reference)
    assert values["weight_lb"] == pytest.approx(3.18, rel=1e-3)
    assert values["autorotational_inertia_lb_ft2"] == pytest.approx(18.4, rel=3e-3)
    assert values["x_e"] == pytest.approx(np.full(10, 0.0137), rel=3e-3)
    assert values["thrust_lb"] == pytest.approx(282.0, rel=1e-6)


def test_reference_planform_is_eqs_20_and_21_as_printed(analysis, reference):
    """Eq. 21 with theta_r = 30 deg, tau = -0.333, delta = 1: theta = 30 (1 - 1.333 r/R) deg, +30 deg at the
    axis to -10 deg at the tip (digest 7.5), at every aerodynamic station; Eq. 20 with alpha = p = 0.01,
    c/c_r = (1 - (r/R)^100)^0.01, is 0.45 ft to 4 digits inboard of 0.95 R."""
    from mdo_rotor.api import load
    from mdo_rotor.components.dynamics.periodic_response import aero_stations

    x, _ = aero_stations(load(analysis.ROTOR), analysis.grid(True)["num_radial"])
    assert np.degrees(reference.get_val("twist")) == pytest.approx(30.0 * (1.0 - 1.333 * x), abs=1e-6)
    chord = reference.get_val("chord", units="ft")
    assert chord == pytest.approx(0.45 * (1.0 - x**100) ** 0.01, rel=1e-9)
    assert chord[x < 0.95] == pytest.approx(0.45, rel=1e-4)


def test_the_constraint_set_is_table_3s_18(analysis, reference):
    """NCON = 4 loads + C_p + T + W + AI + 10 x_e = 18 (digest 2.B)."""
    loads = {name: float(reference.get_val(name)[0]) for name in analysis.LOADS}
    constraints = analysis.constraints(loads, float(reference.get_val("CP")[0]))
    assert sum(c.size * len(c.sides()) for c in constraints) == 18


def test_total_derivatives_of_the_objectives_and_constraints(analysis, reference):
    """The graph's totals against central differences for the objectives, x_e and C_p with respect to a
    chord, a twist, a wall and a mass design variable."""
    problem = analysis.build_problem(True)
    model = problem.model
    for name in ("chord_taper_ratio", "twist_exponent", "member_thickness_root", "nonstructural_mass"):
        model.add_design_var(name, indices=[0] if name != "nonstructural_mass" else [0, 11], flat_indices=True)
    model.add_objective("f_z")
    for name in ("m_z", "x_e", "CP"):
        model.add_constraint(name, upper=1e9)
    problem.setup()
    analysis.set_flight_condition(problem)
    analysis.set_design(problem, analysis.reference_design())
    problem.run_model()
    data = problem.check_totals(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    assert_check_totals(data, atol=1e-6, rtol=5e-3)


def test_min_sum_beta_targets_follow_from_table_3(study_module):
    """F~ = F_ref (1 + change)/(1 + beta) with Table 3's optimum: 0.171/0.201/1.058 = 0.804 and
    1.37/1.43/1.056 = 0.907 of the reference (digest 1.2: 0.1616 lb and 1.297 lb-ft of the report's)."""
    formulations = study_module("chattopadhyay_study_b", "formulations")
    targets = formulations.min_sum_beta_targets({"f_z": 0.201, "m_z": 1.43})
    assert targets["f_z"] == pytest.approx(0.1616, abs=5e-4)
    assert targets["m_z"] == pytest.approx(1.297, abs=5e-4)


def test_an_unknown_formulation_is_refused(study_module, tmp_path):
    formulations = study_module("chattopadhyay_study_b", "formulations")
    with pytest.raises(ValueError, match="method: unknown formulation 'global_criterion'"):
        formulations.run_method("global_criterion", True, tmp_path, {})


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    import json

    from mdo_rotor.cli import main as mdo_rotor

    out = tmp_path_factory.mktemp("chattopadhyay_b")
    assert mdo_rotor(["study", "run", "chattopadhyay_b", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_quick_study_writes_its_outputs(study):
    out, results = study
    assert results["status"] == "complete"
    for name in ("report.md", "n2.html", "objective_histories.png", "design_histories.png", "planform_and_masses.png",
                 "stiffness_and_offsets.png",
                 "min_sum_beta_cases.sql", "ks_cases.sql"):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in ("## Summary", "## Objectives and constraints (Table 3)", "## Design variables (Table 4)"):
        assert section in report


@pytest.mark.parametrize("method", ["min_sum_beta", "ks"])
def test_both_formulations_reduce_both_objectives_at_a_feasible_optimum(study, method):
    """The report's trend (ch. IV, Table 3, Fig. 13): both formulations reduce the 4/rev vertical shear and
    the 4/rev lag moment, every constraint met (within the driver's 0.1 % tolerance), x_e >= 0 throughout."""
    result = study[1]["methods"][method]
    assert result["objective_change_percent"]["f_z"] < 0.0 and result["objective_change_percent"]["m_z"] < 0.0
    assert result["max_constraint_violation"] <= 1e-3
    assert len(result["history"]) == result["cycles"] >= 2
