"""SMT surrogates inside om.MetaModelUnStructuredComp: exact interpolation of the training points, exact
reproduction of a function in the trend's span, analytic partials from SMT's predict_derivatives checked against
finite differences of the kriging predictor, the kriging variance, and bad input."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials
from openmdao.utils.testing_utils import force_check_partials
from smt.surrogate_models import KRG

from mdo_rotor.components.surrogates.smt_adapter import SMTSurrogate, build_smt_model, smt_model_names


def branin(x1, x2):
    """Branin-Hoo function (Dixon & Szego, Towards Global Optimisation 2, 1978)."""
    return (x2 - 5.1 / (4 * np.pi**2) * x1**2 + 5 / np.pi * x1 - 6) ** 2 + 10 * (1 - 1 / (8 * np.pi)) * np.cos(x1) + 10


def training_sample(num_points=25, seed=0):
    """A seeded random sample of the Branin box [-5, 10] x [0, 15]."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-5.0, 10.0, num_points), rng.uniform(0.0, 15.0, num_points)])


def metamodel_problem(x_train, outputs, surrogate, vec_size=1):
    """A MetaModelUnStructuredComp with inputs x1, x2 and the given {name: training values} outputs."""
    problem = om.Problem(reports=False)
    comp = om.MetaModelUnStructuredComp(default_surrogate=surrogate, vec_size=vec_size)
    comp.add_input("x1", val=np.zeros(vec_size), training_data=x_train[:, 0])
    comp.add_input("x2", val=np.zeros(vec_size), training_data=x_train[:, 1])
    for name, values in outputs.items():
        comp.add_output(name, val=np.zeros(vec_size), training_data=values)
    problem.model.add_subsystem("meta", comp, promotes=["*"])
    problem.setup()
    return problem


def test_kriging_interpolates_its_training_points():
    """Kriging is an interpolator: y_hat(x_i) = y_i at every sample (Sacks, Welch, Mitchell & Wynn, Stat. Sci. 4,
    1989; seed 003: "it interpolates the samples exactly"), and its prediction variance vanishes there. The
    residual is the round-off of SMT's nugget (2.2e-14 on the correlation diagonal)."""
    x = training_sample()
    y = branin(x[:, 0], x[:, 1])
    problem = metamodel_problem(x, {"f": y}, SMTSurrogate("KRG"), vec_size=len(x))
    problem.set_val("x1", x[:, 0])
    problem.set_val("x2", x[:, 1])
    problem.run_model()
    np.testing.assert_allclose(problem.get_val("f"), y, rtol=0.0, atol=1e-6 * np.ptp(y))
    surrogate = problem.model.meta._metadata("f")["surrogate"]
    assert np.max(np.sqrt(surrogate.predict_variance(x))) < 1e-4 * np.ptp(y)


def test_linear_trend_kriging_reproduces_a_linear_function_and_its_gradient():
    """A kriging whose trend spans the data (poly="linear", y = 3 x1 - 2 x2 + 1) has zero residual process, so it
    reproduces the plane everywhere: value 3 x1 - 2 x2 + 1 and partials (3, -2) at points off the sample."""
    x = training_sample(10)
    problem = metamodel_problem(x, {"f": 3.0 * x[:, 0] - 2.0 * x[:, 1] + 1.0}, SMTSurrogate("KRG", poly="linear"))
    problem.set_val("x1", 1.234)
    problem.set_val("x2", 7.89)
    problem.run_model()
    assert problem.get_val("f")[0] == pytest.approx(3.0 * 1.234 - 2.0 * 7.89 + 1.0, abs=1e-9)
    totals = problem.compute_totals(of=["f"], wrt=["x1", "x2"])       # the metamodel's partials, through the IVC
    assert totals["f", "x1"][0, 0] == pytest.approx(3.0, abs=1e-9)
    assert totals["f", "x2"][0, 0] == pytest.approx(-2.0, abs=1e-9)


@pytest.mark.parametrize("vec_size", [1, 3])
def test_metamodel_partials_match_finite_differences_of_the_kriging(vec_size):
    """The analytic partials (SMT predict_derivatives) against central differences of the kriging predictor
    itself, for two outputs and vectorised points. FD with step 1e-4 instead of complex step: SMT's kriging is not
    complex-safe (see DESIGN.md, gotchas)."""
    x = training_sample()
    outputs = {"f": branin(x[:, 0], x[:, 1]), "g": np.sin(x[:, 0]) * x[:, 1]}
    problem = metamodel_problem(x, outputs, SMTSurrogate("KRG"), vec_size=vec_size)
    rng = np.random.default_rng(3)
    problem.set_val("x1", rng.uniform(-4.0, 9.0, vec_size))
    problem.set_val("x2", rng.uniform(1.0, 14.0, vec_size))
    problem.run_model()
    data = force_check_partials(problem, method="fd", form="central", step=1e-4, compact_print=True,
                                out_stream=None)
    assert_check_partials(data, atol=1e-5, rtol=1e-5)


def test_eval_rmse_reports_the_kriging_standard_deviation_in_the_metamodel():
    """With eval_rmse the metamodel keeps sqrt(s^2) in the output's metadata (as for OpenMDAO's
    KrigingSurrogate): zero at a training point, positive between points, and the output is the mean."""
    x = training_sample()
    y = branin(x[:, 0], x[:, 1])
    problem = metamodel_problem(x, {"f": y}, SMTSurrogate("KRG", eval_rmse=True))
    problem.set_val("x1", x[4, 0])
    problem.set_val("x2", x[4, 1])
    problem.run_model()
    assert problem.get_val("f")[0] == pytest.approx(y[4], abs=1e-6 * np.ptp(y))
    assert problem.model.meta._metadata("f")["rmse"][0, 0] < 1e-4 * np.ptp(y)
    problem.set_val("x1", 2.5)
    problem.set_val("x2", 7.5)
    problem.run_model()
    assert problem.model.meta._metadata("f")["rmse"][0, 0] > 0.0


def test_variance_gradient_matches_central_differences():
    """d(s^2)/dx from SMT's variance derivatives against central differences of s^2, at one and at several
    points (the two code paths of linearize_variance)."""
    x = training_sample()
    surrogate = SMTSurrogate("KRG")
    surrogate.train(x, branin(x[:, 0], x[:, 1]))
    points = np.array([[2.5, 7.5], [-1.0, 3.0]])
    step = 1e-4
    for point, gradient in zip(points, surrogate.linearize_variance(points)):
        central = [(surrogate.predict_variance(point + step * e) - surrogate.predict_variance(point - step * e))[0, 0]
                   / (2 * step) for e in np.eye(2)]
        np.testing.assert_allclose(gradient[0], central, rtol=1e-5, atol=1e-8)
        np.testing.assert_allclose(surrogate.linearize_variance(point)[0], central, rtol=1e-5, atol=1e-8)


def test_constant_column_is_predicted_exactly_without_smt():
    """A column of equal training values is a constant: predicted exactly, zero gradient and variance."""
    x = training_sample(8)
    surrogate = SMTSurrogate("KRG")
    surrogate.train(x, np.column_stack([branin(x[:, 0], x[:, 1]), np.full(8, 4.5)]))
    assert isinstance(surrogate.trained_models[1], float)
    point = np.array([1.0, 2.0])
    assert surrogate.predict(point)[0, 1] == 4.5
    np.testing.assert_array_equal(surrogate.linearize(point)[1], [0.0, 0.0])
    assert surrogate.predict_variance(point)[0, 1] == 0.0


def test_given_smt_instance_is_copied_not_trained():
    """An SMT instance passed in is the prototype: the caller's object keeps no training points."""
    instance = KRG(print_global=False, poly="linear")
    surrogate = SMTSurrogate(instance)
    x = training_sample(8)
    surrogate.train(x, x[:, 0] + x[:, 1])
    assert not instance.training_points
    assert surrogate.model_name == "KRG" and surrogate.trained_models[0] is not instance


def test_other_smt_models_work_by_name():
    """Any SMT model by name, e.g. the quadratic polynomial QP, which reproduces a quadratic exactly."""
    assert {"KRG", "KPLS", "QP", "RBF"} <= set(smt_model_names())
    x = training_sample(12)
    surrogate = SMTSurrogate("qp")
    surrogate.train(x, x[:, 0] ** 2 - x[:, 0] * x[:, 1] + 2.0)
    assert surrogate.predict(np.array([1.5, -2.0]))[0, 0] == pytest.approx(1.5**2 + 1.5 * 2.0 + 2.0, abs=1e-8)
    np.testing.assert_allclose(surrogate.linearize(np.array([1.5, -2.0]))[0], [2 * 1.5 + 2.0, -1.5], atol=1e-7)


def test_bad_input_names_the_cause():
    x = training_sample(8)
    with pytest.raises(ValueError, match="unknown SMT model 'KRIGING'.*available: .*KRG"):
        SMTSurrogate("KRIGING")
    with pytest.raises(TypeError, match="must be an SMT class name or an SMT surrogate instance, not int"):
        SMTSurrogate(3)
    with pytest.raises(ValueError, match="options \\['poly'\\] were given with an SMT instance"):
        build_smt_model(KRG(), {"poly": "linear"})
    with pytest.raises(ValueError, match="KRG rejects the options"):
        SMTSurrogate("KRG", not_an_option=1)
    with pytest.raises(ValueError, match="eval_rmse needs a model with a prediction variance; QP has none"):
        SMTSurrogate("QP", eval_rmse=True)
    surrogate = SMTSurrogate("KRG")
    with pytest.raises(RuntimeError, match="has not been trained"):
        surrogate.predict(x[0])
    with pytest.raises(ValueError, match="same number of points"):
        surrogate.train(x, np.zeros(7))
    with pytest.raises(ValueError, match="at least 2 training points"):
        surrogate.train(x[:1], np.zeros(1))
    y = x[:, 0].copy()
    y[3] = np.nan
    with pytest.raises(ValueError, match="training outputs contain NaN or infinite values \\(rows \\[3\\]\\)"):
        surrogate.train(x, y)
    surrogate.train(x, x[:, 0])
    with pytest.raises(ValueError, match="prediction points have shape \\(3,\\), expected \\(2,\\) or \\(n, 2\\)"):
        surrogate.predict(np.zeros(3))
    quadratic = SMTSurrogate("QP")
    quadratic.train(training_sample(12), training_sample(12)[:, 0])
    with pytest.raises(ValueError, match="QP provides no prediction variance"):
        quadratic.predict_variance(x[0])
