"""SurrogateComp, the one metamodel component of the surrogate interface: analytic partials (from
``predict_derivatives``) against complex step or central differences with one surrogate of each
kind, the values of the wrapped surrogates, ResponseSurfaceComp and StrainANNComp giving exactly
the numbers of their surrogates, and bad layouts refused."""

import numpy as np
import openmdao.api as om
import pytest

from mdo_rotor.api import SurrogateComp
from mdo_rotor.components.surrogates import strain_ann as sa
from mdo_rotor.components.surrogates.response_surface import QuadraticResponseSurface
from mdo_rotor.components.surrogates.response_surface_comp import ResponseSurfaceComp
from mdo_rotor.components.surrogates.smt_adapter import SMTSurrogate
from mdo_rotor.components.surrogates.strain_ann_comp import StrainANNComp
from mdo_rotor.components.surrogates.surrogate_comp import InputSpec, OutputSpec
from mdo_rotor.utils.testing import check_partials, run_component


def strain_inputs(loads):
    return {name: loads[:, j] for j, name in enumerate(sa.LOAD_NAMES)}


# One case wrapping each kind

@pytest.mark.parametrize("vec_size", [1, 3])
def test_response_surfaces_partials_by_complex_step(response_surface, vec_size):
    """Two surfaces sharing input b (a vector input a, and c), one point (dense partials) or three (sparse)."""
    rng = np.random.default_rng(5)
    second = QuadraticResponseSurface(rng.normal(size=4), ["b", "c"], center=[30.0, 0.0], half_range=[10.0, 1.0],
                                      model="interaction", name="g")
    comp = SurrogateComp(surrogates={"f": response_surface, "g": second},
                         inputs={"a": InputSpec(size=2, units="m"), "b": InputSpec(units="s"), "c": 1},
                         outputs={"f": OutputSpec(inputs=("a", "b"), units="N"), "g": OutputSpec(inputs=("b", "c"))},
                         vec_size=vec_size)
    shape_a = (2,) if vec_size == 1 else (vec_size, 2)
    inputs = {"a": rng.normal(size=shape_a), "b": 25.0 + rng.normal(size=vec_size), "c": rng.normal(size=vec_size)}
    problem = check_partials(comp, inputs)
    points = np.column_stack([np.reshape(inputs["a"], (vec_size, 2)), inputs["b"]])
    np.testing.assert_array_equal(problem.get_val("f"), response_surface(points))
    np.testing.assert_array_equal(problem.get_val("g"), second(np.column_stack([inputs["b"], inputs["c"]])))
    assert problem.model.comp.get_io_metadata(metadata_keys=["units"])["f"]["units"] == "N"


def test_strain_network_partials_by_central_differences(strain_network, strain_points):
    """The network's seven maxima at four load cases (GENN is not complex-safe: relative central differences)."""
    loads = strain_points(np.random.default_rng(2), 4)
    inputs = {name: InputSpec(units=units, val=strain_network.center[j])
              for j, (name, units) in enumerate(zip(sa.LOAD_NAMES, sa.LOAD_UNITS))}
    comp = SurrogateComp(surrogates={"strain": strain_network}, inputs=inputs, vec_size=4)
    problem = check_partials(comp, strain_inputs(loads), method="fd", step=1e-6, step_calc="rel", atol=1e-14,
                             rtol=1e-5)
    assert problem.get_val("strain").shape == (4, 7)
    np.testing.assert_array_equal(problem.get_val("strain"), strain_network.predict(loads))


def test_kriging_partials_by_central_differences(kriging, smooth_pair_function):
    """Two kriging outputs of a vector input x (2 values per point) and a scalar z, at two points."""
    comp = SurrogateComp(surrogates={"y": kriging}, inputs=[("x", 2), "z"], vec_size=2)
    inputs = {"x": np.array([[0.3, 0.6], [0.7, 0.2]]), "z": np.array([0.5, 0.4])}
    problem = check_partials(comp, inputs, method="fd", step=1e-3, atol=1e-6, rtol=1e-5)
    points = np.column_stack([inputs["x"], inputs["z"]])
    np.testing.assert_array_equal(problem.get_val("y"), kriging.predict(points))
    np.testing.assert_allclose(problem.get_val("y"), smooth_pair_function(points), atol=0.05)


def test_dense_and_sparse_partials_agree(kriging):
    inputs = {"x": np.array([[0.3, 0.6], [0.7, 0.2], [0.5, 0.5]]), "z": np.array([0.5, 0.4, 0.1])}
    jacobians = []
    for sparse in (True, False):
        problem = run_component(SurrogateComp(surrogates={"y": kriging}, inputs=[("x", 2), "z"], vec_size=3,
                                              sparse_partials=sparse), inputs)
        jacobians.append(problem.compute_totals(of=["y"], wrt=["x", "z"]))
    for key in jacobians[0]:
        np.testing.assert_array_equal(jacobians[0][key], jacobians[1][key])


# The configurations: exactly their surrogates' numbers

def test_response_surface_comp_gives_the_surface_numbers(response_surface):
    problem = run_component(ResponseSurfaceComp(surfaces={"y": response_surface}), {"a": [1.2, -1.0], "b": 35.0})
    point = np.array([1.2, -1.0, 35.0])
    assert problem.get_val("y")[0] == response_surface(point)                           # bit for bit
    totals = problem.compute_totals(of=["y"], wrt=["a", "b"])
    assert np.array_equal(np.hstack([totals["y", "a"], totals["y", "b"]])[0], response_surface.gradient(point))
    defaults = run_component(ResponseSurfaceComp(surfaces=[response_surface]), {})
    assert np.array_equal(defaults.get_val("a"), response_surface.center[:2])            # the coding centre


def test_strain_ann_comp_gives_the_network_numbers(strain_network, strain_points):
    loads = strain_points(np.random.default_rng(4), 3)
    problem = run_component(StrainANNComp(surrogate=strain_network, num_cases=3), strain_inputs(loads))
    assert np.array_equal(problem.get_val("max_strain"), strain_network.predict(loads))
    totals = problem.compute_totals(of=["max_strain"], wrt=["torque"])
    jacobian = strain_network.jacobian(loads)[:, :, 3]                                  # block diagonal
    assert np.array_equal(totals["max_strain", "torque"].reshape(3, 7, 3)[np.arange(3), :, np.arange(3)], jacobian)
    assert isinstance(problem.model.comp, SurrogateComp)


# Bad layouts

def build(**options):
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("comp", SurrogateComp(**options))
    problem.setup()
    return problem


def test_bad_layouts_are_refused(response_surface, kriging):
    surrogates = {"f": response_surface}
    with pytest.raises(ValueError, match=r"'outputs' names \['g'\], which are not outputs"):
        build(surrogates=surrogates, inputs=[("a", 2), "b"], outputs={"g": OutputSpec()})
    with pytest.raises(ValueError, match=r"\['q'\] are not inputs"):
        build(surrogates=surrogates, inputs=[("a", 2), "b"], outputs={"f": OutputSpec(inputs=("a", "q"))})
    with pytest.raises(ValueError, match="give 2 values per point, its surrogate takes 3"):
        build(surrogates=surrogates, inputs=["a", "b"])
    with pytest.raises(ValueError, match="not a surrogate of"):
        build(surrogates={"f": lambda x: x}, inputs=["a"])
    with pytest.raises(ValueError, match="not trained"):
        build(surrogates={"f": SMTSurrogate("KRG")}, inputs=["a"])
    with pytest.raises(ValueError, match="positive integer size"):
        build(surrogates=surrogates, inputs=[("a", 0), "b"])
    with pytest.raises(ValueError, match="given twice"):
        build(surrogates=surrogates, inputs=["a", "a", "b"])
    with pytest.raises(ValueError, match="is not a valid variable name"):
        build(surrogates={"f-1": response_surface}, inputs=[("a", 2), "b"])
    with pytest.raises(ValueError, match=r"shape \(5,\), which does not hold vec_size x size = 2 x 2"):
        build(surrogates={"y": kriging}, inputs={"x": InputSpec(size=2, shape=(5,)), "z": 1}, vec_size=2)
    with pytest.raises(ValueError, match="the default of input 'x' has shape"):
        build(surrogates={"y": kriging}, inputs={"x": InputSpec(size=2, val=[1.0, 2.0, 3.0]), "z": 1})
    with pytest.raises(ValueError, match="names both an input and an output"):
        build(surrogates={"z": kriging}, inputs=[("x", 2), "z"])
