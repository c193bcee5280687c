"""Quantities in definition files: the three written forms and known conversion factors.

Exact factors: NIST Special Publication 811 (2008), Appendix B (foot 0.3048 m, inch 0.0254 m,
pound-mass 0.45359237 kg, pound-force 4.4482216152605 N, knot 1852/3600 m/s, psi 6894.757 Pa,
slug 14.59390 kg).
"""

import math

import pytest

from mdo_rotor.specs.errors import DefinitionError
from mdo_rotor.specs.reader import parse_quantity


def convert(raw, units, radius=None):
    def fail(reason):
        return DefinitionError("test", "field", reason)

    return parse_quantity(raw, units, fail, radius)


@pytest.mark.parametrize(
    "raw, units, expected",
    [
        ({"value": 1.0, "units": "ft"}, "m", 0.3048),
        ({"value": 1.0, "units": "inch"}, "m", 0.0254),
        ({"value": 1.0, "units": "in"}, "m", 0.0254),               # alias
        ({"value": 1.0, "units": "lbm"}, "kg", 0.45359237),
        ({"value": 1.0, "units": "lbf"}, "N", 4.4482216152605),
        ({"value": 1.0, "units": "slug"}, "kg", 14.59390),
        ({"value": 1.0, "units": "kt"}, "m/s", 1852.0 / 3600.0),     # alias: knot, not kilotonne
        ({"value": 1.0, "units": "kn"}, "m/s", 1852.0 / 3600.0),
        ({"value": 1.0, "units": "psi"}, "Pa", 6894.757),
        ({"value": 1.0, "units": "rpm"}, "rad/s", 2.0 * math.pi / 60.0),
        ({"value": 180.0, "units": "deg"}, "rad", math.pi),
        ({"value": 1.0, "units": "slug/ft**3"}, "kg/m**3", 14.59390 / 0.3048**3),
        ({"value": 1.0, "units": "lbf*ft**2"}, "N*m**2", 4.4482216152605 * 0.3048**2),
        ({"value": 1.0, "units": "GPa"}, "Pa", 1.0e9),
        ("4.685 ft", "m", 4.685 * 0.3048),
        ("639.5 rpm", "rad/s", 639.5 * 2.0 * math.pi / 60.0),
        (4.685, "m", 4.685),                                          # plain numbers are SI
        (2, None, 2.0),
    ],
)
def test_conversion_factors(raw, units, expected):
    assert convert(raw, units) == pytest.approx(expected, rel=1e-6)


def test_fraction_of_radius():
    assert convert({"value": 0.22, "units": "R"}, "m", radius=2.0) == pytest.approx(0.44)
    with pytest.raises(DefinitionError, match="only for lengths on a rotor"):
        convert({"value": 0.22, "units": "R"}, "m")


@pytest.mark.parametrize(
    "raw, units, message",
    [
        ({"value": 1.0, "units": "fot"}, "m", "unknown units 'fot'"),
        ({"value": 1.0, "units": "kg"}, "N", "not compatible with force"),
        ({"value": 1.0, "units": "m"}, None, "dimensionless"),
        ({"value": "x", "units": "m"}, "m", "must be a number"),
        ({"valu": 1.0, "units": "m"}, "m", "exactly the fields 'value' and 'units'"),
        ([1.0], "m", "expected a number"),
        (True, "m", "expected a number"),
        ("four ft", "m", "expected a number followed by units"),
    ],
)
def test_bad_quantities_explain_the_problem(raw, units, message):
    with pytest.raises(DefinitionError, match=message):
        convert(raw, units)


@pytest.mark.parametrize(
    "units, message",
    [
        ("ft ft", "'ft' and 'ft' must be joined by '*' or '/'"),
        ("GPa GPa", "'GPa' and 'GPa' must be joined"),
        ("m/0", "the factor 0 must be a positive finite number"),
        ("m+m", "'+' has no place after 'm'"),
        ("m[0]", "the character '[' has no place"),
        ("m**m", "the exponent after '**' must be a whole number"),
        ("m**0.5", "the exponent after '**' must be a whole number"),
        ("m**99", "beyond +-12"),
        ("", "the unit text is empty"),
        ("   ", "the unit text is empty"),
        ("m if m else m", "'m' and 'if' must be joined"),
        ("(ft", "a '(' is not closed"),
        ("ft*", "the expression ends"),
        ("1e999*m", "positive finite number"),
        ("(" * 12 + "m" + ")" * 12, "nested more than"),
        ("m" * 200, "longer than"),
        ("__import__", "unknown units '__import__'"),
        ("lambda", "unknown units 'lambda'"),
        ("fet*s", "'fet' is not a known unit"),
    ],
)
def test_malformed_unit_expressions_are_definition_errors(units, message):
    """The unit grammar (specs/unit_expressions.py) rejects text before OpenMDAO evaluates it."""
    with pytest.raises(DefinitionError) as caught:
        convert({"value": 4.94, "units": units}, "m")
    assert message in caught.value.reason
    assert caught.value.reason.count("\n") == 0


@pytest.mark.parametrize(
    "units, expected",
    [
        ("m**(-1)*m**2", 1.0),                       # exponents signed and parenthesized
        ("1000*mm", 1.0),                            # numeric factors
        ("(ft*lbf)/((lbf))", 0.3048),                # nested parentheses
        ("ft / s * s", 0.3048),                      # spaces between tokens
    ],
)
def test_unit_grammar_accepts_what_it_documents(units, expected):
    assert convert({"value": 1.0, "units": units}, "m") == pytest.approx(expected, rel=1e-12)


def test_number_and_units_string_uses_the_same_grammar():
    with pytest.raises(DefinitionError, match="'ft' and 'ft' must be joined"):
        convert("16.2 ft ft", "m")


def test_reference_scales_of_a_nondimensional_blade():
    """Seed 002, Table 1: m0 = 6.46 kg/m, Omega R = 198.12 m/s, R = 4.94 m give m0 Omega^2 R^4 =
    6.1879e6 N m^2 and m0 Omega^2 R^2 = 253,565 N; a blade given in SI has no m0 unless one is
    passed."""
    from mdo_rotor.specs import load

    scales = load("murugan2005_rotor").reference_scales()
    assert scales["mass_per_length"] == 6.46
    assert scales["stiffness"] == pytest.approx(6.46 * 198.12**2 * 4.94**2, rel=1e-14)
    assert scales["stiffness"] == pytest.approx(6.1879e6, rel=1e-4)
    assert scales["force"] == pytest.approx(253_565.0, rel=1e-5)
    assert scales["moment"] == pytest.approx(253_565.0 * 4.94, rel=1e-5)
    heli = load("schank2008_helicopter_main_rotor")
    with pytest.raises(ValueError, match="no reference mass per length"):
        heli.reference_scales()
    assert heli.reference_scales(2.0)["force"] == pytest.approx(2.0 * heli.tip_speed**2, rel=1e-12)
