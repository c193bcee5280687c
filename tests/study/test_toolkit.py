"""The study toolkit (mdo_rotor.study): coded design spaces, the multistart surrogate optimizer,
analysis cases whose failures are results, side-by-side tables, published data and timings.

Expected values are closed-form: the coding p = p_0 + s x, the constrained minimum of a quadratic
in a box, the rounding of printed digits."""

import json

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import (BaselineAnalysis, CodedDesignSpace, Comparison, DefinitionError, QuadraticResponseSurface,
                           Timings, choice, choices, comparison_table, count, markdown_table, named_values,
                           optimize_on_surrogates, optimum_summary, printed_agreement, read_published, run_analysis,
                           surface_slice, surface_values, write_n2)

SPACE = CodedDesignSpace(("a", "b"), center=(10.0, 100.0), scale=(2.0, 50.0), bound=1.0, name="test", positive=True)
# f = (z1 - 0.5)^2 + (z2 + 2)^2 = 4.25 - z1 + 4 z2 + z1^2 + z2^2, coefficients [b0, b1, b2, b12, b11, b22]
F = [4.25, -1.0, 4.0, 0.0, 1.0, 1.0]
G = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]           # g = z1


def coded_surfaces():
    return {name: QuadraticResponseSurface(c, [("z", 2)], name=name) for name, c in (("f", F), ("g", G))}


def physical_surfaces():
    return {name: QuadraticResponseSurface(c, ["a", "b"], SPACE.center, SPACE.scale, name=name)
            for name, c in (("f", F), ("g", G))}


def test_coding_is_p0_plus_s_x_and_round_trips():
    np.testing.assert_allclose(SPACE.to_physical([1.0, -0.5]), [12.0, 75.0], rtol=1e-15)
    np.testing.assert_allclose(SPACE.to_coded({"a": 9.0, "b": 150.0}), [-0.5, 1.0], rtol=1e-15)
    lower, upper = SPACE.physical_bounds()
    np.testing.assert_allclose(lower, [8.0, 50.0])
    np.testing.assert_allclose(upper, [12.0, 150.0])
    assert SPACE.at_bound([1.0, 0.3]) == [True, False]
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("design", om.IndepVarComp([("a", 10.0), ("b", 100.0)]), promotes=["*"])
    SPACE.add_design_vars(problem.model, level=0.5)
    problem.setup()
    problem.final_setup()
    variables = problem.model.get_design_vars()
    assert variables["a"]["lower"] == 9.0 and variables["b"]["upper"] == 125.0


@pytest.mark.parametrize("call, match", [
    (lambda: SPACE.to_physical([0.0]), "must have 2 values"),
    (lambda: SPACE.to_coded([np.nan, 1.0]), "must be finite"),
    (lambda: SPACE.to_coded([10.0, -1.0]), "b are not"),
    (lambda: SPACE.to_coded({"a": 10.0}), r"missing \['b'\]"),
    (lambda: CodedDesignSpace(("a", "a"), (1, 1), (1, 1)), "distinct names"),
    (lambda: CodedDesignSpace(("a",), (1.0,), (0.0,)), "scale must be positive"),
    (lambda: CodedDesignSpace(("a",), (1.0,), (1.0,), bound=0.0), "bound"),
])
def test_design_space_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("surfaces", [coded_surfaces, physical_surfaces], ids=["coded", "physical"])
def test_multistart_finds_the_constrained_minimum_of_a_quadratic(surfaces):
    """min f in the box |z| <= 1: unconstrained (0.5, -1), f = 1; with z1 <= 0.2: (0.2, -1), f = 1.09.
    Surfaces in coded and in physical variables give the same coded optimum."""
    free = optimize_on_surrogates(surfaces(), "f", SPACE, num_starts=3, seed=1)
    assert free.feasible and free.num_starts == 3 and free.num_at_best == 3
    assert all(run["converged"] for run in free.runs)
    np.testing.assert_allclose(free.best["coded"], [0.5, -1.0], atol=1e-6)
    assert free.best["values"]["f"] == pytest.approx(1.0, abs=1e-9)
    limited = optimize_on_surrogates(surfaces(), "f", SPACE, limits={"g": 0.2}, num_starts=3, seed=1)
    np.testing.assert_allclose(limited.best["coded"], [0.2, -1.0], atol=1e-6)
    assert limited.best["values"]["f"] == pytest.approx(1.09, abs=1e-8) and limited.best["violation"] <= 1e-6
    highest = optimize_on_surrogates(surfaces(), "f", SPACE, maximize=True, num_starts=4, seed=0)
    np.testing.assert_allclose(highest.best["coded"], [-1.0, 1.0], atol=1e-6)      # f = 2.25 + 9 = 11.25
    assert highest.best["objective"] == pytest.approx(11.25, abs=1e-9)


def test_an_infeasible_problem_is_flagged_not_hidden():
    """g = z1 <= -5 cannot be met in the box: the least infeasible end point (z1 = -1) is returned,
    marked infeasible."""
    search = optimize_on_surrogates(coded_surfaces(), "f", SPACE, limits={"g": -5.0}, num_starts=2, seed=0)
    assert not search.feasible and search.num_feasible == 0
    assert search.best["coded"][0] == pytest.approx(-1.0, abs=1e-6)
    assert search.best["violation"] == pytest.approx(0.8, abs=1e-6)             # (-1 + 5)/5


@pytest.mark.parametrize("call, match", [
    (lambda: optimize_on_surrogates(coded_surfaces(), "h", SPACE), r"lack \['h'\]"),
    (lambda: optimize_on_surrogates(coded_surfaces(), "f", SPACE, num_starts=0), "num_starts"),
    (lambda: optimize_on_surrogates(coded_surfaces(), "f", SPACE, seed=-1), "seed"),
    (lambda: optimize_on_surrogates({**coded_surfaces(), "g": physical_surfaces()["g"]}, "f", SPACE), "mix"),
    (lambda: optimize_on_surrogates({"f": QuadraticResponseSurface([0, 1, 0, 0, 0, 0], ["u", "v"])}, "f", SPACE),
     "takes either one coded vector"),
])
def test_surrogate_search_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


class FailingTrim(om.ExplicitComponent):
    """Stands for a trim that does not converge above x = 1."""

    def setup(self):
        self.add_input("x", 0.0)
        self.add_output("y", 0.0)

    def compute(self, inputs, outputs):
        if inputs["x"][0] > 1.0:
            raise om.AnalysisError("solver log line\ntrim did not converge at x = 2")
        outputs["y"] = 2.0 * inputs["x"]


def test_a_failed_analysis_is_a_result_with_its_cause():
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("trim", FailingTrim(), promotes=["*"])
    problem.setup()
    assert run_analysis(problem, {"x": 0.5})["success"] and problem.get_val("y")[0] == 1.0
    failed = run_analysis(problem, {"x": 2.0})
    assert not failed["success"] and failed["message"] == "trim did not converge at x = 2"


def test_tables_put_ours_beside_the_paper_with_the_difference():
    lines = comparison_table([Comparison("damping (%)", 0.64, 0.61, "no structural damping"),
                              Comparison("trend", "rises", "rises"), Comparison("missing", None, 1.0)])
    assert lines[0] == "| quantity | ours | paper | difference | reason for the difference |"
    assert lines[2] == "| damping (%) | 0.64 | 0.61 | +0.03 | no structural damping |"
    assert lines[3] == "| trend | rises | rises | - |  |" and lines[4] == "| missing | - | 1.00 | - |  |"
    with pytest.raises(ValueError, match="2 cells for 3 columns"):
        markdown_table(("a", "b", "c"), [(1, 2)])


def test_printed_agreement_rounds_to_the_printed_digits():
    """0.00504 rounds to the printed "0.0050"; 1.17292 rounds to 1.1729, one unit of the fourth decimal
    above "1.1728"."""
    result = printed_agreement([0.00504, 1.17292], ["0.0050", "1.1728"], ["GJ", "mass"])
    assert result["variables"]["GJ"]["matches"] and not result["variables"]["mass"]["matches"]
    assert result["variables"]["mass"]["within_one_unit"] and result["all_within_one_unit"]
    assert result["variables"]["mass"]["printed_units_off"] == pytest.approx(1.2, abs=1e-9)


def test_published_tables_errors_name_the_file(tmp_path):
    with pytest.raises(DefinitionError, match="cannot be read"):
        read_published(tmp_path / "missing.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    with pytest.raises(DefinitionError, match="list.yaml.*mapping"):
        read_published(tmp_path / "list.yaml")
    (tmp_path / "good.yaml").write_text("table_1: {EI: 0.0108}\n")
    assert read_published(tmp_path / "good.yaml") == {"table_1": {"EI": 0.0108}}


def test_timings_record_each_step_in_order():
    seconds = Timings()
    assert seconds.measure("first", sum, [1, 2]) == 3
    with seconds.timing("second"):
        pass
    assert list(seconds) == ["first", "second"] and all(v >= 0.0 for v in seconds.values())
    json.dumps(seconds)


def test_optimum_summary_reports_the_design_and_the_predictions():
    """At the constrained minimum (0.2, -1) of f: design (10.4, 50), changes +4 % and -50 % from
    the centre (10, 100), z2 on its bound, g active at its limit 0.2, f = 1.09 against 4.25 at
    the centre."""
    search = optimize_on_surrogates(coded_surfaces(), "f", SPACE, limits={"g": 0.2}, num_starts=2, seed=0)
    summary = optimum_summary(search, coded_surfaces(), SPACE, {"g": 0.2})
    assert summary["design"] == pytest.approx({"a": 10.4, "b": 50.0}, rel=1e-6)
    assert summary["design_change_percent"] == pytest.approx({"a": 4.0, "b": -50.0}, rel=1e-5)
    assert summary["at_bound"] == [False, True] and summary["active_constraints"] == ["g"]
    assert summary["rs_baseline"]["f"] == pytest.approx(4.25) and summary["rs_prediction"]["f"] == pytest.approx(1.09)
    assert len(summary["starts"]) == 2 and np.isnan(summary["rs_change_percent"]["g"])     # g is 0 at the centre
    assert surface_values(physical_surfaces(), SPACE, [0.2, -1.0]) == pytest.approx(summary["rs_prediction"])


@pytest.mark.parametrize("call, match", [
    (lambda: named_values((1.0, -2.0), ("a", "b"), "targets", positive=True), "targets: b must be a positive"),
    (lambda: named_values({"a": 1.0}, ("a", "b"), "targets"), "expected the keys"),
    (lambda: named_values((1.0,), ("a", "b"), "targets"), "expected 2 values"),
    (lambda: named_values((1.0, np.inf), ("a", "b"), "targets"), "b must be a finite"),
    (lambda: choice("lead", ("steel", "glass"), "materials", "material"), "unknown material 'lead'"),
    (lambda: choices([], ("steel",), "materials", "material"), "non-empty sequence of materials"),
    (lambda: choices(["steel", "steel"], ("steel",), "materials", "material"), "named more than once"),
    (lambda: count(-1, "seed"), "seed: expected an integer >= 0"),
    (lambda: count(True, "seed"), "seed"),
])
def test_input_checks_name_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_input_checks_pass_good_values_through():
    assert named_values({"b": 2, "a": 1}, ("a", "b"), "x") == {"a": 1.0, "b": 2.0}
    assert choices("steel", ("steel", "glass"), "m") == ("steel",) and count(np.int64(3), "n") == 3


def test_coded_surfaces_must_share_their_input():
    """A constraint on another vector than the objective's would stay fixed while SLSQP moves the
    objective's: refused."""
    surfaces = {"f": QuadraticResponseSurface(F, [("z", 2)], name="f"),
                "g": QuadraticResponseSurface(G, [("w", 2)], name="g")}
    with pytest.raises(ValueError, match="differently named vectors"):
        optimize_on_surrogates(surfaces, "f", SPACE, limits={"g": 0.5})


def test_total_time_includes_the_time_between_steps():
    seconds = Timings()
    seconds.measure("step", sum, [1])
    assert seconds.total() >= seconds["step"] and list(seconds) == ["step", "total"]


def test_surface_slice_holds_the_other_variables_at_the_centre(tmp_path):
    """f over z1, z2 at the corners of [-1, 1]^2: (z1 - 0.5)^2 + (z2 + 2)^2 by hand."""
    X, Y, Z = surface_slice(coded_surfaces()["f"], [0.0, 0.0], 0, 1, 1.0, num=3)
    assert X.shape == Z.shape == (3, 3)
    assert Z[0, 0] == pytest.approx((-1 - 0.5) ** 2 + (-1 + 2) ** 2) and Z[2, 2] == pytest.approx(0.25 + 9.0)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("f", om.ExecComp("y = 2*x"), promotes=["*"])
    problem.setup()
    page = write_n2(problem, tmp_path / "n2.html", title="two x")
    assert page.stat().st_size > 10_000 and "two x" in page.read_text()


def test_baseline_analysis_compares_each_design_with_the_centre():
    """y = 2 x about the centre x = 0.5: at x = 0.75, y = 1.5 is +50 % of the baseline's 1; one
    at a time +-10 % gives 1.1 and 0.9 (+-10 %); a design where the trim fails (x > 1) is a result
    with its cause, not an error."""
    space = CodedDesignSpace(("x",), center=(0.5,), scale=(0.25,), name="line", positive=True)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("trim", FailingTrim(), promotes=["*"])
    problem.setup()
    analysis = BaselineAnalysis(problem, space, ["y"], details={"twice": lambda p: float(p.get_val("y")[0]) * 2})
    verified = analysis.verify([0.75])
    assert verified["responses"]["y"] == pytest.approx(1.5) and verified["twice"] == pytest.approx(3.0)
    assert verified["change_percent"]["y"] == pytest.approx(50.0)
    assert verified["design_change_percent"]["x"] == pytest.approx(50.0)
    failed = analysis.verify([2.0])
    assert not failed["success"] and failed["change_percent"] is None and failed["twice"] is None
    assert "trim did not converge" in failed["message"]
    sweep = analysis.one_at_a_time([0.5], "y", 0.1)
    assert sweep["rows"][0]["plus"]["y_change_percent"] == pytest.approx(10.0)
    assert sweep["rows"][0]["minus"]["y"] == pytest.approx(0.9) and sweep["mean_change_percent"] == pytest.approx(0.0)
    with pytest.raises(ValueError, match="perturbation must be a fraction"):
        analysis.one_at_a_time([0.5], "y", 1.5)
