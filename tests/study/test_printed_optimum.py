"""reoptimize_printed_surfaces (mdo_rotor.study.printed_optimum): a paper's printed surfaces
re-optimized against closed-form optima, and compared digit by digit with a printed design.

The surfaces are in physical variables p = c + h z (centre c, half-range h), coded z:

    y(z) = 1 - (z1 - 0.5)^2 - (z2 + 0.25)^2      maximum 1 at z = (0.5, -0.25)
    g(z) = z1                                    with g <= 0.2 active, the maximum moves to z1 = 0.2

so the printed optimum is p = c + h z, and y's percent change from its intercept y(0) = 0.9375 is
100 (1/0.9375 - 1) = 6.667 %.
"""

import numpy as np
import pytest

from mdo_rotor.api import CodedDesignSpace, QuadraticResponseSurface, reoptimize_printed_surfaces

CENTER, HALF_RANGE = (0.01, 2.0), (0.0025, 0.5)
SPACE = CodedDesignSpace(("a", "b"), CENTER, HALF_RANGE, bound=1.0, name="printed")
# b0, b1, b2, b12, b11, b22 of 1 - (z1 - 0.5)^2 - (z2 + 0.25)^2 = 0.6875 + z1 - 0.5 z2 - z1^2 - z2^2
Y = QuadraticResponseSurface([0.6875, 1.0, -0.5, 0.0, -1.0, -1.0], ["a", "b"], CENTER, HALF_RANGE, name="y")
G = QuadraticResponseSurface([0.0, 1.0, 0.0, 0.0, 0.0, 0.0], ["a", "b"], CENTER, HALF_RANGE, name="g")


def physical(z):
    return np.array(CENTER) + np.array(HALF_RANGE) * np.array(z)


def test_unconstrained_maximum_and_printed_agreement():
    printed = [f"{value:.5f}" for value in physical([0.5, -0.25])]          # "0.01125", "1.87500"
    result = reoptimize_printed_surfaces({"y": Y, "g": G}, "y", SPACE, names=["EI", "m"], maximize=True,
                                         printed=printed, num_starts=4)
    assert result["coded_optimum"] == pytest.approx([0.5, -0.25], abs=1e-6)
    assert list(result["optimum"]) == ["EI", "m"]
    assert result["rs_values"]["y"] == pytest.approx(1.0, abs=1e-10)
    assert result["rs_percent_change"]["y"] == pytest.approx(100 * (1 / 0.6875 - 1), rel=1e-8)
    assert result["comparison"]["all_match"] and result["active_constraints"] == []
    assert result["at_coded_bounds"] == [False, False]
    at_printed = result["rs_at_published_optimum"]
    assert at_printed["coded"] == pytest.approx([0.5, -0.25], abs=1e-12)
    assert at_printed["rs_values"]["y"] == pytest.approx(1.0, abs=1e-12)


def test_active_limit_moves_the_optimum_and_is_reported():
    result = reoptimize_printed_surfaces({"y": Y, "g": G}, "y", SPACE, names=["EI", "m"], maximize=True,
                                         limits={"g": 0.2}, num_starts=4)
    assert result["coded_optimum"] == pytest.approx([0.2, -0.25], abs=1e-6)
    assert result["active_constraints"] == ["g"] and "comparison" not in result


def test_a_printed_design_that_is_not_the_optimum_does_not_match():
    result = reoptimize_printed_surfaces({"y": Y}, "y", SPACE, names=["EI", "m"], maximize=True,
                                         printed=["0.0100", "2.000"], num_starts=2)
    assert not result["comparison"]["all_match"]


def test_an_infeasible_printed_problem_is_an_error():
    with pytest.raises(RuntimeError, match="no SLSQP start reached a feasible point for y"):
        reoptimize_printed_surfaces({"y": Y, "g": G}, "y", SPACE, names=["EI", "m"], maximize=True,
                                    limits={"g": -2.0}, num_starts=2)
