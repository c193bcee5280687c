"""The ``fraction`` input check (mdo_rotor.utils.checks) and the definiteness of a quadratic response
surface (QuadraticResponseSurface.definiteness).

Definiteness closed forms: with coefficients in the order ``b0, b1..bk, b12, b13, ..., b11, b22, ...``
(``coefficient_names``), Eq. (1) is ``y = b0 + b.z + z'Bz`` with ``B_ii = b_ii`` and ``B_ij = b_ij/2``,
and the Hessian ``2 B / (h h')`` (half-ranges ``h``) has the signs of the eigenvalues of ``B``
(Sylvester's law of inertia: the coding is a congruence). For k = 2, the eigenvalues of
``[[b11, b12/2], [b12/2, b22]]`` are ``(b11 + b22)/2 +- sqrt(((b11 - b22)/2)^2 + b12^2/4)``:

- ``x1^2 + x2^2 + x1 x2``: 1.5 and 0.5, positive definite; its negative, negative definite;
- ``x1^2 - x2^2`` (a saddle): 1 and -1; ``x1 x2``: +-0.5; ``x1^2 + x2^2 + 3 x1 x2``: 2.5 and -0.5,
  indefinite;
- ``x1^2``: 1 and 0; ``-x2^2``: 0 and -1; a plane: 0 and 0, semidefinite.
"""

import numpy as np
import pytest

from mdo_rotor.api import QuadraticResponseSurface, fraction

# -- fraction -------------------------------------------------------------------------------------------


@pytest.mark.parametrize("value, expected", [
    (0, 0.0), (0.0, 0.0), (0.05, 0.05), (1, 1.0), (2.5, 2.5),
    (np.float64(0.25), 0.25), (np.float32(0.5), 0.5), (np.int64(3), 3.0),
])
def test_fraction_passes_non_negative_finite_numbers_as_floats(value, expected):
    result = fraction(value, "growth")
    assert result == expected and type(result) is float


def test_fraction_none_only_with_allow_none():
    assert fraction(None, "growth", allow_none=True) is None
    assert fraction(0.1, "growth", allow_none=True) == 0.1
    with pytest.raises(ValueError, match=r"^growth: expected a non-negative fraction, got None$"):
        fraction(None, "growth")


@pytest.mark.parametrize("value", [-0.01, -1, float("nan"), float("inf"), -float("inf"), np.float64("nan"),
                                   True, False, np.True_, "0.05", [0.05], np.array([0.05]), 0.1 + 0j,
                                   10**400])
def test_fraction_rejects_with_the_label(value):
    with pytest.raises(ValueError, match=r"^allowed growth: expected a non-negative fraction, got "):
        fraction(value, "allowed growth")


def test_fraction_message_says_what_the_number_is_and_mentions_none_when_allowed():
    with pytest.raises(ValueError, match=r"^perturbation: expected the allowed growth, 0\.05 for 5 %, got -0\.5$"):
        fraction(-0.5, "perturbation", what="the allowed growth, 0.05 for 5 %")
    with pytest.raises(ValueError, match=r"^limit: expected a non-negative fraction or None, got 'x'$"):
        fraction("x", "limit", allow_none=True)


# -- definiteness ---------------------------------------------------------------------------------------

def surface(coefficients, half_range=None, inputs=("x1", "x2"), model="quadratic"):
    return QuadraticResponseSurface(coefficients, list(inputs), half_range=half_range, model=model)


def test_coefficient_order_is_intercept_linear_interactions_squares():
    assert surface([0.0] * 6).coefficient_names == ["b0", "b1", "b2", "b12", "b11", "b22"]
    # y = x1^2 + x2^2 + x1 x2: the Hessian [[2, 1], [1, 2]]
    np.testing.assert_array_equal(surface([0, 0, 0, 1, 1, 1]).hessian(), [[2.0, 1.0], [1.0, 2.0]])


@pytest.mark.parametrize("coefficients, expected", [
    ([0, 0, 0, 1, 1, 1], "positive definite"),                   # x1^2 + x2^2 + x1 x2
    ([5, 1, -2, 0, 2, 0.5], "positive definite"),                 # linear terms do not matter
    ([0, 0, 0, -1, -1, -1], "negative definite"),
    ([0, 0, 0, 0, -3, -0.1], "negative definite"),
    ([0, 0, 0, 0, 1, -1], "indefinite"),                          # the saddle x1^2 - x2^2
    ([0, 0, 0, 1, 0, 0], "indefinite"),                           # x1 x2
    ([0, 0, 0, 3, 1, 1], "indefinite"),                           # positive squares, strong interaction
    ([0, 0, 0, 0, 1, 0], "semidefinite"),                         # x1^2 only
    ([0, 0, 0, 0, 0, -1], "semidefinite"),                        # -x2^2 only
    ([1, 2, 3, 0, 0, 0], "semidefinite"),                         # a plane: zero Hessian
], ids=["pd", "pd-linear", "nd", "nd-diagonal", "saddle", "interaction", "indefinite-interaction",
        "semidefinite-x1", "semidefinite-minus-x2", "plane"])
def test_definiteness_by_hand(coefficients, expected):
    assert surface(coefficients).definiteness() == expected


@pytest.mark.parametrize("coefficients, expected", [
    ([0, 0, 0, 1, 1, 1], "positive definite"), ([0, 0, 0, -1, -1, -1], "negative definite"),
    ([0, 0, 0, 0, 1, -1], "indefinite"), ([0, 0, 0, 0, 1, 0], "semidefinite"),
])
def test_definiteness_does_not_depend_on_the_coding(coefficients, expected):
    """Sylvester's law of inertia: coded with half-ranges (2, 0.5) the physical Hessian 2B/(h h') keeps
    the signs of B's eigenvalues."""
    assert surface(coefficients, half_range=[2.0, 0.5]).definiteness() == expected


def test_definiteness_in_three_variables():
    """b0, b1..b3, b12, b13, b23, b11, b22, b33: x1^2 + x2^2 + x3^2 is positive definite; with a x2 x3
    term of 3 (block [[1, 1.5], [1.5, 1]], eigenvalues 2.5 and -0.5) indefinite; x1^2 + x2^2 semidefinite."""
    inputs = ("x1", "x2", "x3")
    assert surface([0, 0, 0, 0, 0, 0, 0, 1, 1, 1], inputs=inputs).definiteness() == "positive definite"
    assert surface([0, 0, 0, 0, 0, 0, 3, 1, 1, 1], inputs=inputs).definiteness() == "indefinite"
    assert surface([0, 0, 0, 0, 0, 0, 0, 1, 1, 0], inputs=inputs).definiteness() == "semidefinite"
    assert surface([0, 0, 0, 0, 0, 0, 0, -1, -2, -3], inputs=inputs).definiteness() == "negative definite"


def test_definiteness_of_truncated_models():
    """A linear model has a zero Hessian (semidefinite); the interaction model x1 x2 is a saddle."""
    assert surface([1, 2, 3], model="linear").definiteness() == "semidefinite"
    assert surface([0, 0, 0, 1], model="interaction").definiteness() == "indefinite"


def test_perfect_square_is_semidefinite_in_coded_variables():
    """(x1 + x2)^2 = x1^2 + 2 x1 x2 + x2^2: B = [[1, 1], [1, 1]], eigenvalues 2 and exactly 0."""
    assert surface([0, 0, 0, 2, 1, 1]).definiteness() == "semidefinite"


def test_perfect_square_is_semidefinite_whatever_the_coding():
    """The same (z1 + z2)^2 coded with half-ranges (3, 0.7): still rank one, so semidefinite."""
    assert surface([0, 0, 0, 2, 1, 1], half_range=[3.0, 0.7]).definiteness() == "semidefinite"
