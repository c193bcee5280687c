"""Upper level of Murugan & Ganguli (2005) (studies.murugan_ganguli_2005.upper_level): the
coded design spaces against the paper's printed transformations and optima, the load indices
(Eqs. 7-9) against hand computations, the analysis against Table 3 and the baseline damping, the
paper's trends at its own optima, the response-surface optimizers on the paper's printed
surfaces (Eqs. 15-21), and a design of experiments with a failed case.

Published values: Murugan & Ganguli, J. Aircraft 42(4), 2005, Tables 1-5 and Eqs. 15-21 (digest
002 sections 1.5, 1.6, 2.2, 4 and 5). Default tests use the quick discretisation; the
full-discretisation reproduction is marked slow.
"""

import json
import warnings
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.components.structures.uniform_blade_comp import UniformBladeComp
from mdo_rotor.components.surrogates.recorded_cases import SkippedCaseWarning
from mdo_rotor.optimization.doe import central_composite_design
from studies.murugan_ganguli_2005 import paper
from studies.murugan_ganguli_2005 import upper_level as ul

TABLE_1 = (0.0108, 0.0268, 0.00615, 1.0)
# Table 3 (type, per rev, mode number), from the study's data file
TABLE_3 = {design: [(m["type"], m["per_rev"], m["mode"]) for m in modes]
           for design, modes in paper.PUBLISHED["frequencies"].items()}


def printed_surfaces(space):
    """The paper's surfaces (Eqs. 15-21, from the study's data file) in the layout of fit_surfaces."""
    names = {"J_s": "lag_damping_percent"}
    return {"space": space, "coded_variables": ["x1", "x2", "x3", "x4"],
            "surfaces": {names.get(name, name): {"coefficients": entry["coefficients"]}
                         for name, entry in paper.PUBLISHED["surfaces"][space].items()}}


def coded_to_physical(space, coded):
    """``{variable: value}`` of coded ``x`` in the study's space (paper.design_space)."""
    space = paper.design_space(space)
    return space.as_dict(space.to_physical(coded))


def physical_to_coded(space, design):
    return paper.design_space(space).to_coded(design).tolist()


# -- design spaces ----------------------------------------------------------------------------

def test_coded_transformations_are_the_papers():
    """Text after Eq. 17: EI_y = 0.0027 x1 + 0.0108, EI_z = 0.0067 x2 + 0.0268,
    GJ = 0.0015 x3 + 0.00615 (0.0015375 exactly, printed to 4 decimals), m = 0.05 x4 + 1; the
    stability space +-25 % of every variable, mass 0.25 x4 + 1 (digest 1.5)."""
    for space, mass_scale in (("vibration", 0.05), ("stability", 0.25)):
        lower = coded_to_physical(space, [-1, -1, -1, -1])
        upper = coded_to_physical(space, [1, 1, 1, 1])
        scales = [0.5 * (upper[name] - lower[name]) for name in ul.DESIGN_VARIABLES]
        assert scales[:2] == pytest.approx([0.0027, 0.0067], abs=1e-15)
        assert round(scales[2], 4) == 0.0015 and scales[2] == pytest.approx(0.25 * 0.00615, rel=1e-12)
        assert scales[3] == pytest.approx(mass_scale, rel=1e-12)
        assert list(coded_to_physical(space, [0, 0, 0, 0]).values()) == pytest.approx(TABLE_1, rel=1e-15)
    assert ul.design_space("vibration").bound == 2.0 and ul.design_space("stability").bound == 1.0
    x = [0.3, -1.7, 1.2, -0.4]
    assert physical_to_coded("vibration", coded_to_physical("vibration", x)) == pytest.approx(x, rel=1e-12)


def test_table_2_and_5_designs_from_their_coded_vertices():
    """Table 2 (0.0062, 0.0134, 0.0033, 1.0999) is the coded (-1.70, -2.00, -1.85, 2.00) of the
    vibration space (digest 1.5); the unconstrained stability optimum (0.0081, 0.0335, 0.0046,
    0.75) is the vertex (-1, 1, -1, -1); Table 5's rows have EI_y and EI_z on the bounds -1, +1."""
    table_2 = coded_to_physical("vibration", [-1.70, -2.00, -1.85, 1.998])
    assert [round(v, 4) for v in table_2.values()] == [0.0062, 0.0134, 0.0033, 1.0999]
    vertex = coded_to_physical("stability", [-1, 1, -1, -1])
    assert [round(v, 4) for v in vertex.values()] == [0.0081, 0.0335, 0.0046, 0.75]
    for label in ("stability_c05", "stability_c10", "stability_c15", "stability_c20", "stability_c25"):
        coded = physical_to_coded("stability", paper.printed_design(label))
        assert coded[:2] == pytest.approx([-1.0, 1.0], abs=0.02)       # 4-digit rounding of EI_y, EI_z
        assert -1.0 < coded[2] < -0.5 and 0.5 < coded[3] < 0.75


def test_bad_designs_and_spaces_are_refused():
    with pytest.raises(ValueError, match="unknown design space 'hover'"):
        coded_to_physical("hover", [0, 0, 0, 0])
    with pytest.raises(ValueError, match="must have 4 values"):
        coded_to_physical("vibration", [0, 0, 0])
    with pytest.raises(ValueError, match="must be finite"):
        physical_to_coded("vibration", [0.01, np.nan, 0.006, 1.0])
    with pytest.raises(ValueError, match="GJ_nd are not"):
        physical_to_coded("vibration", [0.01, 0.02, -0.006, 1.0])
    with pytest.raises(ValueError, match="missing \\['mass_nd'\\]"):
        physical_to_coded("vibration", {"EI_flap_nd": 0.01, "EI_lag_nd": 0.02, "GJ_nd": 0.006})
    with pytest.raises(ValueError, match="'stability' design space"):
        ul.optimize_vibration(printed_surfaces("stability"), verify_optimum=False)
    with pytest.raises(ValueError, match="fractional growth"):
        ul.optimize_stability(printed_surfaces("stability"), c=-0.05, verify_optimum=False)
    with pytest.raises(ValueError, match="perturbation must be a fraction"):
        ul.robustness(TABLE_1, quick=True, perturbation=3.0)


# -- load indices, Eqs. 7-9 -------------------------------------------------------------------

def test_load_reference_of_table_1():
    """m0 Omega^2 R^2 = m0 V_tip^2 and m0 Omega^2 R^3 of Table 1 (6.46 kg/m, 198.12 m/s, 4.94 m):
    253,565 N and 1.25261e6 N m (digest 1.2 rounds them to 253,520 N and 1.2524e6 N m)."""
    force, moment = ul.REFERENCE_SCALES["force"], ul.REFERENCE_SCALES["moment"]
    assert force == pytest.approx(6.46 * 198.12**2, rel=1e-12)
    assert moment == pytest.approx(6.46 * 198.12**2 * 4.94, rel=1e-12)
    assert force == pytest.approx(253520.0, rel=5e-4) and moment == pytest.approx(1.2524e6, rel=5e-4)


# -- the analysis at the baseline and at the paper's optima ----------------------------------

@pytest.fixture(scope="module")
def baseline():
    return ul.verify(TABLE_1, quick=True)


@pytest.fixture(scope="module")
def paper_optima():
    return {label: ul.verify(paper.printed_design(label) if label != "stability_unconstrained"
                             else list(coded_to_physical("stability", [-1, 1, -1, -1]).values()), quick=True)
            for label in paper.OPTIMA}


def test_analysis_indices_use_the_nrev_amplitudes():
    """The convention of the module docstring: J_v and J_dn from the n/rev amplitudes
    ``hub_loads_nrev``/``root_loads_nrev`` (sqrt(cos^2 + sin^2) per component, RotorLoadsComp) by
    Eqs. 7-9, and the lag damping -alpha/omega of the first lag mode (Eq. 4)."""
    problem = ul.analysis_problem(quick=True)
    problem.run_model()
    force, moment = 6.46 * 198.12**2, 6.46 * 198.12**2 * 4.94
    for output, frame, n in (("J_v", "hub", 4), ("J_d1", "root", 1), ("J_d2", "root", 2)):
        amplitudes = problem.get_val(f"{frame}_loads_nrev")[n]
        expected = np.linalg.norm(amplitudes[:3]) / force + np.linalg.norm(amplitudes[3:]) / moment
        assert problem.get_val(output)[0] == pytest.approx(expected, rel=1e-12)
    components = ul.hub_load_components(problem)
    assert np.hypot.reduce([components[k] for k in ("Fx", "Fy", "Fz")]) + np.hypot.reduce(
        [components[k] for k in ("Mx", "My", "Mz")]) == pytest.approx(problem.get_val("J_v")[0], rel=1e-12)
    lag = problem.model.rotor.mode_types.index("lag")
    expected = -100 * problem.get_val("real_part_per_rev")[lag] / problem.get_val("frequency_per_rev")[lag]
    assert problem.get_val("lag_damping_percent")[0] == pytest.approx(expected, rel=1e-12)


def test_a_failed_analysis_is_reported_not_raised(monkeypatch):
    def failing(self, inputs, outputs):
        raise om.AnalysisError("forced failure of the blade properties")

    monkeypatch.setattr(UniformBladeComp, "compute", failing)
    result = ul.verify(TABLE_1, quick=True)
    assert not result["success"] and "forced failure" in result["message"]
    assert result["responses"] is None and result["change_percent"] is None


def frequency_check(modes, published, tolerance):
    """Each published (type, per rev, mode number) against the modes of the same type: the nearest
    in frequency, its rank among all modes the mode number."""
    for kind, value, number in published:
        mode = min((m for m in modes if m["type"] == kind), key=lambda m: abs(m["frequency_per_rev"] - value))
        assert mode["frequency_per_rev"] == pytest.approx(value, rel=tolerance), (kind, value)
        assert mode["mode_number"] == number, (kind, value)


def test_baseline_frequencies_are_table_3(baseline):
    """Table 3 reference: lag 0.744 (1), flap 1.146 (2), flap 3.512 (3), torsion 4.551 (5), within
    1 % (the blade clamped at 0.02R, k_m/R = 0.0283: digest 2.2)."""
    assert baseline["success"]
    frequency_check(baseline["modes"], TABLE_3["baseline"], 0.01)


def test_baseline_first_lag_damping_near_the_papers(baseline):
    """The baseline is stable with the first lag mode the least damped of the first-harmonic
    modes; its -alpha/omega is the lag-damping surface's intercept, 0.61 % (Eq. 18). Tolerance
    0.05 percentage points (the quick and full discretisations give 0.62 and 0.64 %)."""
    assert baseline["responses"]["lag_damping_percent"] == pytest.approx(0.61, abs=0.05)
    assert all(mode["real_part_per_rev"] < 0.0 for mode in baseline["modes"])
    first = {kind: next(m for m in baseline["modes"] if m["type"] == kind) for kind in ("flap", "lag", "torsion")}
    assert first["lag"]["damping_percent"] < min(first["flap"]["damping_percent"], first["torsion"]["damping_percent"])


def test_vibration_optimum_frequencies_are_table_3(paper_optima):
    """Table 3 at the optimum: lag 0.579 (1), flap 1.105 (2), flap 3.097 (3), torsion 3.223 (4),
    within 1.5 % (the torsion with the polar inertia scaled with the mass is 1.1 % high: digest
    2.2)."""
    frequency_check(paper_optima["vibration"]["modes"], TABLE_3["vibration_optimum"], 0.015)


@pytest.mark.xfail(strict=True, reason="not reproduced: this analysis gives J_v about 7 times the baseline at the "
                                       "Table 2 design, where its 4/rev hub loads grow steeply as the torsion "
                                       "frequency falls to 4/rev and below")
def test_table_2_design_reduces_vibration_about_15_percent(paper_optima):
    """Text: 'A reduction of about 15 % in the objective function J_v' (-10 to -20 % accepted)."""
    assert -20.0 < paper_optima["vibration"]["change_percent"]["J_v"] < -10.0


def test_unconstrained_stability_vertex_raises_vibration_and_root_loads(paper_optima):
    """Text: at (0.0081, 0.0335, 0.0046, 0.75) J_v +59 % (accepted +30 to +90 %) and the
    blade-root dynamic stresses +275 % (accepted: J_d1 more than doubles)."""
    change = paper_optima["stability_unconstrained"]["change_percent"]
    assert 30.0 < change["J_v"] < 90.0
    assert change["J_d1"] > 100.0


@pytest.mark.xfail(strict=True, reason="not reproduced: this analysis gives 2-5 % less first-lag damping at the "
                                       "unconstrained vertex (the lighter blade loses damping here)")
def test_unconstrained_stability_vertex_raises_lag_damping(paper_optima):
    """Text: lag damping +125 % at the unconstrained optimum (accepted: any increase)."""
    assert paper_optima["stability_unconstrained"]["change_percent"]["lag_damping_percent"] > 0.0


def test_table_5_designs_trade_root_loads_for_damping(paper_optima):
    """Table 5 (c = 5-25 %): the damping rises with c (6.56 to 19.67 %), J_d1 rises (12 to 19 %),
    J_d2 falls (-7.6 to -6.9 %). Signs and the ordering in c are checked; the magnitudes here
    are smaller (damping +2 to +3 %, J_d1 +6 to +7 %, J_d2 -6 to -5 %) and J_v, which the paper
    lowers by 12-16 % at every c, changes sign along the rows (+2 % at c = 5 %)."""
    rows = [paper_optima[f"stability_c{c:02d}"]["change_percent"] for c in (5, 10, 15, 20, 25)]
    damping = [row["lag_damping_percent"] for row in rows]
    assert all(d > 0.0 for d in damping) and np.all(np.diff(damping) > 0.0)
    assert all(row["J_d1"] > 0.0 for row in rows) and all(row["J_d2"] < 0.0 for row in rows)


def test_robustness_perturbs_each_variable_by_3_percent():
    """Table 4's perturbed values about the Table 2 optimum: 0.0064/0.0060, 0.0138/0.0130,
    0.0034/0.0032, 1.132/1.066 (its mass values are 3 % of 1.0990; Table 2 prints 1.0999)."""
    result = ul.robustness(paper.printed_design("vibration"), quick=True)
    printed = {"EI_flap_nd": (0.0064, 0.0060), "EI_lag_nd": (0.0138, 0.0130), "GJ_nd": (0.0034, 0.0032),
               "mass_nd": (1.132, 1.066)}
    for row in result["rows"]:
        plus, minus = printed[row["variable"]]
        tolerance = 0.0011 if row["variable"] == "mass_nd" else 0.00005
        assert row["plus"]["value"] == pytest.approx(plus, abs=tolerance)
        assert row["minus"]["value"] == pytest.approx(minus, abs=tolerance)
        assert row["plus"]["J_v_change_percent"] is not None and row["minus"]["J_v_change_percent"] is not None
    json.dumps(result, allow_nan=False)


# -- optimizers on the paper's printed surfaces ----------------------------------------------

def test_stability_optima_of_the_printed_surfaces_are_table_5():
    """SLSQP on Eqs. 18-21 (x in [-1, 1]^4): the unconstrained optimum (0.0081, 0.0335, 0.0046,
    0.75) and Table 5's designs for c = 10-25 % to GJ +-0.00005 and m +-0.0002 (digest 5.2, 8)."""
    surfaces = printed_surfaces("stability")
    free = ul.optimize_stability(surfaces, None, verify_optimum=False)
    assert free["coded"] == pytest.approx([-1, 1, -1, -1], abs=1e-6)
    assert free["rs_prediction"]["lag_damping_percent"] == pytest.approx(1.2401, abs=5e-5)   # digest 8.1
    for c in (10, 15, 20, 25):
        result = ul.optimize_stability(surfaces, c / 100, verify_optimum=False)
        published = paper.printed_design(f"stability_c{c}")
        design = list(result["design"].values())
        assert result["feasible"]
        assert [round(v, 4) for v in design[:2]] == [0.0081, 0.0335]
        assert design[2] == pytest.approx(published[2], abs=5e-5) and design[3] == pytest.approx(published[3], abs=2e-4)


def test_vibration_optimum_of_the_printed_surfaces_is_negative():
    """Eq. 15 is indefinite: with Eqs. 16-17 as constraints in x in [-2, 2]^4, SLSQP drives J_v to
    -1.23 at (-2, -2, -2, 2) (digest 5.1), so the printed surfaces cannot give Table 2."""
    result = ul.optimize_vibration(printed_surfaces("vibration"), objective="J_v", verify_optimum=False)
    assert result["feasible"]
    assert result["coded"] == pytest.approx([-2, -2, -2, 2], abs=1e-6)
    assert result["rs_prediction"]["J_v"] == pytest.approx(-1.23, abs=0.01)
    assert all(result["rs_prediction"][n] <= result["constraint_limits"][n] * (1 + 1e-6) for n in ("J_d1", "J_d2"))


# -- design of experiments with a failed case -------------------------------------------------

FAILING_GJ = 0.6 * 0.00615       # only the axial run x3 = -2 (GJ -50 %) lies below it


@pytest.fixture(scope="module")
def doe_with_failure(tmp_path_factory):
    """The quick vibration design with the analysis forced to fail at the x3 = -2 axial run."""
    original = UniformBladeComp.compute

    def failing(self, inputs, outputs):
        if inputs["GJ_nd"][0] < FAILING_GJ:
            raise om.AnalysisError(f"forced failure at GJ_nd = {inputs['GJ_nd'][0]:.6g}")
        original(self, inputs, outputs)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(UniformBladeComp, "compute", failing)
        doe = ul.run_doe("vibration", quick=True, recorder_path=tmp_path_factory.mktemp("doe") / "vibration.sql")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = ul.fit_surfaces(doe)
    return doe, fit, caught


def test_doe_records_the_failed_case_and_runs_the_others(doe_with_failure):
    doe, _, _ = doe_with_failure
    cases = doe["cases"]
    assert len(cases) == 25 and Path(doe["recorder_path"]).is_file()
    np.testing.assert_allclose([case["coded"] for case in cases], central_composite_design(4, alpha=2.0),
                               atol=1e-10)
    failed = [case for case in cases if not case["success"]]
    assert doe["num_failed"] == 1 and len(failed) == 1
    assert failed[0]["coded"] == pytest.approx([0, 0, -2, 0], abs=1e-10)
    assert "forced failure" in failed[0]["message"] and failed[0]["responses"] is None
    assert all(np.isfinite(list(case["responses"].values())).all() for case in cases if case["success"])
    json.dumps(doe, allow_nan=False)


def test_fit_skips_the_failed_case(doe_with_failure):
    """24 cases for the 15 terms; the centre run has unit leverage (the other runs lie on the
    sphere |x| = 2), so every intercept is the centre run's value (docs/theory/optimization_doe.md)."""
    doe, fit, caught = doe_with_failure
    assert any(issubclass(w.category, SkippedCaseWarning) for w in caught)
    failed = next(case["name"] for case in doe["cases"] if not case["success"])
    assert [case["name"] for case in fit["skipped_cases"]] == [failed]
    assert len(fit["used_cases"]) == 24 and len(fit["coefficient_names"]) == 15
    centre = doe["cases"][-1]
    for name in ul.RESPONSES:
        surface = fit["surfaces"][name]
        assert surface["coefficients"][0] == pytest.approx(centre["responses"][name], rel=1e-9)
        assert surface["unit_leverage_cases"] == [centre["name"]]
        assert 0.0 <= surface["r_squared"] <= 1.0 and surface["loo_rms_error"] > 0.0
    json.dumps(fit, allow_nan=False)


def test_vibration_optimization_on_the_fitted_surfaces(doe_with_failure):
    """Eqs. 10-11 on the fitted surfaces: within x in [-2, 2]^4, J_d1 and J_d2 not above their
    baseline values, J_v predicted below its baseline; the optimum verified by the analysis."""
    _, fit, _ = doe_with_failure
    result = ul.optimize_vibration(fit, quick=True, starts=4)
    assert result["feasible"] and all(-2.0 - 1e-9 <= x <= 2.0 + 1e-9 for x in result["coded"])
    for name in ("J_d1", "J_d2"):
        assert result["rs_prediction"][name] <= result["constraint_limits"][name] * (1 + 1e-6)
    assert result["rs_prediction"]["J_v"] < result["rs_baseline"]["J_v"]
    assert result["verified"]["success"] and set(result["verified"]["change_percent"]) == set(ul.RESPONSES)
    json.dumps(result, allow_nan=False)


# -- the full reproduction --------------------------------------------------------------------

@pytest.fixture(scope="module")
def upper_level(tmp_path_factory):
    return ul.run_upper_level(tmp_path_factory.mktemp("upper_level"), quick=False)


@pytest.mark.slow
def test_full_upper_level_runs_every_case(upper_level):
    """Both 25-run designs with the full discretisation: no failed case, and (as the paper found)
    no instability at any design point; every optimum feasible on its surfaces and verified."""
    json.dumps(upper_level, allow_nan=False)
    for space in ("vibration", "stability"):
        doe = upper_level[f"{space}_doe"]
        assert doe["num_failed"] == 0
        assert all(case["responses"]["lag_damping_percent"] > 0.0 for case in doe["cases"])
    optima = [upper_level["vibration_optimum"]] + upper_level["stability_optima"]
    assert [o["c"] for o in upper_level["stability_optima"]] == [None, 0.05, 0.10, 0.15, 0.20, 0.25]
    assert all(o["feasible"] and o["verified"]["success"] for o in optima)
    assert len(upper_level["robustness"]["rows"]) == 4
    frequency_check(upper_level["frequencies"]["baseline"], TABLE_3["baseline"], 0.01)


@pytest.mark.slow
def test_full_stability_optima_increase_lag_damping(upper_level):
    """Unconstrained +125 % and Table 5's +6.6 to +19.7 % (analysis-verified): every verified
    optimum of this study's own surfaces raises the first-lag damping."""
    for optimum in upper_level["stability_optima"]:
        assert optimum["verified"]["change_percent"]["lag_damping_percent"] > 0.0


@pytest.mark.slow
def test_full_vibration_optimum_reduces_vibration(upper_level):
    """Text: about 15 % lower J_v at the analysis-verified optimum (accepted: any reduction; the
    surface of ln J_v is optimized, that of J_v itself misses the steep rise of the 4/rev hub loads
    towards the torsion and flap resonances)."""
    assert upper_level["vibration_optimum"]["verified"]["change_percent"]["J_v"] < 0.0
