"""Designs of experiments over a coded design space (mdo_rotor.study.coded_doe): the recorded run,
its cases in coded and physical values, the quadratic surfaces fitted in the coded variables and
those surfaces rebuilt from a fit summary.

Expected values are closed-form. The analysis is a known quadratic of the physical design ``p``,

    y(p) = b0 + b.p + p'Bp        (B symmetric: B_ii the square terms, B_ij half the p_i p_j term)

and with the coding ``p = c + s x`` (centre ``c``, scale ``s``) it is the quadratic

    y = [b0 + b.c + c'Bc] + [s (b + 2Bc)].x + x'(S B S)x,       S = diag(s)

in the coded ``x``: intercept ``b0 + b.c + c'Bc`` (the value at the centre), linear ``s_i (b + 2Bc)_i``
(the physical gradient at the centre times the scale), interaction ``2 s_i s_j B_ij`` and square
``s_i^2 B_ii`` coefficients. A central composite design of k = 3 factors with one centre run has
2^k + 2k + 1 = 15 runs, more than the 10 terms of the quadratic, so least squares recovers them
exactly (R^2 = 1).
"""

import json
import warnings

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import (
    CentralCompositeGenerator,
    CodedDesignSpace,
    QuadraticResponseSurface,
    coded_surfaces,
    fit_coded_surfaces,
    optimize_on_fit,
    run_coded_doe,
)
from mdo_rotor.components.surrogates.recorded_cases import SkippedCaseWarning

VARIABLES = ("a", "b", "c")
CENTER = np.array([2.0, -1.0, 5.0])
SCALE = np.array([0.5, 2.0, 0.25])
SPACE = CodedDesignSpace(VARIABLES, center=tuple(CENTER), scale=tuple(SCALE), bound=2.0, name="test space")

# y = 3 + 2a - b + 0.5c + 0.25a^2 - 0.1b^2 + 0.3c^2 + 0.2ab - 0.4ac + 0.05bc
B0, LINEAR = 3.0, np.array([2.0, -1.0, 0.5])
SQUARES = np.array([0.25, -0.1, 0.3])
INTERACTIONS = {(0, 1): 0.2, (0, 2): -0.4, (1, 2): 0.05}
Y_EXPRESSION = "y = 3 + 2*a - b + 0.5*c + 0.25*a**2 - 0.1*b**2 + 0.3*c**2 + 0.2*a*b - 0.4*a*c + 0.05*b*c"
G_EXPRESSION = "g = 2*a - c"        # a second (linear) output: coded 2 s_1 x1 - s_3 x3 + (2 c_1 - c_3)
FAILURE_LIMIT = 2.9                 # a > 2.9 fails: only the axial point x1 = +2 (a = 3) is there


def physical_matrix():
    """B of y = b0 + b.p + p'Bp: the squares on the diagonal, half of each interaction off it."""
    matrix = np.diag(SQUARES)
    for (i, j), value in INTERACTIONS.items():
        matrix[i, j] = matrix[j, i] = 0.5 * value
    return matrix


def analytic_y(p):
    p = np.asarray(p, dtype=float)
    return B0 + LINEAR @ p + p @ physical_matrix() @ p


def analytic_g(p):
    return 2.0 * p[0] - p[2]


def coded_coefficients():
    """Coded coefficients of y in the seed's order (b0, b1..b3, b12, b13, b23, b11, b22, b33), by the
    closed form of the module docstring."""
    matrix = physical_matrix()
    intercept = B0 + LINEAR @ CENTER + CENTER @ matrix @ CENTER
    linear = SCALE * (LINEAR + 2.0 * matrix @ CENTER)
    interactions = [2.0 * SCALE[i] * SCALE[j] * matrix[i, j] for i, j in ((0, 1), (0, 2), (1, 2))]
    squares = SCALE**2 * np.diag(matrix)
    return np.array([intercept, *linear, *interactions, *squares])


# g = 2a - c = (2 c_1 - c_3) + 2 s_1 x1 - s_3 x3: b0 = -1, b1 = 1, b3 = -0.25, the rest 0
G_CODED = np.array([2 * CENTER[0] - CENTER[2], 2 * SCALE[0], 0.0, -SCALE[2], 0, 0, 0, 0, 0, 0])


def quadratic_problem():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("analysis", om.ExecComp([Y_EXPRESSION, G_EXPRESSION]), promotes=["*"])
    return problem


class PartlyFailingQuadratic(om.ExplicitComponent):
    """The same y and g, and a vector v = (a, b c); raises an AnalysisError for a > FAILURE_LIMIT."""

    def setup(self):
        for name in VARIABLES:
            self.add_input(name, 0.0)
        self.add_output("y")
        self.add_output("g")
        self.add_output("v", shape=(2,))

    def compute(self, inputs, outputs):
        p = np.array([inputs[name][0] for name in VARIABLES])
        if p[0] > FAILURE_LIMIT:
            raise om.AnalysisError(f"no equilibrium for a = {p[0]:g} > {FAILURE_LIMIT}")
        outputs["y"] = analytic_y(p)
        outputs["g"] = analytic_g(p)
        outputs["v"] = [p[0], p[1] * p[2]]


def failing_problem():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("analysis", PartlyFailingQuadratic(), promotes=["*"])
    return problem


def ccd():
    return CentralCompositeGenerator(alpha=2.0, center_points=1, bounds_at="factorial")


@pytest.fixture(scope="module")
def clean_run(tmp_path_factory):
    path = tmp_path_factory.mktemp("coded_doe") / "ccd" / "cases.sql"
    prepared = []
    run = run_coded_doe(quadratic_problem(), SPACE, ccd(), path, ["y", "g"], ["y", "g"],
                        prepare=lambda problem: prepared.append(problem.get_val("a").copy()))
    return run, path, prepared


@pytest.fixture(scope="module")
def failing_run(tmp_path_factory):
    path = tmp_path_factory.mktemp("coded_doe_failing") / "cases.sql"
    run = run_coded_doe(failing_problem(), SPACE, ccd(), path, ["y", "g", "v"], ["y", "g"], vectors=("v",))
    return run, path


# -- the run ------------------------------------------------------------------------------------------

def test_run_has_every_ccd_case_in_coded_and_physical_values(clean_run):
    """k = 3: 2^3 factorial runs at coded +-1 (the design variables' bounds, level 1), 2*3 axial runs at
    +-alpha = +-2 and one centre run, 15 in all; each case's coded point is (p - c)/s of its design."""
    run, path, prepared = clean_run
    cases = run["cases"]
    assert len(cases) == 2**3 + 2 * 3 + 1
    assert run["space"] == "test space" and run["recorder_path"] == str(path.resolve())
    assert run["num_failed"] == 0 and run["seconds"] >= 0.0
    assert len(prepared) == 1                  # prepare(problem) ran once, after set-up
    coded = np.array([case["coded"] for case in cases])
    for case, point in zip(cases, coded):
        assert set(case["design"]) == set(VARIABLES)
        np.testing.assert_allclose(point, SPACE.to_coded(case["design"]), rtol=0.0, atol=1e-12)
        np.testing.assert_allclose([case["design"][name] for name in VARIABLES], CENTER + SCALE * point,
                                   rtol=1e-14, atol=1e-14)
    factorial = coded[np.all(np.abs(coded) > 0.5, axis=1)]
    axial = coded[np.count_nonzero(np.abs(coded) > 1e-12, axis=1) == 1]
    centre = coded[np.all(np.abs(coded) < 1e-12, axis=1)]
    assert len(factorial) == 8 and len(axial) == 6 and len(centre) == 1
    np.testing.assert_allclose(np.abs(factorial), 1.0, rtol=0.0, atol=1e-12)
    assert {tuple(row) for row in np.sign(factorial).astype(int)} == \
        {(i, j, k) for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)}
    np.testing.assert_allclose(np.abs(axial).sum(axis=1), 2.0, rtol=0.0, atol=1e-12)
    assert sorted(tuple(np.round(row).astype(int)) for row in axial) == sorted(
        tuple(int(2 * sign) if i == axis else 0 for i in range(3)) for axis in range(3) for sign in (-1, 1))


def test_run_responses_are_the_analysis_values(clean_run):
    for case in clean_run[0]["cases"]:
        p = [case["design"][name] for name in VARIABLES]
        assert case["success"] and case["message"] == ""
        assert case["responses"]["y"] == pytest.approx(analytic_y(p), rel=1e-14, abs=1e-13)
        assert case["responses"]["g"] == pytest.approx(analytic_g(p), rel=1e-14, abs=1e-13)


def test_bounds_at_axial_with_level_alpha_is_the_same_design(tmp_path):
    """``bounds_at="axial"`` maps the bounds to coded +-alpha; with ``level=2`` the bounds are at coded +-2,
    so the design is the same CCD as ``bounds_at="factorial"`` with ``level=1``."""
    run = run_coded_doe(quadratic_problem(), SPACE, CentralCompositeGenerator(alpha=2.0, bounds_at="axial"),
                        tmp_path / "axial.sql", ["y"], ["y"], level=2.0)
    coded = np.array([case["coded"] for case in run["cases"]])
    assert coded.shape == (15, 3)
    assert np.max(np.abs(coded)) == pytest.approx(2.0, abs=1e-12)
    assert np.sum(np.all(np.isclose(np.abs(coded), 1.0, atol=1e-12), axis=1)) == 8


def test_relative_recorder_path_is_made_absolute(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run = run_coded_doe(quadratic_problem(), SPACE, ccd(), "sub/cases.sql", ["y"], ["y"])
    assert run["recorder_path"] == str((tmp_path / "sub" / "cases.sql").resolve())
    assert (tmp_path / "sub" / "cases.sql").is_file()


# -- the fit --------------------------------------------------------------------------------------------

def test_fit_recovers_the_coded_coefficients_exactly(clean_run):
    """The quadratic is in the model's span, so least squares gives the closed-form coded coefficients
    (module docstring) and R^2 = 1."""
    _, path, _ = clean_run
    with warnings.catch_warnings():
        warnings.simplefilter("error", SkippedCaseWarning)          # nothing to skip
        fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    assert fit["space"] == "test space"
    assert fit["coded_variables"] == ["x1 = a", "x2 = b", "x3 = c"]
    assert fit["coefficient_names"] == ["b0", "b1", "b2", "b3", "b12", "b13", "b23", "b11", "b22", "b33"]
    assert len(fit["used_cases"]) == 15 and fit["skipped_cases"] == []
    assert set(fit["surfaces"]) == {"y", "g"}
    np.testing.assert_allclose(fit["surfaces"]["y"]["coefficients"], coded_coefficients(), rtol=0.0, atol=1e-12)
    np.testing.assert_allclose(fit["surfaces"]["g"]["coefficients"], G_CODED, rtol=0.0, atol=1e-12)
    for entry in fit["surfaces"].values():
        assert entry["r_squared"] == pytest.approx(1.0, abs=1e-12)
        assert entry["rms_error"] < 1e-12
        assert isinstance(entry["unit_leverage_cases"], list)
        assert set(entry["unit_leverage_cases"]) <= set(fit["used_cases"])


def test_hand_coded_coefficients_are_those_of_the_closed_form():
    """The closed form itself, at two points: intercept = y(c); b1 = s_1 dy/da(c) =
    0.5 (2 + 2*0.25*2 + 0.2*(-1) - 0.4*5) = 0.4."""
    coefficients = coded_coefficients()
    assert coefficients[0] == pytest.approx(analytic_y(CENTER), rel=1e-15)
    assert coefficients[0] == pytest.approx(14.25, rel=1e-15)
    assert coefficients[1] == pytest.approx(0.4, rel=1e-14)


def test_coded_surfaces_give_the_analytic_function_at_coded_points(clean_run):
    _, path, _ = clean_run
    fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    surfaces = coded_surfaces(fit)
    assert set(surfaces) == {"y", "g"}
    for name, surface in surfaces.items():
        assert isinstance(surface, QuadraticResponseSurface)
        assert surface.inputs == (("x", 3),) and surface.name == name
    points = np.vstack([np.random.default_rng(1).uniform(-2.0, 2.0, (20, 3)), np.eye(3) * 2.0, np.zeros((1, 3))])
    for x in points:
        p = SPACE.to_physical(x)
        assert surfaces["y"](x) == pytest.approx(analytic_y(p), rel=1e-12, abs=1e-12)
        assert surfaces["g"](x) == pytest.approx(analytic_g(p), rel=1e-12, abs=1e-12)
    # the same from the results.json form of the fit, and from a hand-made dict of the layout
    again = coded_surfaces(json.loads(json.dumps(fit)))
    np.testing.assert_allclose(again["y"].coefficients, surfaces["y"].coefficients, rtol=0.0, atol=0.0)
    hand = coded_surfaces({"surfaces": {"y": {"coefficients": coded_coefficients().tolist()}},
                           "coded_variables": ["x1 = a", "x2 = b", "x3 = c"]})
    assert hand["y"]([0.3, -1.2, 0.7]) == pytest.approx(analytic_y(SPACE.to_physical([0.3, -1.2, 0.7])), rel=1e-13)


@pytest.mark.parametrize("bad", [
    {},
    {"surfaces": {"y": {"coefficients": [0.0] * 10}}},
    {"coded_variables": ["x1 = a", "x2 = b", "x3 = c"]},
    [{"surfaces": {}, "coded_variables": []}],
    None,
    "results.json",
], ids=["empty", "no-coded-variables", "no-surfaces", "list", "none", "string"])
def test_coded_surfaces_bad_input_is_a_clear_error(bad):
    with pytest.raises(ValueError, match="expected a fit_coded_surfaces result: a dict with 'surfaces' and "
                                         "'coded_variables'"):
        coded_surfaces(bad)


# -- a failed case ----------------------------------------------------------------------------------------

def test_failed_case_is_recorded_as_failed_with_its_cause(failing_run):
    """Only the axial point x1 = +2 (a = c_1 + 2 s_1 = 3 > 2.9) fails; the run goes on."""
    run, _ = failing_run
    cases = run["cases"]
    assert len(cases) == 15 and run["num_failed"] == 1
    failed = [case for case in cases if not case["success"]]
    assert len(failed) == 1
    (case,) = failed
    np.testing.assert_allclose(case["coded"], [2.0, 0.0, 0.0], atol=1e-12)
    assert case["design"]["a"] == pytest.approx(3.0, rel=1e-14)
    assert "no equilibrium for a = 3 > 2.9" in case["message"]
    assert "AnalysisError" in case["message"] and "\n" not in case["message"]
    assert case["responses"] is None and case["v"] is None
    for other in cases:
        if other["success"]:
            p = [other["design"][name] for name in VARIABLES]
            assert other["v"] == pytest.approx([p[0], p[1] * p[2]], rel=1e-14)
            assert other["responses"]["y"] == pytest.approx(analytic_y(p), rel=1e-14, abs=1e-13)


def test_fit_skips_the_failed_case_and_still_recovers_the_quadratic(failing_run):
    """14 usable cases for 10 terms, every factor still at five levels but a at four: the fit is exact."""
    run, path = failing_run
    failed_name = next(case["name"] for case in run["cases"] if not case["success"])
    with pytest.warns(SkippedCaseWarning, match="1 of 15 recorded cases skipped"):
        fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    assert [case["name"] for case in fit["skipped_cases"]] == [failed_name]
    reason = fit["skipped_cases"][0]["reason"]
    assert reason.startswith("failed:") and "no equilibrium for a = 3 > 2.9" in reason
    assert len(fit["used_cases"]) == 14 and failed_name not in fit["used_cases"]
    np.testing.assert_allclose(fit["surfaces"]["y"]["coefficients"], coded_coefficients(), rtol=0.0, atol=1e-12)
    assert fit["surfaces"]["y"]["r_squared"] == pytest.approx(1.0, abs=1e-12)
    assert len(fit["surfaces"]["y"]["loo_residuals"]) == 14


# -- the optimum on the fit ----------------------------------------------------------------------------

def test_optimum_on_the_fit_of_a_linear_response_is_the_box_vertex(clean_run):
    """g = (2 c_1 - c_3) + 2 s_1 x1 - s_3 x3 = -1 + x1 - 0.25 x3 is least at x1 = -2, x3 = +2 of the box
    |x| <= 2: g = -3.5, i.e. a = 1, c = 5.5; verify receives that physical design."""
    run, path, _ = clean_run
    fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    seen = []
    result = optimize_on_fit(fit, SPACE, "g", num_starts=3, verify=lambda design: seen.append(design) or "ok")
    assert result["space"] == SPACE.name and result["verified"] == "ok"
    assert result["coded"][0] == pytest.approx(-2.0, abs=1e-6) and result["coded"][2] == pytest.approx(2.0, abs=1e-6)
    assert result["rs_prediction"]["g"] == pytest.approx(-3.5, abs=1e-6)
    assert seen[0][0] == pytest.approx(1.0, abs=1e-6) and seen[0][2] == pytest.approx(5.5, abs=1e-6)


def test_limits_are_growth_over_the_value_at_the_centre(clean_run):
    """limited=("y",), growth 0.1: the limit is 1.1 y(centre), y's intercept; the optimum keeps y under it."""
    _, path, _ = clean_run
    fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    result = optimize_on_fit(fit, SPACE, "g", limited=("y",), growth=0.1, num_starts=4)
    intercept = coded_coefficients()[0]
    assert result["constraint_limits"]["y"] == pytest.approx(1.1 * intercept, rel=1e-10)
    assert result["rs_prediction"]["y"] <= 1.1 * intercept * (1 + 1e-6)


def test_a_fit_of_another_space_is_refused(clean_run):
    _, path, _ = clean_run
    fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    other = CodedDesignSpace(VARIABLES, center=tuple(CENTER), scale=tuple(SCALE), bound=2.0, name="other space")
    with pytest.raises(ValueError, match="of the 'test space' design space; this problem needs the 'other space'"):
        optimize_on_fit(fit, other, "g")
    with pytest.raises(ValueError, match="of the None design space"):
        optimize_on_fit([1, 2], SPACE, "g")
    for growth in ("5 %", float("nan"), -1.0):
        with pytest.raises(ValueError, match="^growth: expected a fraction above -1"):
            optimize_on_fit(fit, SPACE, "g", limited=("y",), growth=growth)
    with pytest.raises(ValueError, match="optimize_on_fit: unknown response 'h'"):
        optimize_on_fit(fit, SPACE, "h")
    with pytest.raises(ValueError, match="optimize_on_fit: unknown response 'z'"):
        optimize_on_fit(fit, SPACE, "g", limited=("z",))


def test_a_growth_on_a_negative_baseline_loosens_the_limit(clean_run):
    """g's value at the centre is 2 c_1 - c_3 = -1: a growth of 0.1 allows -1 + 0.1 |-1| = -0.9 (the baseline
    itself stays feasible), not 1.1 x (-1) = -1.1."""
    _, path, _ = clean_run
    fit = fit_coded_surfaces(path, SPACE, ["y", "g"])
    result = optimize_on_fit(fit, SPACE, "y", limited=("g",), growth=0.1, num_starts=2)
    assert result["constraint_limits"]["g"] == pytest.approx(-0.9, rel=1e-10)
