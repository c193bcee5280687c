"""The surrogate interface (mdo_rotor.components.surrogates.interface) on its three classes: the
new verbs give exactly the numbers of each class's own methods (response surface: ``__call__`` and
``gradient``; strain network: ``predict`` and ``jacobian``; SMT adapter: ``predict`` and
``linearize``), ``predict_derivatives`` agrees with central differences of ``predict_values``, SMT's
training verbs train what the classes' own training does, and bad input is refused."""

from dataclasses import dataclass

import numpy as np
import pytest

from mdo_rotor.components.surrogates import strain_ann as sa
from mdo_rotor.components.surrogates.interface import Surrogate, TrainableSurrogate
from mdo_rotor.components.surrogates.response_surface import QuadraticResponseSurface, fit_response_surface
from mdo_rotor.components.surrogates.smt_adapter import SMTSurrogate
from mdo_rotor.components.surrogates.strain_ann_reference import read_strain_surrogate_reference


@dataclass
class Case:
    surrogate: Surrogate
    points: np.ndarray            # (n, k)
    values: object                # the class's own prediction, as (n, m)
    derivatives: object           # the class's own derivative with respect to input kx, as (n, m)
    step: np.ndarray              # central-difference step per input
    rtol: float
    atol: float


@pytest.fixture(params=["response_surface", "strain_network", "kriging"])
def case(request, response_surface, strain_network, kriging, strain_points):
    rng = np.random.default_rng(7)
    if request.param == "response_surface":
        s = response_surface
        points = s.center + s.half_range * rng.uniform(-1.0, 1.0, (5, 3))
        return Case(s, points, lambda x: s(x)[:, None], lambda x, kx: s.gradient(x)[:, kx:kx + 1],
                    1e-4 * s.half_range, 1e-8, 1e-10)
    if request.param == "strain_network":
        s = strain_network
        return Case(s, strain_points(rng, 5), s.predict, lambda x, kx: s.jacobian(x)[:, :, kx],
                    1e-5 * s.half_range, 1e-5, 1e-6 * np.max(np.abs(s.jacobian(strain_points(rng, 20)))))
    s = kriging
    return Case(s, rng.uniform(0.1, 0.9, (5, 3)), s.predict, lambda x, kx: s.linearize(x)[:, :, kx],
                np.full(3, 1e-3), 1e-5, 1e-6)        # larger step: the kriging is ill-conditioned


def test_predict_values_is_the_class_own_prediction(case):
    values = case.surrogate.predict_values(case.points)
    assert values.shape == (len(case.points), case.surrogate.num_outputs)
    assert np.array_equal(values, case.values(case.points))


def test_predict_derivatives_are_the_class_own_derivatives(case):
    for kx in range(case.surrogate.num_inputs):
        derivatives = case.surrogate.predict_derivatives(case.points, kx)
        assert derivatives.shape == (len(case.points), case.surrogate.num_outputs)
        assert np.array_equal(derivatives, case.derivatives(case.points, kx))
    jacobian = case.surrogate.predict_jacobian(case.points)
    assert jacobian.shape == (len(case.points), case.surrogate.num_outputs, case.surrogate.num_inputs)
    assert np.array_equal(jacobian[:, :, 1], case.derivatives(case.points, 1))


def test_predict_derivatives_agree_with_central_differences(case):
    for kx in range(case.surrogate.num_inputs):
        plus, minus = case.points.copy(), case.points.copy()
        plus[:, kx] += case.step[kx]
        minus[:, kx] -= case.step[kx]
        difference = (case.surrogate.predict_values(plus) - case.surrogate.predict_values(minus)) / (2 * case.step[kx])
        np.testing.assert_allclose(case.surrogate.predict_derivatives(case.points, kx), difference,
                                   rtol=case.rtol, atol=case.atol, err_msg=f"input {kx}")


def test_points_and_input_indices_are_checked(case):
    s, k = case.surrogate, case.surrogate.num_inputs
    with pytest.raises(ValueError, match=rf"shape \(n, {k}\)"):
        s.predict_values(case.points[0])                        # one point must be (1, k)
    with pytest.raises(ValueError, match=rf"shape \(n, {k}\)"):
        s.predict_values(case.points[:, :-1])
    with pytest.raises(ValueError, match="points must be numbers"):
        s.predict_values(np.full((2, k), "x"))
    for kx in (-1, k, 1.0, True):
        with pytest.raises(ValueError, match=r"input index kx must be an integer in \[0, "):
            s.predict_derivatives(case.points, kx)
    assert s.predict_values(case.points[:1]).shape == (1, s.num_outputs)


def test_the_classes_share_the_interface(response_surface, strain_network, kriging):
    assert all(isinstance(s, Surrogate) for s in (response_surface, strain_network, kriging))
    assert isinstance(strain_network, TrainableSurrogate) and isinstance(kriging, TrainableSurrogate)
    assert not isinstance(response_surface, TrainableSurrogate)        # built from coefficients
    assert (response_surface.num_inputs, response_surface.num_outputs) == (3, 1)
    assert (strain_network.num_inputs, strain_network.num_outputs) == (6, 7)
    assert (kriging.num_inputs, kriging.num_outputs) == (3, 2)


def test_response_surface_is_complex_step_safe(response_surface):
    """Complex points stay complex: Im y(x + ih e_k)/h = dy/dx_k to round-off."""
    x = response_surface.center[None, :] + np.array([[0.1, -0.3, 2.0]])
    for kx in range(3):
        shifted = x.astype(complex)
        shifted[0, kx] += 1e-30j
        np.testing.assert_allclose(response_surface.predict_values(shifted).imag / 1e-30,
                                   response_surface.predict_derivatives(x, kx), rtol=1e-13)


def test_fitted_response_surface_has_the_interface():
    """Fitted coefficients (fit_response_surface) reproduce a quadratic, and its derivatives."""
    x = np.random.default_rng(3).uniform(-1.0, 1.0, (20, 2))
    y = 1.0 + 2.0 * x[:, 0] - x[:, 1] + 0.5 * x[:, 0] * x[:, 1] + 3.0 * x[:, 1] ** 2
    surface = fit_response_surface(x, y)
    probe = np.array([[0.2, -0.4], [0.7, 0.1]])
    np.testing.assert_allclose(surface.predict_values(probe)[:, 0], 1.0 + 2.0 * probe[:, 0] - probe[:, 1]
                               + 0.5 * probe[:, 0] * probe[:, 1] + 3.0 * probe[:, 1] ** 2, rtol=1e-12)
    np.testing.assert_allclose(surface.predict_derivatives(probe, 1)[:, 0], -1.0 + 0.5 * probe[:, 0]
                               + 6.0 * probe[:, 1], rtol=1e-12)
    assert isinstance(surface, QuadraticResponseSurface)


# Training verbs

def test_smt_training_verbs_train_what_train_x_y_trains(kriging, smooth_pair_function):
    x = np.random.default_rng(0).random((30, 3))
    direct = SMTSurrogate("KRG")
    direct.train(x, smooth_pair_function(x))
    probe = np.random.default_rng(1).random((4, 3))
    assert np.array_equal(direct.predict(probe), kriging.predict_values(probe))
    with pytest.raises(ValueError, match="no training values"):
        SMTSurrogate("KRG").train()
    with pytest.raises(ValueError, match="both x and y, or neither"):
        SMTSurrogate("KRG").train(x)
    untrained = SMTSurrogate("KRG")
    assert not untrained.is_trained and untrained.num_inputs is None and untrained.num_outputs is None
    with pytest.raises(RuntimeError, match="not been trained"):
        untrained.predict_values(probe)


def test_strain_network_training_verbs_train_what_fit_trains(strain_network, strain_points):
    lower, upper = sa.thesis_load_ranges()
    loads = sa.training_loads(lower, upper, num_lhs=40, seed=3)
    maxima, gradients = sa.exact_max_strains(sa.schank2008_rsta69_section(), loads)
    twin = sa.StrainANN(lower, upper, hidden_nodes=4, num_iterations=40)
    twin.set_training_values(loads, maxima)
    for kx in range(6):
        twin.set_training_derivatives(loads, gradients[:, :, kx], kx)
    twin.train()
    probe = strain_points(np.random.default_rng(2), 3)
    assert np.array_equal(twin.predict_values(probe), strain_network.predict_values(probe))

    ann = sa.StrainANN(lower, upper, hidden_nodes=4, num_iterations=40)
    with pytest.raises(ValueError, match="no training values"):
        ann.train()
    with pytest.raises(ValueError, match="before set_training_derivatives"):
        ann.set_training_derivatives(loads, gradients[:, :, 0], 0)
    with pytest.raises(ValueError, match=r"training maxima must have shape \(84, 7\)"):
        ann.set_training_values(loads, maxima[:, :6])
    ann.set_training_values(loads, maxima)
    ann.set_training_derivatives(loads, gradients[:, :, 0], 0)
    with pytest.raises(ValueError, match="training loads of set_training_values"):
        ann.set_training_derivatives(loads[::-1], gradients[:, :, 1], 1)
    with pytest.raises(ValueError, match="derivatives must have shape"):
        ann.set_training_derivatives(loads, gradients[:, :6, 1], 1)
    with pytest.raises(ValueError, match="'chordwise_shear'"):
        ann.train()                                              # gradient_weight 1 needs all six columns


def test_strain_network_interface_keeps_the_range_policy(strain_network):
    lower, upper = sa.thesis_load_ranges()
    loads = (0.5 * (lower + upper))[None, :].copy()
    loads[0, 3] = 2.0 * upper[3]                                 # twice the largest torque
    with pytest.warns(sa.StrainSurrogateRangeWarning, match="'torque'"):
        strain_network.predict_values(loads)
    with pytest.raises(ValueError, match="'torque'"):
        strain_network.predict_derivatives(loads, 3, out_of_range="raise")


# The thesis' numbers come from the data file

def test_thesis_numbers_are_read_from_the_cited_data_file():
    reference = read_strain_surrogate_reference(sa.LOAD_NAMES, sa.RESPONSES)
    assert any("Schank" in source and "Table 16" in source for source in reference.sources)
    assert "load_units" in reference.assumptions
    assert sa.THESIS_LOAD_RANGES == reference.load_ranges and list(reference.load_ranges) == list(sa.LOAD_NAMES)
    assert sa.THESIS_TABLE_16 == reference.table_16 and sa.THESIS_HIDDEN_NODES == reference.hidden_nodes
    assert (sa.THESIS_CCD_CASES, sa.THESIS_LHS_CASES, sa.THESIS_VALIDATION_CASES) == (
        reference.ccd_cases, reference.lhs_cases, reference.validation_cases)
    assert (sa.THESIS_TEXT_VON_MISES_FIT_STD, sa.THESIS_VON_MISES_BAND) == (
        reference.text_von_mises_fit_std, reference.von_mises_band)
    assert sa.ccd_loads(*sa.thesis_load_ranges()).shape == (reference.ccd_cases, 6)
    with pytest.raises(ValueError, match="must name exactly"):
        read_strain_surrogate_reference(sa.LOAD_NAMES[:5], sa.RESPONSES)
