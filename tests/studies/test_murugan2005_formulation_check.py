"""Formulation check of Murugan & Ganguli (2005) (studies.murugan_ganguli_2005.formulation_check): the printed
response surfaces Eqs. (15)-(21) re-optimised, against Table 5, the unconstrained optimum of the text and Table 2.

Published values: S. Murugan and R. Ganguli, J. Aircraft 42(4), 2005 (seed 002), Tables 2 and 5 and the text
of the stability section; derived checks from the seed 002 digest, sections 5.1, 5.2 and 8."""

import json

import numpy as np
import pytest


@pytest.fixture(scope="module")
def check(study_module):
    return study_module("murugan_ganguli_2005", "formulation_check")


@pytest.fixture(scope="module")
def stability(check):
    return check.stability_check(num_starts=8, seed=0)


def case(stability, label):
    return next(result for result in stability["cases"] if result["case"] == label)


def eq15_by_hand(x1, x2, x3, x4):
    """Eq. (15) written out term by term as printed (independent of the module's coefficient ordering)."""
    return (0.2094 - 0.2498 * x1 + 0.1526 * x2 - 0.0912 * x3 - 0.3304 * x4
            - 0.2595 * x1 * x2 + 0.1511 * x1 * x3 + 0.3460 * x1 * x4
            - 0.2440 * x2 * x3 - 0.2447 * x2 * x4 + 0.1750 * x3 * x4
            + 0.0858 * x1**2 + 0.0766 * x2**2 + 0.0880 * x3**2 + 0.0904 * x4**2)


def eq21_by_hand(x1, x2, x3, x4):
    """Eq. (21) (J_d2, stability space) written out term by term as printed."""
    return (0.6657 - 0.0568 * x1 - 0.0159 * x2 + 0.0004 * x3 + 0.0031 * x4
            + 0.0184 * x1 * x2 + 0.0233 * x1 * x3 + 0.0096 * x1 * x4
            - 0.0018 * x2 * x3 + 0.0515 * x2 * x4 + 0.0114 * x3 * x4
            - 0.0002 * x1**2 + 0.0048 * x2**2 - 0.0065 * x3**2 - 0.0422 * x4**2)


def test_coefficient_order_matches_the_printed_polynomials(check):
    """The module's surfaces (QuadraticResponseSurface order) equal Eqs. (15) and (21) written out by hand at
    random coded points, so the term ordering b12, b13, b14, b23, b24, b34 is the printed one."""
    rng = np.random.default_rng(3)
    vibration = check.printed_surfaces("vibration")
    stability = check.printed_surfaces("stability")
    for coded in rng.uniform(-2.0, 2.0, (5, 4)):
        assert vibration["J_v"](vibration["J_v"].physical(coded)) == pytest.approx(eq15_by_hand(*coded), abs=1e-13)
        assert stability["J_d2"](stability["J_d2"].physical(coded)) == pytest.approx(eq21_by_hand(*coded), abs=1e-13)


def test_unconstrained_optimum_is_the_published_vertex(stability):
    """Text of the stability section: "The optimal values are EI_y = 0.0081, EI_z = 0.0335, GJ = 0.0046, and
    m = 0.75", the vertex (-1, 1, -1, -1) of the +-25 % box; Eq. (18) there is 1.2401 summed by hand (digest 002,
    section 8), i.e. +103.3 % predicted by the surface (the paper's analysis-verified value is +125 %)."""
    result = case(stability, "unconstrained")
    np.testing.assert_allclose(result["coded_optimum"], [-1.0, 1.0, -1.0, -1.0], atol=1e-9)
    assert result["comparison"]["all_match"]
    assert result["rs_values"]["J_s"] == pytest.approx(1.2401, abs=1e-10)
    assert result["rs_percent_change"]["J_s"] == pytest.approx(100 * (1.2401 / 0.61 - 1), rel=1e-10)
    assert result["published"]["change_percent"]["lag_damping_percent"] == 125.0


@pytest.mark.parametrize("label, printed", [("c = 10 %", (0.0081, 0.0335, 0.0050, 1.1728)),
                                            ("c = 15 %", (0.0081, 0.0335, 0.0049, 1.1616)),
                                            ("c = 20 %", (0.0081, 0.0335, 0.0048, 1.1508)),
                                            ("c = 25 %", (0.0081, 0.0335, 0.0047, 1.1405))])
def test_constrained_optima_reproduce_table_5(stability, label, printed):
    """Table 5, optimal [EI_y, EI_z, GJ, m] for c = 10-25 %: EI_y, EI_z (at their -25 %/+25 % bounds) and GJ round
    to the printed four decimals; m rounds one unit of the fourth decimal above the printed value in every row
    (1.1729, 1.1617, 1.1509, 1.1406 in the independent SLSQP run of digest 002, section 5.2), so it is checked to
    1.5e-4. J_v and J_d1 are the active
    constraints, each at (1 + c) times its centre value."""
    result = case(stability, label)
    found = [result["optimum"][name] for name in ("EI_flap", "EI_lag", "GJ", "mass")]
    assert [round(value, 4) for value in found[:3]] == pytest.approx(printed[:3], abs=1e-12)
    assert found[3] == pytest.approx(printed[3], abs=1.5e-4)
    assert result["comparison"]["all_within_one_unit"]
    assert result["active_constraints"] == ["J_v", "J_d1"]
    c = result["c"]
    assert result["rs_percent_change"]["J_v"] == pytest.approx(100 * c, abs=1e-5)
    assert result["rs_percent_change"]["J_d1"] == pytest.approx(100 * c, abs=1e-5)
    assert result["rs_percent_change"]["J_d2"] < 100 * c


def test_c5_row_of_table_5_is_not_reproduced(check, stability):
    """Table 5, c = 5 %: printed [0.0081, 0.0335, 0.0051, 1.1847]. With all three constraints of Eq. (22) the
    printed surfaces give EI_y = 0.0089 (interior, not the -25 % bound) and m = 1.1728, all three constraints
    active (digest 002, section 5.2, an independent SLSQP run: coded (-0.719, 1, -0.772, 0.691)). The
    printed point violates g3: Eq. (21) written out by hand there exceeds 1.05 x 0.6657. Without g3 the
    optimum is the printed row to the same one-unit offset in m as the c = 10-25 % rows."""
    result = case(stability, "c = 5 %")
    assert not result["comparison"]["all_match"]
    assert result["optimum"]["EI_flap"] == pytest.approx(0.0089, abs=5e-5)
    np.testing.assert_allclose(result["coded_optimum"], [-0.719, 1.0, -0.772, 0.691], atol=5e-4)
    assert result["optimum"]["mass"] == pytest.approx(1.1728, abs=1e-4)
    assert abs(result["comparison"]["variables"]["mass"]["printed_units_off"]) > 100
    assert sorted(result["active_constraints"]) == ["J_d1", "J_d2", "J_v"]
    printed_coded = [-1.0, 1.0, (0.0051 - 0.00615) / 0.0015375, (1.1847 - 1.0) / 0.25]
    assert eq21_by_hand(*printed_coded) > 1.05 * 0.6657
    assert result["rs_at_published_optimum"]["rs_values"]["J_d2"] == pytest.approx(eq21_by_hand(*printed_coded),
                                                                                    abs=1e-13)
    alternative = stability["alternatives"][0]
    assert alternative["constrained_responses"] == ["J_v", "J_d1"]
    assert alternative["comparison"]["all_within_one_unit"]
    assert [round(alternative["optimum"][name], 4) for name in ("EI_flap", "EI_lag", "GJ")] == \
        pytest.approx([0.0081, 0.0335, 0.0051], abs=1e-12)


def test_stability_check_is_json_serialisable_and_summarises(stability):
    text = json.dumps(stability)
    assert "c = 25 %" in text
    assert stability["matches"]["unconstrained"] and not stability["matches"]["c = 5 %"]
    assert not stability["within_one_unit"]["c = 5 %"]
    assert all(stability["within_one_unit"][f"c = {c} %"] for c in (10, 15, 20, 25))


def test_eq15_at_the_table_2_optimum_is_negative_and_indefinite(check):
    """Table 2 optimum [0.0062, 0.0134, 0.0033, 1.0999], coded with the vibration coding (text after Eq. 17):
    (-1.7037, -2, -1.8537, 1.998). Eq. (15) by hand there is about -1.10 (digest 002, section 5.1: -1.11 with the
    printed GJ scale 0.0015), impossible for a sum of load norms. The Hessian of Eq. (15) has eigenvalues
    (-0.175, -0.106, 0.075, 0.888) (digest section 5.1): two negative, two positive."""
    result = check.vibration_surface_check(bounds=(2.0,), num_starts=4, seed=0)
    exact = result["at_table_2"]["exact_gj_coding"]
    np.testing.assert_allclose(exact["coded"], [(0.0062 - 0.0108) / 0.0027, -2.0, (0.0033 - 0.00615) / 0.0015375,
                                                (1.0999 - 1.0) / 0.05], rtol=1e-12)
    assert exact["rs_values"]["J_v"] == pytest.approx(eq15_by_hand(*exact["coded"]), abs=1e-13)
    assert exact["rs_values"]["J_v"] == pytest.approx(-1.10, abs=0.01)
    printed = result["at_table_2"]["printed_gj_coding"]
    assert printed["coded"][2] == pytest.approx(-1.9, abs=1e-12)
    assert printed["rs_values"]["J_v"] == pytest.approx(-1.11, abs=0.005)
    assert result["negative_J_v_at_table_2"]
    eigenvalues = result["hessians"]["J_v"]["eigenvalues"]
    np.testing.assert_allclose(eigenvalues, [-0.175, -0.106, 0.075, 0.888], atol=1e-3)
    assert [np.sign(value) for value in eigenvalues] == [-1, -1, 1, 1]
    assert result["hessians"]["J_v"]["definiteness"] == "indefinite"
    # Eqs. (10)-(11) on the printed surfaces in the +-2 box: Eq. (15) falls to -1.2262 at the vertex
    # (-2, -2, -2, 2), summed by hand below (digest section 5.1: -1.23), instead of the paper's -15 %.
    minimum = result["constrained_minima"][0]
    np.testing.assert_allclose(minimum["coded_optimum"], [-2.0, -2.0, -2.0, 2.0], atol=1e-7)
    assert minimum["rs_values"]["J_v"] == pytest.approx(eq15_by_hand(-2.0, -2.0, -2.0, 2.0), abs=1e-9)
    assert eq15_by_hand(-2.0, -2.0, -2.0, 2.0) == pytest.approx(-1.2262, abs=1e-12)
    json.dumps(result)


@pytest.mark.parametrize("call, match", [
    (lambda m: m.optimise_stability(-0.05), "c: expected the allowed fractional growth"),
    (lambda m: m.optimise_stability("5 %"), "c: expected the allowed fractional growth"),
    (lambda m: m.optimise_stability(0.05, constrained_responses=("J_s",)), "constrained_responses"),
    (lambda m: m.optimise_stability(0.05, num_starts=0), "num_starts"),
    (lambda m: m.optimise_stability(0.05, seed=-1), "seed"),
    (lambda m: m.printed_surfaces("hover"), "unknown design space 'hover'"),
    (lambda m: m.printed_surfaces("stability", gj_half_range=0.0), "gj_half_range"),
    (lambda m: m.minimise_vibration_surface(0.0), "bound"),
])
def test_bad_input_is_a_clear_error(check, call, match):
    with pytest.raises(ValueError, match=match):
        call(check)


def test_either_gj_coding_gives_the_same_coded_optimum(check):
    """The text after Eq. 17 prints GJ's half-range as 0.0015, the rounding of 25 % of 0.00615
    (0.0015375): the printed surfaces are functions of the coded x3, so both codings give the same
    coded optimum (c = 10 %: x3 = -0.7667), and with the printed coding GJ is Table 5's 0.0050."""
    exact = check.optimise_stability(0.10, num_starts=4)
    printed = check.optimise_stability(0.10, num_starts=4, gj_half_range=0.0015)
    np.testing.assert_allclose(printed["coded_optimum"], exact["coded_optimum"], atol=1e-6)
    assert printed["optimum"]["GJ"] == pytest.approx(0.0050, abs=5e-7)
    assert printed["rs_at_published_optimum"]["coded"][2] == pytest.approx((0.0050 - 0.00615) / 0.0015, abs=1e-12)
