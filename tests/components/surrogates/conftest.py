"""One trained surrogate of each kind of the surrogate interface, small enough to build in about a
second: a quadratic response surface with a vector input (published-style coefficients), a
strain network trained on exact section maxima, and an SMT kriging model of two outputs."""

import numpy as np
import pytest

from mdo_rotor.components.surrogates import strain_ann as sa
from mdo_rotor.components.surrogates.response_surface import QuadraticResponseSurface
from mdo_rotor.components.surrogates.smt_adapter import SMTSurrogate


@pytest.fixture(scope="session")
def response_surface():
    """y(a[0], a[1], b): 10 quadratic coefficients in coded variables, inputs in m and s."""
    coefficients = np.random.default_rng(5).normal(size=10)
    return QuadraticResponseSurface(coefficients, [("a", 2), "b"], center=[1.0, -2.0, 30.0],
                                    half_range=[0.5, 2.0, 10.0], name="f", input_units={"a": "m", "b": "s"},
                                    units="N")


@pytest.fixture(scope="session")
def strain_network():
    """Networks of 4 hidden nodes, 40 iterations, on the CCD and 40 LHS cases of Table 15's box."""
    lower, upper = sa.thesis_load_ranges()
    loads = sa.training_loads(lower, upper, num_lhs=40, seed=3)
    maxima, gradients = sa.exact_max_strains(sa.schank2008_rsta69_section(), loads)
    return sa.StrainANN(lower, upper, hidden_nodes=4, num_iterations=40).fit(loads, maxima, gradients)


def smooth_pair(x):
    """Two smooth responses (n, 2) of three inputs (n, 3) on [0, 1]^3."""
    return np.column_stack([np.sin(3.0 * x[:, 0]) + x[:, 1] * x[:, 2], np.exp(x[:, 0] - x[:, 2]) + x[:, 1] ** 2])


@pytest.fixture(scope="session")
def kriging():
    """SMT kriging (KRG) of ``smooth_pair`` on 30 random points of [0, 1]^3."""
    x = np.random.default_rng(0).random((30, 3))
    surrogate = SMTSurrogate("KRG")
    surrogate.set_training_values(x, smooth_pair(x))
    surrogate.train()
    return surrogate


@pytest.fixture(scope="session")
def strain_points():
    """``strain_points(rng, n)``: loads (n, 6) well inside the network's training box."""
    lower, upper = sa.thesis_load_ranges()

    def points(rng, num_points, inside=0.8):
        return 0.5 * (lower + upper) + inside * 0.5 * (upper - lower) * rng.uniform(-1.0, 1.0, (num_points, 6))

    return points


@pytest.fixture(scope="session")
def smooth_pair_function():
    """The function ``smooth_pair`` the kriging fixture was trained on."""
    return smooth_pair
