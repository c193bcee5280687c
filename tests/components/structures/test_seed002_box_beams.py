"""Murugan & Ganguli (2005), Tables 6-10: the twelve genetic-algorithm box-beam designs (four
stiffness targets x three materials) against the closed-section theory of the structures kernel.

The paper's designs come from Smith & Chopra's box-beam analysis (not printed) and a genetic
algorithm with discrete ply angles {0, +-45, 90} matching three stiffness targets with two
continuous variables (breadth, height); it reports its residual only as "almost zero J", where
J = sum of the squared relative stiffness errors (Eq. 23). Two things are therefore testable:

1. each published design's stiffness, under our theory, lies within the accuracy such a design
   process achieves: every stiffness within 12 % of its target and J <= 0.025 (the published
   designs' own residual; 0.025 allows a 9 % error on each of the three stiffnesses);
2. searching every ply-type count and (b, h) within the paper's bounds under our theory finds
   the paper's ply-type counts in all twelve cases and (b, h) within 0.1 in. This is the
   stronger check that our wall and box model is the one the paper used: with three targets
   and discrete layups, a different theory would select different laminates.

Box masses follow from the geometry and Table 6 densities and must agree within 0.2 %.
"""

import itertools

import numpy as np
import pytest
from scipy.optimize import minimize

from mdo_rotor.components.structures import laminate, sections
from mdo_rotor.specs import load
from studies.murugan_ganguli_2005.paper import BOX_BEAM_TABLES, PUBLISHED

INCH = 0.0254


def box_beam_problem():
    """Eq. (25)'s walls and the breadth and height bounds from the study's data file: plies per wall, ply
    thickness (m, from 0.005 in) and material -> ((b_low, b_high), (h_low, h_high)) in inches, the unit the
    designs are searched in here."""
    problem = PUBLISHED["box_beam_problem"]
    return problem["plies_per_wall"], problem["ply_thickness_in"] * INCH, problem["dimension_bounds_in"]


PLIES, PLY, BOUNDS = box_beam_problem()                                    # 26 plies of 0.005 in per wall
REFERENCE = load("murugan2005_rotor").reference_scales()["stiffness"]      # m0 Omega^2 R^4, Table 1
# Tables 7-10, from the study's data file: targets and material -> (breadth in, height in,
# theta1..theta7 deg, box mass kg/m)
TABLES = BOX_BEAM_TABLES
TARGETS = {n: tuple(table["target"][k] for k in ("EI_flap", "EI_lag", "GJ")) for n, table in TABLES.items()}
DESIGNS = {n: {material: (d["width_in"], d["height_in"], tuple(d["theta"]), d["box_mass"])
               for material, d in table["materials"].items()} for n, table in TABLES.items()}
CASES = [(table, material) for table in DESIGNS for material in DESIGNS[table]]


def layup(thetas):
    """[theta1, (+-theta2), ..., (+-theta7)]_s, Eq. (25), in degrees."""
    half = [thetas[0]]
    for theta in thetas[1:]:
        half += [theta, -theta] if theta not in (0, 90) else [theta, theta]
    return np.array(half + half[::-1], dtype=float)


def nondimensional_stiffness(material, breadth_in, height_in, angle_sets):
    """(EI_y, EI_z, GJ)/(m0 Omega^2 R^4) for boxes (arrays over designs)."""
    ply = load(material)
    q = laminate.ply_stiffness(ply.E1, ply.E2, ply.G12, ply.nu12)
    angles = np.radians(np.asarray(angle_sets))[:, None, :].repeat(4, axis=1)
    n = angles.shape[0]
    A = sections.laminate_wall_A(q, angles, np.full(n, PLY))
    thickness = np.full((n, 4), PLIES * PLY)
    props = sections.box_beam_properties(np.asarray(breadth_in) * INCH, np.asarray(height_in) * INCH,
                                         thickness, A, np.full((n, 4), ply.density))
    return np.stack([props["EI_flap"], props["EI_lag"], props["GJ"]], axis=-1) / REFERENCE, props


def mismatch(stiffness, target):
    return np.sum(((np.asarray(target) - stiffness) / np.asarray(target)) ** 2, axis=-1)


@pytest.mark.parametrize("table, material", CASES)
def test_published_design_box_mass(table, material):
    b, h, thetas, box_mass = DESIGNS[table][material]
    _, props = nondimensional_stiffness(material, [b], [h], [layup(thetas)])
    assert props["mass_per_length"][0] == pytest.approx(box_mass, rel=2e-3)


@pytest.mark.parametrize("table, material", CASES)
def test_published_design_meets_its_target(table, material):
    b, h, thetas, _ = DESIGNS[table][material]
    stiffness, _ = nondimensional_stiffness(material, [b], [h], [layup(thetas)])
    relative = stiffness[0] / np.array(TARGETS[table]) - 1.0
    assert np.all(np.abs(relative) < 0.12), relative
    assert mismatch(stiffness, TARGETS[table])[0] <= 0.025


def pair_counts(thetas):
    """Number of 0/0, +-45 and 90/90 ply groups among theta2..theta7."""
    groups = thetas[1:]
    return tuple(sum(1 for g in groups if g == angle) for angle in (0, 45, 90))


@pytest.mark.parametrize("table, material", CASES)
def test_search_finds_the_published_ply_counts(table, material):
    """Every combination of six ply groups (28 distinct counts; the membrane model does not
    depend on their order), each with (b, h) optimized within the paper's bounds."""
    target = TARGETS[table]
    (b_low, b_high), (h_low, h_high) = BOUNDS[material]
    all_counts = list(itertools.combinations_with_replacement((0, 45, 90), 6))
    # A 9 x 9 grid of (b, h) for every combination in one vectorized evaluation ...
    b_grid, h_grid = np.meshgrid(np.linspace(b_low, b_high, 9), np.linspace(h_low, h_high, 9))
    angles = np.repeat([layup((0,) + counts) for counts in all_counts], b_grid.size, axis=0)
    stiffness, _ = nondimensional_stiffness(material, np.tile(b_grid.ravel(), len(all_counts)),
                                            np.tile(h_grid.ravel(), len(all_counts)), angles)
    grid_j = mismatch(stiffness, target).reshape(len(all_counts), -1)
    # ... then (b, h) refined for the four best combinations.
    best = None
    for index in np.argsort(grid_j.min(axis=1))[:4]:
        candidate = layup((0,) + all_counts[index])

        def objective(x, candidate=candidate):
            values, _ = nondimensional_stiffness(material, [x[0]], [x[1]], [candidate])
            return mismatch(values, target)[0]

        start = (b_grid.ravel()[np.argmin(grid_j[index])], h_grid.ravel()[np.argmin(grid_j[index])])
        result = minimize(objective, start, method="L-BFGS-B", bounds=[(b_low, b_high), (h_low, h_high)])
        if best is None or result.fun < best[0]:
            best = (result.fun, all_counts[index], result.x)
    published_b, published_h, thetas, _ = DESIGNS[table][material]
    _, counts, (b, h) = best
    assert pair_counts((0,) + counts) == pair_counts(thetas)
    assert b == pytest.approx(published_b, abs=0.1)
    assert h == pytest.approx(published_h, abs=0.1)
