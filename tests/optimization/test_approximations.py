"""Approximations of sequential approximate optimization against closed forms: the two-point
exponential approximation (seed 001, Eqs. 32-33; Fadel, Riley & Barthelemy, Structural
Optimization 2, 1990), its linear and reciprocal limits and the conservative choice."""

import numpy as np
import pytest

from mdo_rotor.optimization import approximations


def monomial(c, q):
    """F = c x^q, its gradient."""
    return (lambda x: c * x**q), (lambda x: c * q * x ** (q - 1.0))


@pytest.mark.parametrize("q", [-1.0, -0.6, -0.25, 0.3, 0.75, 1.0])
@pytest.mark.parametrize("x_previous, x0", [(2.0, 1.5), (0.5, 0.8), (3.0, 2.0)])
def test_two_point_exponential_is_exact_for_monomials(q, x_previous, x0):
    """Fadel, Riley & Barthelemy (1990): Eq. 33 recovers p = q from the gradients of c x^q at two
    points (their ratio is (x1/x0)^(q-1)), and Eq. 32 with p = q is then c x^q, value and
    gradient, for any x > 0 (here from 0.1 x0 to 10 x0), for every q within the exponent bounds
    [-1, 1] of seed 001 (the done-when criterion of the driver)."""
    f, df = monomial(2.5, q)
    approx = approximations.two_point_exponential([x0], [f(x0)], [[df(x0)]], [x_previous], [[df(x_previous)]])
    assert approx.exponents[0, 0] == pytest.approx(q, abs=1e-12)
    for x in x0 * np.geomspace(0.1, 10.0, 9):
        assert approx([x])[0] == pytest.approx(f(x), rel=1e-12)
        assert approx.gradient([x])[0, 0] == pytest.approx(df(x), rel=1e-12)


def test_constant_term_is_exact():
    """q = 0 (F = c x^0): the gradient is zero, a singular point of Eq. 33, so the term is
    linear, with zero slope: F~ = F, exactly."""
    approx = approximations.two_point_exponential([1.5], [2.5], [[0.0]], [2.0], [[0.0]])
    assert approx.is_linear
    assert approx([0.3])[0] == 2.5 and approx([7.0])[0] == 2.5


def test_monomials_on_a_negative_variable():
    """F = c (-x)^q for x < 0 (a design variable of negative values keeps its sign within the
    move limits): x / x0 > 0, and Eq. 33 recovers q as for positive variables."""
    c, q = 1.7, -0.4
    f = lambda x: c * (-x) ** q                                                    # noqa: E731
    df = lambda x: -c * q * (-x) ** (q - 1.0)                                      # noqa: E731
    x1, x0 = -2.0, -1.2
    approx = approximations.two_point_exponential([x0], [f(x0)], [[df(x0)]], [x1], [[df(x1)]])
    assert approx.exponents[0, 0] == pytest.approx(q, abs=1e-12)
    for x in (-0.3, -1.0, -4.0):
        assert approx([x])[0] == pytest.approx(f(x), rel=1e-12)


@pytest.mark.parametrize("kind", ["linear", "exponential"])
def test_linear_functions_are_approximated_exactly(kind):
    """F = a + b . x for two functions of three variables: the linear series (Eqs. 17-18) is F
    itself; the two-point exponents of a linear function (gradient ratio 1) are 1, so Eq. 32 is
    the linear series too. Exact at designs far from x0, including sign changes (linear terms
    need no ratio x/x0)."""
    a, b = np.array([1.0, -2.0]), np.array([[0.5, -1.5, 2.0], [3.0, 0.0, -0.25]])
    f = lambda x: a + b @ x                                                        # noqa: E731
    x1, x0 = np.array([2.0, 1.0, 0.5]), np.array([1.0, 3.0, 2.0])
    approx = approximations.build(kind, x0, f(x0), b, x1, b.copy())
    assert approx.is_linear
    for x in (np.array([-4.0, 0.0, 9.0]), np.array([10.0, -3.0, 0.1])):
        assert approx(x) == pytest.approx(f(x), rel=1e-14, abs=1e-14)
        assert approx.gradient(x) == pytest.approx(b, rel=1e-14)


def test_exponents_outside_the_bounds_are_not_exact():
    """Outside the bounds the clipped term is only an approximation: x^2 gets p = 1 (the
    linear series, F0 + 2 x0 (x - x0)), below x^2 by (x - x0)^2."""
    f, df = monomial(1.0, 2.0)
    x1, x0, x = 1.0, 2.0, 3.0
    approx = approximations.two_point_exponential([x0], [f(x0)], [[df(x0)]], [x1], [[df(x1)]])
    assert approx.exponents[0, 0] == 1.0
    assert f(x) - approx([x])[0] == pytest.approx((x - x0) ** 2, rel=1e-14)


def test_two_point_exponential_is_exact_for_separable_sums_of_monomials():
    """F = a + sum_n c_n x_n^q_n is separable, so Eq. 32 is exact term by term (q_n in [-1, 1]),
    here with a negative variable (|x|^q: the ratio x/x0 stays positive)."""
    c, q, a = np.array([1.5, -0.7, 2.0]), np.array([-1.0, 0.5, 0.8]), 4.0
    f = lambda x: a + np.sum(c * np.abs(x) ** q)                                   # noqa: E731
    df = lambda x: c * q * np.abs(x) ** (q - 1.0) * np.sign(x)                     # noqa: E731
    x1, x0, x = np.array([1.0, 2.0, -1.5]), np.array([1.4, 2.5, -1.2]), np.array([0.8, 3.1, -0.9])
    approx = approximations.two_point_exponential(x0, [f(x0)], df(x0)[None, :], x1, df(x1)[None, :])
    assert approx.exponents[0] == pytest.approx(q, abs=1e-12)
    assert approx(x)[0] == pytest.approx(f(x), rel=1e-12)


def test_exponents_outside_the_bounds_are_clipped():
    """Seed 001, text after Eq. 33: p > 1 is set to 1 (the linear series), p < -1 to -1 (the
    reciprocal one)."""
    x1, x0 = np.array([1.0, 1.0]), np.array([2.0, 2.0])
    g1 = np.array([[2.0 * 1.0, -2.0 * 1.0**-3]])        # gradients of x^2 and x^-2 at x1
    g0 = np.array([[2.0 * 2.0, -2.0 * 2.0**-3]])
    assert approximations.two_point_exponents(x0, g0, x1, g1)[0] == pytest.approx([1.0, -1.0])
    assert approximations.two_point_exponents(x0, g0, x1, g1, bounds=(-3.0, 3.0))[0] == pytest.approx([2.0, -2.0])


def test_singular_points_fall_back_to_linear():
    """Seed 001, text after Eq. 33: at singular points (gradient ratio <= 0 or zero gradient,
    phi_1 = phi_0, phi_1/phi_0 <= 0) the linear Taylor series is used; also without a previous
    design (the first cycle)."""
    x0 = np.array([1.0, 2.0, 3.0, 1.0, 4.0])
    x1 = np.array([2.0, 2.0, 1.0, -1.0, 2.0])             # ok, equal, ok, opposite sign, ok
    g0 = np.array([[1.0, 1.0, 1.0, 1.0, 0.0]])
    g1 = np.array([[-1.0, 2.0, 0.0, 1.0, 1.0]])           # sign change, -, zero, -, zero at x0
    assert np.all(approximations.two_point_exponents(x0, g0, x1, g1) == 1.0)
    first = approximations.two_point_exponential(x0, [0.0], g0)
    assert first.is_linear


@pytest.mark.parametrize("p, x", [(1.0, 1.7), (-1.0, 1.7), (1.0, 0.4), (-1.0, 0.4)])
def test_limits_p_one_and_minus_one(p, x):
    """Eq. 32 with p = 1 is the linear series F0 + g (x - x0) (Eqs. 17-18); with p = -1 the
    reciprocal series F0 + g x0 (x - x0) / x (linear in 1/x)."""
    x0, f0, g = 1.2, 3.0, -0.8
    exponential = approximations.SeparableApproximation(np.array([x0]), np.array([f0]), np.array([[g]]),
                                                        np.array([[p]]))
    expected = f0 + g * (x - x0) if p == 1.0 else f0 + g * x0 * (x - x0) / x
    assert exponential([x])[0] == pytest.approx(expected, rel=1e-14)
    if p == 1.0:
        assert approximations.linear([x0], [f0], [[g]])([x])[0] == pytest.approx(expected, rel=1e-14)
    else:
        assert approximations.reciprocal([x0], [f0], [[g]])([x])[0] == pytest.approx(expected, rel=1e-14)


def test_reciprocal_is_exact_for_inverse_functions():
    """F = a + sum_n c_n / x_n is linear in 1/x_n, so the reciprocal series is exact (the
    stress of a statically determinate truss member, Schmit & Farshi's reason for it)."""
    c = np.array([3.0, -2.0])
    f = lambda x: 1.0 + np.sum(c / x)                                              # noqa: E731
    x0, x = np.array([1.0, 2.0]), np.array([1.7, 0.6])
    approx = approximations.reciprocal(x0, [f(x0)], (-c / x0**2)[None, :])
    assert approx(x)[0] == pytest.approx(f(x), rel=1e-14)


def test_conservative_takes_the_larger_term():
    """Starnes & Haftka (J. Aircraft 16(8), 1979): per term, the reciprocal form where
    x0_n dF/dx_n < 0, the linear one elsewhere, which is the larger of the two (their difference
    is -g (x - x0)^2 / x), so the approximation is never below either series."""
    rng = np.random.default_rng(0)
    x0 = rng.uniform(0.5, 2.0, 4)
    g = np.array([[1.0, -2.0, 0.5, -0.3]])
    conservative = approximations.conservative(x0, [1.0], g)
    assert conservative.exponents[0] == pytest.approx([1.0, -1.0, 1.0, -1.0])
    linear, reciprocal = approximations.linear(x0, [1.0], g), approximations.reciprocal(x0, [1.0], g)
    for _ in range(20):
        x = x0 * rng.uniform(0.5, 1.8, 4)
        assert conservative(x)[0] >= max(linear(x)[0], reciprocal(x)[0]) - 1e-12


def test_logarithmic_limit_at_zero_exponent():
    """F = ln x has gradient ratio x0/x1, so Eq. 33 gives p = 0, where Eq. 32's limit is
    F0 + x0 g ln(x/x0) = ln x exactly."""
    x1, x0, x = 2.0, 3.0, 5.0
    approx = approximations.two_point_exponential([x0], [np.log(x0)], [[1.0 / x0]], [x1], [[1.0 / x1]])
    assert approx.exponents[0, 0] == pytest.approx(0.0, abs=1e-14)
    assert approx([x])[0] == pytest.approx(np.log(x), rel=1e-12)


def test_values_and_gradients_match_at_the_expansion_point():
    """Every form of Eq. 32 reproduces F(x0) and dF/dx(x0), and its gradient is the derivative
    of its value (central differences)."""
    rng = np.random.default_rng(1)
    x0 = rng.uniform(0.5, 2.0, 3)
    values, grads = rng.normal(size=2), rng.normal(size=(2, 3))
    approx = approximations.SeparableApproximation(x0, values, grads, rng.uniform(-1, 1, (2, 3)))
    assert approx(x0) == pytest.approx(values, rel=1e-14)
    assert approx.gradient(x0) == pytest.approx(grads, rel=1e-14)
    x, h = x0 * 1.3, 1e-6
    fd = np.column_stack([(approx(x + h * e) - approx(x - h * e)) / (2 * h) for e in np.eye(3)])
    assert approx.gradient(x) == pytest.approx(fd, rel=1e-7, abs=1e-9)


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="gradients of shape"):
        approximations.linear([1.0, 2.0], [0.0], [[1.0]])
    with pytest.raises(ValueError, match="non-finite"):
        approximations.linear([1.0], [np.nan], [[1.0]])
    with pytest.raises(ValueError, match="p_min must not exceed p_max"):
        approximations.two_point_exponents([1.0], [[1.0]], [2.0], [[2.0]], bounds=(1.0, -1.0))
    with pytest.raises(ValueError, match="must be finite"):
        approximations.exponent_bounds((-np.inf, 1.0))
    with pytest.raises(ValueError, match="do not match the current design"):
        approximations.two_point_exponents([1.0, 2.0], [[1.0, 1.0]], [2.0], [[2.0]])
    with pytest.raises(ValueError, match="design vector of shape"):
        approximations.linear([1.0], [0.0], [[1.0]])([1.0, 2.0])
    with pytest.raises(ValueError, match="unknown approximation 'quadratic'"):
        approximations.build("quadratic", [1.0], [0.0], [[1.0]])
    with pytest.raises(ValueError, match="needs x0 != 0"):
        approximations.SeparableApproximation(np.zeros(1), np.zeros(1), np.ones((1, 1)), -np.ones((1, 1)))
    approx = approximations.reciprocal([1.0], [0.0], [[1.0]])
    with pytest.raises(ValueError, match="x/x0 <= 0"):
        approx([-1.0])
