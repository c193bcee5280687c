"""Named responses picked out of array outputs, constraint margins and recorded optimizer cycles
(mdo_rotor.study.responses): values and partials by construction, margins by the normalization
g = +-(f - bound)/|bound|, and the cycles of an SAO run on a closed-form problem."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from mdo_rotor.api import Constraint, SAODriver, add_selected_outputs, constraint_margins, recorded_cycles


def table_problem():
    problem = om.Problem(reports=False)
    outputs = problem.model.add_subsystem("source", om.IndepVarComp(), promotes=["*"])
    outputs.add_output("table", np.arange(12.0).reshape(4, 3))               # no units, like load harmonics
    outputs.add_output("stress", np.array([1.0e6, 2.0e6, 3.0e6]), units="Pa")
    add_selected_outputs(problem.model, {"entry": ("table", 7, "N"), "row": ("table", [9, 10, 11], None),
                                         "stress_psi": ("stress", [0, 2], "psi")}, unitless_sources=("table",))
    problem.setup(force_alloc_complex=True)
    problem.run_model()
    return problem


def test_selected_outputs_are_the_entries_in_their_units():
    problem = table_problem()
    assert problem.get_val("entry")[0] == 7.0 and problem.get_val("entry", units="kN")[0] == pytest.approx(7e-3)
    assert problem.get_val("row").tolist() == [9.0, 10.0, 11.0]
    assert problem.get_val("stress_psi") == pytest.approx(np.array([1.0e6, 3.0e6]) / 6894.757293168, rel=1e-9)
    assert_check_partials(problem.check_partials(method="cs", out_stream=None))


def test_constraint_margins_are_the_normalized_sides():
    """An upper bound U gives g = (f - U)/|U|, a lower bound L gives g = (L - f)/|L|; the margin is -g."""
    problem = table_problem()
    constraints = [Constraint("row", lower=8.0, upper=10.0, size=3), Constraint("entry", upper=14.0, units="N")]
    rows, worst = constraint_margins(problem, constraints)
    upper, lower, entry = rows
    assert upper["side"] == "upper" and upper["normalized_margin"] == pytest.approx([0.1, 0.0, -0.1])
    assert lower["side"] == "lower" and lower["normalized_margin"] == pytest.approx([1 / 8, 2 / 8, 3 / 8])
    assert entry["normalized_margin"] == pytest.approx([0.5])
    assert worst == pytest.approx(0.1)


def test_recorded_cycles_of_an_sao_run(tmp_path):
    """SAO on min (x - 2)^2 + (y + 1)^2 in the box [0, 3] x [0, 1]: the recorded cycle points in order,
    their objective values, the analyses counted apart; the optimum (2, 0) is where the cycles end."""
    problem = om.Problem(reports=False)
    model = problem.model
    design = model.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
    design.add_output("x", 0.5)
    design.add_output("y", 0.5)
    model.add_subsystem("f", om.ExecComp("f = (x - 2)**2 + (y + 1)**2"), promotes=["*"])
    model.add_design_var("x", lower=0.0, upper=3.0)
    model.add_design_var("y", lower=0.0, upper=1.0)
    model.add_objective("f")
    problem.driver = SAODriver(approximation="linear", move_limit=0.5, maxiter=30)
    problem.driver.recording_options["includes"] = ["f"]
    problem.driver.add_recorder(om.SqliteRecorder(str(tmp_path / "cases.sql")))
    problem.setup()
    problem.run_driver()
    problem.cleanup()
    history, analyses = recorded_cycles(tmp_path / "cases.sql", {"f": None}, design=True)
    assert len(history) == len(problem.driver.history) and analyses >= len(history)
    assert [entry["f"] for entry in history] == pytest.approx([entry["objective"] for entry in problem.driver.history])
    assert history[0]["run"] == "optimization" and history[0]["message"].startswith("cycle 0")
    assert history[-1]["f"] == pytest.approx(1.0, abs=1e-6)
    assert history[-1]["design"]["x"] == pytest.approx([2.0], abs=1e-3)          # f = 1 + (x - 2)^2 to 1e-6
    assert history[-1]["design"]["y"] == pytest.approx([0.0], abs=1e-12)        # on its bound
