"""The drivers' shared core (mdo_rotor.optimization.driver_core): flat design vectors and
constraint rows in driver scaling, and a model case whose failed analysis is recorded as failed.

Expected values by hand: scaled = (value + adder) * scaler with ref = 1/scaler."""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.optimization.driver_core import DriverCore


class Probe(DriverCore):
    """A driver that only runs the model once, at the design variables' values, as one case."""

    def run(self):
        with self._model_case("probe", role="probe") as case:
            self.case = case
        return not case.success


class Ruled(om.ExplicitComponent):
    """c = [x, 2 x], e = x + y; fails (AnalysisError) for x > 5."""

    def setup(self):
        self.add_input("x", 1.0)
        self.add_input("y", np.zeros(2))
        self.add_output("c", np.zeros(2))
        self.add_output("e", 0.0)
        self.add_output("f", 0.0)
        self.declare_partials("*", "*", method="fd")

    def compute(self, inputs, outputs):
        if inputs["x"][0] > 5.0:
            raise om.AnalysisError("no trim at x > 5")
        outputs["c"] = [inputs["x"][0], 2.0 * inputs["x"][0]]
        outputs["e"] = inputs["x"][0] + inputs["y"].sum()
        outputs["f"] = inputs["x"][0] ** 2


def problem(x=1.0, recorder=None):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("ruled", Ruled(), promotes=["*"])
    prob.model.add_design_var("x", lower=0.0, upper=10.0, ref=2.0)
    prob.model.add_design_var("y", lower=-1.0, upper=1.0, scaler=-1.0)          # a negative scaler swaps them
    prob.model.add_objective("f")
    prob.model.add_constraint("c", lower=0.5, upper=[3.0, 1e30], ref=10.0)
    prob.model.add_constraint("e", equals=2.0)
    prob.driver = Probe()
    if recorder is not None:
        prob.driver.add_recorder(recorder)
    prob.setup()
    prob.set_val("x", x)
    return prob


def test_flat_design_and_constraint_rows_in_driver_scaling():
    prob = problem(x=1.0)
    prob.run_driver()
    driver = prob.driver
    design = driver._flat_design()
    assert design.labels == ("x", "y[0]", "y[1]")
    np.testing.assert_allclose(design.lower, [0.0, -1.0, -1.0])
    np.testing.assert_allclose(design.upper, [5.0, 1.0, 1.0])                    # 10 / ref 2; y swapped back
    rows = driver._constraint_rows()
    # c[0] <= 3 and c[0], c[1] >= 0.5 (c[1]'s upper 1e30 is no bound), upper before lower; then e = 2
    assert rows.labels == ("c[0] upper", "c[0] lower", "c[1] lower", "e equals")
    assert rows.n_inequality == 3
    values = rows.of(driver._flat_constraints())               # c = [1, 2] / 10, e = 1
    np.testing.assert_allclose(values, [0.1 - 0.3, 0.05 - 0.1, 0.05 - 0.2, 1.0 - 2.0])
    assert rows.violation(values) == pytest.approx(1.0)
    assert driver._objective_value() == pytest.approx(1.0)


def test_a_failed_analysis_is_a_recorded_failed_case(tmp_path):
    path = tmp_path / "cases.sql"
    prob = problem(x=6.0, recorder=om.SqliteRecorder(str(path)))
    assert prob.run_driver().success is False
    assert not prob.driver.case.success and "no trim at x > 5" in prob.driver.case.message
    assert prob.driver.case.message.startswith("probe: AnalysisError")
    prob.cleanup()
    case = om.CaseReader(str(path)).get_cases("driver")[0]
    assert case.success == 0 and "no trim at x > 5" in case.msg
