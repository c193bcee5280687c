"""Seed 001's study C (studies/chattopadhyay_study_c): the calibrated reference proprotor against
Table 5, the design problem's size, the formulation's targets, the two-point model's total
derivatives, and the quick study end to end with the report's trends.

Published values: A. Chattopadhyay and T. R. McCarthy, Optimum Design of High-Speed Prop-Rotors
(final report), ch. V, Eqs. 26-33, Tables 5-6 (seed 001); derived numbers from the seed 001
digest, sections 2.C, 3.3 and 7."""

import numpy as np
import pytest

pytestmark = pytest.mark.filterwarnings("ignore")


@pytest.fixture(scope="module")
def calibration(study_module):
    return study_module("chattopadhyay_study_c", "calibration")


@pytest.fixture(scope="module")
def reference_figures(calibration):
    return calibration.reference_figures()                # the full model, as calibrated


def test_reference_proprotor_reproduces_table_5(reference_figures):
    """Table 5's reference: W = 194 lb, f_1 = 0.812/rev, FOM = 0.662 and eta = 0.647 (the four
    figures the calibration solves for, on the full model), and the hover C_T/sigma = 0.110 that
    the FOM identity FOM = (C_T/sigma)^1.5 sqrt(sigma)/(sqrt(2) 0.0131) implies (digest 7.1), which
    is not calibrated."""
    figures = reference_figures
    assert figures["weight_lb"] == pytest.approx(194.0, abs=0.05)
    assert figures["first_frequency_per_rev"] == pytest.approx(0.812, abs=2e-4)
    assert figures["figure_of_merit"] == pytest.approx(0.662, abs=2e-4)
    assert figures["propulsive_efficiency"] == pytest.approx(0.647, abs=2e-4)
    assert figures["hover_CT_sigma"] == pytest.approx(0.110, abs=1e-3)
    identity = figures["hover_CT_sigma"] ** 1.5 * np.sqrt(0.11311) / (np.sqrt(2.0) * 0.0131)
    assert figures["figure_of_merit"] == pytest.approx(identity, rel=1e-3)


def test_reference_is_soft_inplane_and_its_cruise_basis_holds_a_torsion_mode(study_module, reference_figures):
    """The reference's lowest hover mode is its lag mode (a soft-inplane blade, the report's
    reason for f_1 >= 1/rev), below the first flap; the six lowest cruise modes hold the report's
    three bending modes and its torsion mode (the sixth); our reference is stable in cruise (README:
    the report's is not)."""
    types, frequencies = reference_figures["hover_mode_types"], reference_figures["hover_frequencies_per_rev"]
    assert types[:2] == ["lag", "flap"] and frequencies == sorted(frequencies)
    cruise = reference_figures["cruise_mode_types"]
    assert len(cruise) == 6 and cruise[-1] == "torsion" and cruise.count("flap") == 2
    assert max(reference_figures["cruise_real_parts"]) < -0.001


def test_the_problem_has_22_design_variables_and_the_report_s_constraints(study_module):
    """22 design variables for K-S (4 chord, 4 twist, 2 sweep, 2 walls, 10 leading-edge weights;
    digest 2.C), the sweep bounded by tan 15 deg = 0.268; Table 5's constraints (the four lowest
    hover frequencies for f_1, six roots, W) and the tip chord."""
    analysis = study_module("chattopadhyay_study_c", "analysis")
    formulations = study_module("chattopadhyay_study_c", "formulations")
    problem = analysis.build_problem(True)
    formulations.add_design_variables(problem.model, formulations.design_bounds(analysis.reference_design()))
    problem.setup()
    sizes = {name: meta["size"] for name, meta in problem.model.get_design_vars().items()}
    assert sum(sizes.values()) == 22 and sizes["design.nonstructural_mass"] == 10
    assert formulations.SWEEP_BOUND == pytest.approx(0.2679, abs=1e-4)
    assert sum(c.size * len(c.sides()) for c in formulations.constraints()) == 12


def test_min_sum_beta_targets_follow_from_table_5(study_module):
    """Both objectives maximized: the optimum falls short of its target by beta, so F~ = F_ref
    (1 + change)/(1 - beta) = 0.853/0.994 = 0.858 and 0.787/0.990 = 0.795 on the report's own
    reference."""
    formulations = study_module("chattopadhyay_study_c", "formulations")
    targets = formulations.min_sum_beta_targets({"responses.figure_of_merit": 0.662,
                                                 "responses.propulsive_efficiency": 0.647})
    assert targets["responses.figure_of_merit"] == pytest.approx(0.853 / 0.994)
    assert targets["responses.propulsive_efficiency"] == pytest.approx(0.787 / 0.990)


def test_total_derivatives_by_whole_model_differences_match_central_differences(study_module):
    """The study's totals (forward differences of the whole two-point model, as its driver takes
    them) against central differences, for the two objectives, the hover frequencies, the cruise
    roots and W with respect to a chord, a sweep, a wall and a leading-edge weight variable: within
    3 %, or 1e-3 of the largest entry of the same block (a small entry's forward-difference error)."""
    analysis = study_module("chattopadhyay_study_c", "analysis")

    def totals(**approximation):
        problem = analysis.build_problem(True)
        model = problem.model
        for name, index in (("chord_coefficients", 0), ("sweep_coefficients", 1), ("wall_thickness_root", 0),
                            ("nonstructural_mass", 8)):
            model.add_design_var(f"design.{name}", indices=[index], flat_indices=True)
        model.add_objective("responses.figure_of_merit")
        for name in ("responses.propulsive_efficiency", "responses.hover_frequencies",
                     "responses.cruise_real_parts", "responses.weight"):
            model.add_constraint(name, upper=1e9)
        model.approx_totals(method="fd", step_calc="rel_avg", **approximation)
        problem.setup()
        analysis.set_flight_conditions(problem)
        analysis.set_design(problem, analysis.reference_design())
        problem.run_model()
        return problem.compute_totals()

    forward, central = totals(step=1e-6), totals(step=1e-5, form="central")
    for key, value in forward.items():
        assert value == pytest.approx(central[key], rel=3e-2, abs=1e-3 * max(1.0, np.abs(central[key]).max())), key


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    import json

    from mdo_rotor.cli import main as mdo_rotor

    out = tmp_path_factory.mktemp("chattopadhyay_c")
    assert mdo_rotor(["study", "run", "chattopadhyay_c", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_quick_study_writes_its_outputs(study):
    out, results = study
    assert results["status"] == "complete"
    for name in ("report.md", "n2.html", "objective_histories.png", "planform_and_masses.png", "stiffness.png",
                 "lifting_line.png", "min_sum_beta_cases.sql", "ks_cases.sql"):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    for section in ("## Summary", "## Objectives and constraints (Table 5)", "## Design variables (Table 6)",
                    "## Where the FOM gain comes from"):
        assert section in report
    for entry in [results["reference"], *results["methods"].values()]:
        assert {"figure_of_merit", "propulsive_efficiency", "weight_lb", "first_frequency_per_rev",
                "cruise_real_parts", "solidity", "design"} <= set(entry)
    for method in results["methods"].values():
        assert {"max_constraint_violation", "cycles"} <= set(method)


@pytest.mark.parametrize("method", ["min_sum_beta", "ks"])
def test_both_formulations_raise_both_objectives_at_a_feasible_optimum(study, method):
    """The report's trends (ch. V, Table 5, Fig. 22): both formulations raise the figure of merit
    and the propulsive efficiency at a feasible optimum, f_1 >= 1/rev (from the reference's
    0.81), every cruise root <= -0.001 1/s, W <= 194 lb (each within the driver's 0.1 %), and the
    solidity up."""
    results = study[1]
    result, reference = results["methods"][method], results["reference"]
    assert result["figure_of_merit"] > reference["figure_of_merit"]
    assert result["propulsive_efficiency"] > reference["propulsive_efficiency"]
    assert result["first_frequency_per_rev"] >= 1.0 - 1e-3
    assert max(result["cruise_real_parts"]) <= -0.001 + 1e-3
    assert result["weight_lb"] <= 194.0 * (1 + 1e-3)
    assert result["solidity"] > reference["solidity"]
    assert result["max_constraint_violation"] <= 1e-3
    assert len(result["history"]) == result["cycles"] >= 2
