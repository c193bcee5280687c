"""A given box beam in the laminate design model (Murugan & Ganguli, J. Aircraft 42(4), 2005, Eqs. 23
and 25): evaluate_laminate_design, LaminateDesign.evaluation, group_counts and ply_counts.

Closed forms:

- wall mass per length ``rho [b h - (b - 2t)(h - 2t)]``, ``t`` = plies per wall x ply thickness,
  ``rho`` the ply density;
- non-structural mass = target mass per length - wall mass;
- relative errors ``(S - S_target)/S_target`` and Eq. (23) ``J = sum of their squares``;
- all-0 deg walls (every ply along the beam): on the mid-line (``b_m = b - t``, ``h_m = h - t``)
  ``EI_flap = E1 t [2 b_m (h_m/2)^2 + 2 h_m^3/12]``, ``EI_lag`` with b and h exchanged, and
  Bredt-Batho ``GJ = 4 (b_m h_m)^2 G12 t / (2 (b_m + h_m))``;
- Eq. (25) wall ``[0, (+-theta_2), ..., (+-theta_7)]_s`` of n = 6 groups: 26 plies, of which
  ``2 (1 + 2 n_0)`` at 0 deg, ``2 n_45`` at each of +45 and -45 and ``4 n_90`` at 90 deg.
"""

import numpy as np
import pytest

from mdo_rotor.api import evaluate_laminate_design, group_counts, load, ply_counts, run_laminate_design, wall_layup
from mdo_rotor.optimization.laminate_ga import DESIGN_FIELDS

INCH = 0.0254
PLIES, PLY = 26, 0.005 * INCH                                   # seed 002: 26 plies of 0.005 in
WALL = PLIES * PLY
SETTINGS = {"plies_per_wall": PLIES, "ply_thickness": PLY,
            "width_bounds": (4.0 * INCH, 5.0 * INCH), "height_bounds": (2.0 * INCH, 3.0 * INCH)}
TARGETS = {"EI_flap": 1.0e5, "EI_lag": 3.0e5, "GJ": 4.0e4}      # N*m**2
GROUPS = (45.0, 0.0, 90.0, -45.0, 0.0, 0.0)
WIDTH, HEIGHT = 4.4 * INCH, 2.3 * INCH


def material():
    return load("graphite_epoxy", kind="material")


def wall_mass(width, height):
    """rho [b h - (b - 2t)(h - 2t)] (kg/m)."""
    return material().density * (width * height - (width - 2 * WALL) * (height - 2 * WALL))


def unidirectional_box(width, height):
    """Stiffness of all-0 deg walls (module docstring)."""
    spec, bm, hm = material(), width - WALL, height - WALL
    return {"EI_flap": spec.E1 * WALL * (2 * bm * (hm / 2) ** 2 + 2 * hm**3 / 12),
            "EI_lag": spec.E1 * WALL * (2 * hm * (bm / 2) ** 2 + 2 * bm**3 / 12),
            "GJ": 4 * (bm * hm) ** 2 * spec.G12 * WALL / (2 * (bm + hm))}


def assert_same_design(first: dict, second: dict, rel=1e-12):
    """Equal design dicts: the same keys, equal tuples, floats (also in nested dicts) to ``rel``."""
    assert set(first) == set(second)
    for key, value in first.items():
        other = second[key]
        if isinstance(value, dict):
            assert set(value) == set(other), key
            for name in value:
                assert value[name] == pytest.approx(other[name], rel=rel), (key, name)
        elif isinstance(value, float):
            assert value == pytest.approx(other, rel=rel), key
        else:
            assert value == other, key


# -- evaluate_laminate_design --------------------------------------------------------------------------

def test_evaluation_fields_and_layup():
    design = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)
    assert tuple(design) == DESIGN_FIELDS
    assert design["group_angles"] == GROUPS
    assert design["ply_choice"] == (1, 0, 3, 2, 0, 0)
    assert design["ply_angles"] == wall_layup(GROUPS) and len(design["ply_angles"]) == PLIES
    assert design["width"] == pytest.approx(WIDTH, rel=1e-15)
    assert design["height"] == pytest.approx(HEIGHT, rel=1e-15)
    assert design["targets"] == TARGETS


def test_wall_mass_is_the_closed_form_and_nonstructural_mass_needs_a_target():
    design = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)
    assert material().density == 1445.4
    assert design["box_mass_per_length"] == pytest.approx(wall_mass(WIDTH, HEIGHT), rel=1e-12)
    assert design["nonstructural_mass_per_length"] is None
    with_target = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT,
                                           target_mass_per_length=6.46, **SETTINGS)
    assert with_target["nonstructural_mass_per_length"] == pytest.approx(6.46 - wall_mass(WIDTH, HEIGHT), rel=1e-12)
    assert with_target["box_mass_per_length"] == design["box_mass_per_length"]


def test_a_target_below_the_wall_mass_gives_a_negative_nonstructural_mass_and_a_warning():
    box = wall_mass(WIDTH, HEIGHT)                                   # about 1.53 kg/m
    with pytest.warns(UserWarning, match="exceed the target mass per length"):
        design = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT,
                                          target_mass_per_length=1.0, **SETTINGS)
    assert design["nonstructural_mass_per_length"] == pytest.approx(1.0 - box, rel=1e-12)
    assert design["nonstructural_mass_per_length"] < 0.0


def test_relative_errors_and_objective_are_eq23():
    design = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)
    for name, target in TARGETS.items():
        expected = (design["stiffness"][name] - target) / target
        assert design["relative_errors"][name] == pytest.approx(expected, rel=1e-14)
    assert design["objective"] == pytest.approx(sum(e**2 for e in design["relative_errors"].values()), rel=1e-12)


def test_unidirectional_walls_have_the_closed_form_stiffness():
    """All groups 0 deg at 4.5 x 2.5 in; targets S/(1 - e) for e = (0.1, -0.2, 0.05) give relative errors
    (S - S/(1 - e))/(S/(1 - e)) = -e, so J = 0.01 + 0.04 + 0.0025 = 0.0525."""
    width, height = 4.5 * INCH, 2.5 * INCH
    exact = unidirectional_box(width, height)
    errors = {"EI_flap": 0.1, "EI_lag": -0.2, "GJ": 0.05}
    targets = {name: exact[name] / (1.0 - errors[name]) for name in exact}
    design = evaluate_laminate_design(targets, material(), (0, 0, 0, 0, 0, 0), width, height, **SETTINGS)
    for name, value in exact.items():
        assert design["stiffness"][name] == pytest.approx(value, rel=1e-12)
        assert design["relative_errors"][name] == pytest.approx(-errors[name], rel=1e-12)
    assert design["objective"] == pytest.approx(0.0525, rel=1e-12)
    assert design["box_mass_per_length"] == pytest.approx(wall_mass(width, height), rel=1e-12)


def test_stacking_order_and_sign_of_a_45_pair_do_not_change_the_stiffness():
    """Balanced membrane walls: the stiffness depends on the group counts only (group_counts' docstring)."""
    first = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)
    other = evaluate_laminate_design(TARGETS, "graphite_epoxy", (0.0, 0.0, 45.0, 0.0, 45.0, 90.0), WIDTH, HEIGHT,
                                     **SETTINGS)
    assert group_counts(GROUPS) == group_counts(other["group_angles"])
    for name in TARGETS:
        assert other["stiffness"][name] == pytest.approx(first["stiffness"][name], rel=1e-10)


# -- LaminateDesign.evaluation ---------------------------------------------------------------------------

def test_searched_design_evaluation_is_evaluate_laminate_design_of_itself():
    design = run_laminate_design(TARGETS, "graphite_epoxy", seed=3, max_gen=2, num_runs=1,
                                 target_mass_per_length=6.46, **SETTINGS)
    evaluation = design.evaluation()
    assert tuple(evaluation) == DESIGN_FIELDS
    again = evaluate_laminate_design(design.targets, "graphite_epoxy", design.group_angles, design.width,
                                     design.height, target_mass_per_length=6.46, **SETTINGS)
    assert_same_design(evaluation, again, rel=1e-12)
    assert evaluation["objective"] == design.objective
    assert design.group_counts() == group_counts(design.group_angles)


# -- group_counts and ply_counts -------------------------------------------------------------------------

@pytest.mark.parametrize("groups, expected", [
    ((0, 45, -45, 90, 90, 0), {0.0: 2, 45.0: 2, 90.0: 2}),
    ((0, 0, 0, 0, 0, 0), {0.0: 6, 45.0: 0, 90.0: 0}),
    ((-45.0, -45.0, 45.0), {0.0: 0, 45.0: 3, 90.0: 0}),
    ((90,), {0.0: 0, 45.0: 0, 90.0: 1}),
])
def test_group_counts_by_hand(groups, expected):
    assert group_counts(groups) == expected


@pytest.mark.parametrize("groups", [(0, 45, -45, 90, 90, 0), (45.0, 0.0, 90.0, -45.0, 0.0, 0.0),
                                    (0, 0, 0, 0, 0, 0), (90, 90, 90, 45, -45, 45)])
def test_ply_counts_of_an_eq25_wall(groups):
    """26 plies: 2 (1 + 2 n_0) at 0, 2 n_45 at +45 and at -45, 4 n_90 at 90 (module docstring)."""
    groups_of = group_counts(groups)
    counts = ply_counts(wall_layup(groups))
    assert counts == {0.0: 2 * (1 + 2 * groups_of[0.0]), 45.0: 2 * groups_of[45.0], -45.0: 2 * groups_of[45.0],
                      90.0: 4 * groups_of[90.0]}
    assert sum(counts.values()) == PLIES


def test_ply_counts_by_hand():
    """(0, 45, -45, 90, 90, 0): half wall 0 | 0 0 | 45 -45 | -45 45 | 90 90 | 90 90 | 0 0, mirrored."""
    assert ply_counts(wall_layup((0, 45, -45, 90, 90, 0))) == {0.0: 10, 45.0: 4, -45.0: 4, 90.0: 8}
    assert ply_counts((0.0, 45.0, -45.0, 0.0)) == {0.0: 2, 45.0: 1, -45.0: 1, 90.0: 0}
    assert ply_counts(np.array([90.0, 90.0])) == {0.0: 0, 45.0: 0, -45.0: 0, 90.0: 2}


# -- bad input -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("groups, match", [
    ((0, 30, 45, 0, 0, 0), "^group_angles: unknown ply angle 30 deg"),
    ((0, 45, 90, 0, 0), "^group_angles: a 26-ply wall has 6 ply groups, got 5"),
    ("0, 45", "^group_angles: expected a sequence"),
])
def test_unknown_angles_are_errors_naming_the_argument(groups, match):
    with pytest.raises(ValueError, match=match):
        evaluate_laminate_design(TARGETS, "graphite_epoxy", groups, WIDTH, HEIGHT, **SETTINGS)


@pytest.mark.parametrize("groups", [(30, 0, 0), (0, -90), (135,), ()])
def test_counts_refuse_angles_that_are_not_eq25_groups(groups):
    """A 30 or 135 deg group, a -90 ply or no groups at all is not an Eq. (25) wall: refused, not dropped."""
    with pytest.raises(ValueError, match="^group_angles: "):
        group_counts(groups)
    with pytest.raises(ValueError, match="^group_angles: "):
        ply_counts(groups)


@pytest.mark.parametrize("width, height", [(0.11, 2 * WALL), (0.11, 0.006), (0.0, 0.06), (float("nan"), 0.06)])
def test_box_not_wider_than_twice_its_wall_is_an_error(width, height):
    """The walls meet inside a box whose outer width or height is at most 2 t (t = 26 x 0.005 in = 3.302 mm):
    no inner cell, so no mass or stiffness to report."""
    with pytest.raises(ValueError, match="^(width|height): expected an outer dimension in m above twice the wall"):
        evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, width, height, **SETTINGS)


@pytest.mark.parametrize("mass", [-1.0, 0.0, float("nan"), float("inf"), "6.46"])
def test_non_positive_target_mass_is_an_error_naming_the_argument(mass):
    with pytest.raises(ValueError, match="^target_mass_per_length: expected a positive mass per length"):
        evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, target_mass_per_length=mass,
                                 **SETTINGS)
    with pytest.raises(ValueError, match="^target_mass_per_length"):
        run_laminate_design(TARGETS, "graphite_epoxy", max_gen=1, num_runs=1, target_mass_per_length=mass,
                            **SETTINGS)


@pytest.mark.parametrize("name", ["plies_per_wall", "ply_thickness", "width_bounds", "height_bounds"])
def test_missing_setting_is_an_error_naming_it(name):
    settings = {key: value for key, value in SETTINGS.items() if key != name}
    with pytest.raises(ValueError, match=f"^{name}: a required keyword argument"):
        evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **settings)


def test_bad_targets_are_errors_naming_the_argument():
    with pytest.raises(ValueError, match="^targets: GJ must be a positive"):
        evaluate_laminate_design({**TARGETS, "GJ": -1.0}, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)


def test_design_summary_is_plain_numbers_keyed_for_json():
    """design_summary: the evaluation in plain floats, counts keyed "0", "45", ..., stiffness over a reference."""
    import json

    from mdo_rotor.api import design_summary

    evaluation = evaluate_laminate_design(TARGETS, "graphite_epoxy", GROUPS, WIDTH, HEIGHT, **SETTINGS)
    summary = design_summary(evaluation, stiffness_reference=2.0)
    json.dumps(summary)
    assert summary["group_counts"] == {"0": 3, "45": 2, "90": 1}
    assert summary["ply_counts"] == {"0": 14, "45": 4, "-45": 4, "90": 4}   # [0, (groups)]_s: 2 (1 + 2 x 3) zeros
    assert summary["stiffness"]["GJ"] == pytest.approx(evaluation["stiffness"]["GJ"] / 2.0, rel=1e-15)
    assert summary["box_mass"] == evaluation["box_mass_per_length"] and summary["nonstructural_mass"] is None
    assert "stiffness" not in design_summary(evaluation)


def test_design_summary_of_a_search_adds_its_history():
    """A searched design's summary is its evaluation's, with the GA history (one row per run, max_gen + 1
    generations), the best run (the lowest run objective) and the evaluation count."""
    from mdo_rotor.api import design_summary

    design = run_laminate_design(TARGETS, "graphite_epoxy", num_runs=2, max_gen=2, seed=3, **SETTINGS)
    summary = design_summary(design)
    assert {key: summary[key] for key in ("objective", "box_mass")} == \
        {key: design_summary(design.evaluation())[key] for key in ("objective", "box_mass")}
    assert len(summary["history"]["best"]) == 2 and len(summary["history"]["best"][0]) == 3
    assert summary["run_objectives"][summary["best_run"]] == min(summary["run_objectives"]) == summary["objective"]
    assert summary["num_evaluations"] == design.num_evaluations > 0
