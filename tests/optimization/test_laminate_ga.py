"""Seed 002's lower-level genetic algorithm (Murugan & Ganguli, J. Aircraft 42(4), 2005, Eqs. 23
and 25): the Eq. (23) mismatch against hand values, recovery of a known laminate from its own
stiffnesses, reproducibility, bad input, and (slow) the twelve box beams of Tables 7-10."""

import dataclasses
import functools

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_check_totals

from mdo_rotor.components.structures.discrete_box_beam_comp import DiscreteBoxBeamComp
from mdo_rotor.optimization.laminate_ga import (
    PLY_ANGLE_CHOICES,
    LaminateDesign,
    StiffnessMismatchComp,
    laminate_design_problem,
    num_groups_for,
    ply_codes,
    run_laminate_design,
    wall_layup,
)
from mdo_rotor.specs import load
from mdo_rotor.utils.testing import check_partials, run_component
from studies.murugan_ganguli_2005.paper import BOX_BEAM_TABLES
from studies.murugan_ganguli_2005.paper import PUBLISHED as SEED002

INCH = 0.0254


def seed002_box(material="graphite_epoxy"):
    """Seed 002's walls and dimension bounds for ``material`` from the study's data file (Eq. 25: 26 plies of
    0.005 in; breadth x height 4-5 x 2-3 in for graphite/epoxy), as the keyword arguments of
    ``laminate_design_problem`` and ``run_laminate_design`` in m."""
    problem = SEED002["box_beam_problem"]
    width, height = problem["dimension_bounds_in"][material]
    return {"plies_per_wall": problem["plies_per_wall"], "ply_thickness": problem["ply_thickness_in"] * INCH,
            "width_bounds": tuple(value * INCH for value in width),
            "height_bounds": tuple(value * INCH for value in height)}


PLY = seed002_box()["ply_thickness"]                             # m, 0.005 in
WALL = seed002_box()["plies_per_wall"] * PLY                     # m, 26 plies

# The known laminate: Eq. (25) [0, (+-45), 0, 90, (+-45), 0, 0]_s, i.e. three 0/0, two +-45 and one 90/90
# groups, graphite/epoxy, 4.40 x 2.30 in (inside seed 002's 4-5 x 2-3 in bounds). Its stiffness comes from
# DiscreteBoxBeamComp with the component's own choice list (0/0, +45/-45, 90/90), independent of the GA
# module's encoding.
KNOWN_GROUPS = (45.0, 0.0, 90.0, 45.0, 0.0, 0.0)
KNOWN_WIDTH, KNOWN_HEIGHT = 4.40 * INCH, 2.30 * INCH
KNOWN_COMPONENT_CODES = np.array([1, 0, 2, 1, 0, 0])


@functools.cache
def _known_laminate_stiffness():
    """EI_flap, EI_lag, GJ (N*m**2) of the known laminate from DiscreteBoxBeamComp."""
    problem = run_component(DiscreteBoxBeamComp(num_stations=1, material=load("graphite_epoxy")),
                            {"width": [KNOWN_WIDTH], "height": [KNOWN_HEIGHT], "ply_thickness": [PLY]},
                            discrete={"ply_choice": KNOWN_COMPONENT_CODES})
    return tuple((name, float(problem.get_val(name)[0])) for name in ("EI_flap", "EI_lag", "GJ"))


def known_laminate_stiffness():
    """EI_flap, EI_lag, GJ (N*m**2) of the known laminate, a new dict each call (evaluated once)."""
    return dict(_known_laminate_stiffness())


def unidirectional_box(material, width, height):
    """Closed form for all-0 deg walls (every ply along the beam): wall moduli E_x = E1, G_xs = G12, and
    on the wall mid-line (b_m = b - t, h_m = h - t) EI_flap = E1 t [2 b_m (h_m/2)^2 + 2 h_m^3/12],
    EI_lag likewise with b and h exchanged, Bredt-Batho GJ = 4 (b_m h_m)^2 G12 t / (2 (b_m + h_m))."""
    bm, hm = width - WALL, height - WALL
    return {"EI_flap": material.E1 * WALL * (2 * bm * (hm / 2) ** 2 + 2 * hm**3 / 12),
            "EI_lag": material.E1 * WALL * (2 * hm * (bm / 2) ** 2 + 2 * bm**3 / 12),
            "GJ": 4 * (bm * hm) ** 2 * material.G12 * WALL / (2 * (bm + hm))}


# --- Eq. (23) ---------------------------------------------------------------------------------------------

def test_mismatch_component_by_hand_and_partials():
    """Eq. (23) with targets (100, 200, 50) and achieved (110, 160, 50): relative errors -0.1, +0.2, 0, so
    J = 0.01 + 0.04 + 0 = 0.05; partials against complex step at random non-degenerate values."""
    problem = run_component(StiffnessMismatchComp(),
                            {"EI_flap": 110.0, "EI_lag": 160.0, "GJ": 50.0,
                             "EI_flap_target": 100.0, "EI_lag_target": 200.0, "GJ_target": 50.0})
    assert problem.get_val("stiffness_mismatch")[0] == pytest.approx(0.05, rel=1e-14)
    rng = np.random.default_rng(0)
    values = dict(zip(("EI_flap", "EI_lag", "GJ", "EI_flap_target", "EI_lag_target", "GJ_target"),
                      rng.uniform(1e4, 2e5, 6)))
    check_partials(StiffnessMismatchComp(), values, atol=1e-12, rtol=1e-10)


def test_problem_objective_is_eq23_on_a_unidirectional_box():
    """All groups 0 deg (code 0): the box stiffness has the closed form of ``unidirectional_box``. With targets
    S/(1 - e) for chosen relative errors e = (0.1, -0.2, 0.05), Eq. (23) is sum e^2 = 0.0525 by hand; the
    total derivatives of J with respect to breadth and height check against complex step."""
    material = load("graphite_epoxy")
    width, height = 4.5 * INCH, 2.5 * INCH
    exact = unidirectional_box(material, width, height)
    errors = {"EI_flap": 0.1, "EI_lag": -0.2, "GJ": 0.05}
    targets = {name: exact[name] / (1.0 - errors[name]) for name in exact}
    problem = laminate_design_problem(targets, material, **seed002_box())
    problem.setup(force_alloc_complex=True)
    problem.set_val("width", [width])
    problem.set_val("height", [height])
    problem.run_model()
    assert problem.get_val("ply_choice").tolist() == [0] * 6
    for name, value in exact.items():
        assert problem.get_val(name)[0] == pytest.approx(value, rel=1e-12)
    assert problem.get_val("stiffness_mismatch")[0] == pytest.approx(0.01 + 0.04 + 0.0025, rel=1e-12)
    # wall mass rho [b h - (b - 2t)(h - 2t)] (Table 6 density)
    box_mass = material.density * (width * height - (width - 2 * WALL) * (height - 2 * WALL))
    assert problem.get_val("mass_per_length")[0] == pytest.approx(box_mass, rel=1e-12)
    totals = problem.check_totals(of=["stiffness_mismatch"], wrt=["width", "height"], method="cs", out_stream=None)
    assert_check_totals(totals, atol=1e-10, rtol=1e-8)


# --- encoding ---------------------------------------------------------------------------------------------

def test_wall_layup_is_eq25_and_matches_the_table7_section():
    """Eq. (25) with Table 7's graphite/epoxy angles theta_2..theta_7 = (0, 90, 45, 0, 45, 45): the built-in
    section (layup written out from the paper) has the same 26-ply wall."""
    section = load("murugan2005_table7_graphite_epoxy")
    assert wall_layup((0, 90, 45, 0, 45, 45)) == pytest.approx(np.degrees(section.walls["top"].ply_angles))
    groups = (45.0, 0.0, 90.0, -45.0, 0.0, 0.0)      # a -45 group is the pair (-45, +45)
    layup = wall_layup(groups)
    assert len(layup) == 26 and layup == layup[::-1]
    assert layup[:13] == (0, 45, -45, 0, 0, 90, 90, -45, 45, 0, 0, 0, 0)
    assert num_groups_for(26) == 6 and num_groups_for(6) == 1
    assert ply_codes(groups).tolist() == [1, 0, 3, 2, 0, 0]
    assert PLY_ANGLE_CHOICES == (0.0, 45.0, -45.0, 90.0)


# --- recovery (the done-when) ---------------------------------------------------------------------

def test_ga_recovers_a_known_laminate_from_its_own_stiffnesses():
    """Targets are the known laminate's own stiffnesses, so the exact answer (J = 0) is that laminate.

    Balanced membrane walls make the stiffness independent of the stacking order of the groups and of
    the sign order of a +-45 pair: every permutation of (45, 0, 90, 45, 0, 0) with either order of each
    +-45 pair (240 of the 4^6 = 4096 codings) is an equally exact answer. The test therefore compares the
    group kinds (three 0/0, two +-45, one 90/90), not the sequence; breadth and height are unique and must
    be recovered to 1e-6 in. GA with the paper's population 20, crossover 0.5 and mutation 0.01, five
    seeded runs of 30 generations. The layup is the GA's; the GA alone stalls some bit steps away from the
    exact breadth and height (J ~ 1e-3), which the refinement after each run then finds."""
    targets = known_laminate_stiffness()
    design = run_laminate_design(targets, "graphite_epoxy", seed=0, max_gen=30, num_runs=5, refine=True,
                                 target_mass_per_length=6.46, **seed002_box())
    assert isinstance(design, LaminateDesign)
    assert design.group_counts() == {0.0: 3, 45.0: 2, 90.0: 1}
    assert design.objective < 1e-12
    assert all(abs(error) < 1e-6 for error in design.relative_errors.values())
    assert design.width / INCH == pytest.approx(4.40, abs=1e-6)
    assert design.height / INCH == pytest.approx(2.30, abs=1e-6)
    for name, value in targets.items():
        assert design.stiffness[name] == pytest.approx(value, rel=1e-6)
    # mass bookkeeping: walls rho [b h - (b - 2t)(h - 2t)], the rest of 6.46 kg/m (m0, Table 1) non-structural
    box_mass = 1445.4 * (KNOWN_WIDTH * KNOWN_HEIGHT - (KNOWN_WIDTH - 2 * WALL) * (KNOWN_HEIGHT - 2 * WALL))
    assert design.box_mass_per_length == pytest.approx(box_mass, rel=1e-6)
    assert design.nonstructural_mass_per_length == pytest.approx(6.46 - box_mass, rel=1e-6)
    # convergence history: one row per run, generation 0 to 30, non-increasing (elitism)
    assert design.history.shape == (5, 31) and design.history_mean.shape == (5, 31)
    assert np.all(np.diff(design.history, axis=1) <= 0.0)
    assert np.all(design.history_mean >= design.history)
    assert design.ga_objective == pytest.approx(design.history[:, -1].min(), rel=1e-12)
    assert design.num_evaluations >= 5 * 31 * 20


# --- reproducibility ----------------------------------------------------------------------------------------

def test_same_seed_same_design_and_history():
    targets = known_laminate_stiffness()
    settings = {"max_gen": 6, "num_runs": 2, **seed002_box()}
    state = np.random.get_state()
    first = run_laminate_design(targets, "graphite_epoxy", seed=7, **settings)
    assert np.random.get_state()[1].tolist() == state[1].tolist()        # the global generator is left alone
    second = run_laminate_design(targets, "graphite_epoxy", seed=np.int64(7), **settings)
    other = run_laminate_design(targets, "graphite_epoxy", seed=8, **settings)
    np.testing.assert_array_equal(first.history, second.history)
    assert (first.ply_choice, first.width, first.height) == (second.ply_choice, second.width, second.height)
    assert first.objective == second.objective
    assert not np.array_equal(first.history, other.history)


def test_run_k_uses_seed_plus_k(monkeypatch):
    """One run of run_laminate_design(seed=s) is the problem of laminate_design_problem(seed=s) run once;
    the seed option, not the SimpleGADriver_seed environment variable, decides."""
    monkeypatch.setenv("SimpleGADriver_seed", "123")
    targets = known_laminate_stiffness()
    problem = laminate_design_problem(targets, "graphite_epoxy", seed=11, max_gen=5, **seed002_box())
    problem.setup()
    problem.run_driver()
    design = run_laminate_design(targets, "graphite_epoxy", seed=11, max_gen=5, num_runs=1, **seed002_box())
    assert design.ply_choice == tuple(problem.get_val("ply_choice").astype(int))
    assert design.width == problem.get_val("width")[0]
    np.testing.assert_array_equal(design.history[0], problem.driver.generation_best)
    assert problem.driver.num_evaluations == 6 * 20


# --- bad input ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("angles, match", [
    ((0, 30, 45, 0, 0, 0), "unknown ply angle 30"),
    ((0, 45, 45, 0, 0, 135), "unknown ply angle 135"),
    ("0, 45", "expected a sequence"),
    ((0, "ninety"), "expected a sequence"),
])
def test_unknown_angle_is_an_error(angles, match):
    with pytest.raises(ValueError, match=match):
        ply_codes(angles)
    with pytest.raises(ValueError, match=match):
        laminate_design_problem(known_laminate_stiffness(), "graphite_epoxy", initial_group_angles=angles,
                                **seed002_box())


@pytest.mark.parametrize("targets, match", [
    ((-1.0, 2e5, 3e4), "EI_flap must be a positive"),
    ((6e4, 0.0, 3e4), "EI_lag must be a positive"),
    ({"EI_flap": 6e4, "EI_lag": 2e5, "GJ": float("nan")}, "GJ must be a positive"),
    ({"EI_flap": 6e4, "EI_lag": 2e5}, "expected the keys"),
    ((6e4, 2e5), "expected three stiffnesses"),
])
def test_non_positive_or_malformed_targets_are_errors(targets, match):
    with pytest.raises(ValueError, match=match):
        run_laminate_design(targets, "graphite_epoxy", max_gen=1, num_runs=1, **seed002_box())


def test_non_positive_target_input_is_an_error():
    with pytest.raises(ValueError, match="GJ_target must be positive"):
        run_component(StiffnessMismatchComp(), {"GJ_target": 0.0})


@pytest.mark.parametrize("plies", [25, 24, 2, 0, 26.0])
def test_wrong_ply_count_per_wall_is_an_error(plies):
    with pytest.raises(ValueError, match="plies_per_wall"):
        laminate_design_problem(known_laminate_stiffness(), "graphite_epoxy",
                                **{**seed002_box(), "plies_per_wall": plies})


def test_wrong_number_of_groups_is_an_error():
    with pytest.raises(ValueError, match="a 26-ply wall has 6 ply groups, got 5"):
        ply_codes((0, 45, 90, 0, 0), plies_per_wall=26)
    with pytest.raises(ValueError, match="a 14-ply wall has 3 ply groups, got 6"):
        laminate_design_problem(known_laminate_stiffness(), "graphite_epoxy", initial_group_angles=KNOWN_GROUPS,
                                **{**seed002_box(), "plies_per_wall": 14})


@pytest.mark.parametrize("options, match", [
    ({"width_bounds": (0.12, 0.11)}, "width_bounds: need"),
    ({"height_bounds": (0.005, 0.07)}, "height_bounds: need 0.006604 m"),   # below twice the 26-ply wall
    ({"height_bounds": (0.05,)}, "expected \\(lower, upper\\)"),
    ({"pop_size": 1}, "pop_size"),
    ({"max_gen": 0}, "max_gen"),
    ({"seed": -1}, "seed"),
    ({"Pc": 1.5}, "Pc: a probability"),
    ({"ply_thickness": 0.0}, "ply_thickness"),
])
def test_bad_bounds_and_ga_settings_are_errors(options, match):
    with pytest.raises(ValueError, match=match):
        laminate_design_problem(known_laminate_stiffness(), "graphite_epoxy", **{**seed002_box(), **options})


@pytest.mark.parametrize("name", ["plies_per_wall", "ply_thickness", "width_bounds", "height_bounds"])
@pytest.mark.parametrize("function", [laminate_design_problem, run_laminate_design])
def test_missing_wall_or_bounds_setting_is_an_error(function, name):
    """The walls and the breadth and height bounds are a study's data: the library has no defaults, and
    leaving one out names it."""
    settings = {key: value for key, value in seed002_box().items() if key != name}
    with pytest.raises(ValueError, match=f"^{name}: a required keyword argument"):
        function(known_laminate_stiffness(), "graphite_epoxy", max_gen=1, **settings)


def test_material_needs_plies_and_any_material_takes_given_bounds():
    with pytest.raises(ValueError, match="orthotropic ply material"):
        laminate_design_problem(known_laminate_stiffness(), "titanium_6al4v", **seed002_box())
    renamed = dataclasses.replace(load("graphite_epoxy"), name="my_ply")
    problem = laminate_design_problem(known_laminate_stiffness(), renamed, **seed002_box())
    problem.setup()
    bounds = problem.model.get_design_vars(use_prom_ivc=True)
    assert (bounds["width"]["lower"], bounds["width"]["upper"]) == pytest.approx((4.0 * INCH, 5.0 * INCH), rel=1e-15)


# --- seed 002 Tables 7-10 (slow) ------------------------------------------------------------------------------

# m0 Omega^2 R^4 of Table 1 (the stiffness reference) and m0 from the built-in seed 002 rotor.
ROTOR = load("murugan2005_rotor")
M0 = ROTOR.reference_scales()["mass_per_length"]                      # 6.46 kg/m, m/m0 = 1
REFERENCE = ROTOR.reference_scales()["stiffness"]
# Tables 7-10 from the study's data file: table -> ((EI_y, EI_z, GJ) / (m0 Omega^2 R^4), m/m0) and
# table -> material -> (breadth in, height in, theta_1..theta_7 deg, non-structural mass kg/m).
TABLE_TARGETS = {n: (tuple(t["target"][k] for k in ("EI_flap", "EI_lag", "GJ")), t["target"]["mass"])
                 for n, t in BOX_BEAM_TABLES.items()}
PUBLISHED = {n: {material: (d["width_in"], d["height_in"], tuple(d["theta"]), d["nonstructural_mass"])
                 for material, d in t["materials"].items()} for n, t in BOX_BEAM_TABLES.items()}


@pytest.mark.slow
@pytest.mark.parametrize("table, material", [(table, material) for table in PUBLISHED for material in PUBLISHED[table]])
def test_seed002_tables_7_to_10(table, material):
    """Each of the twelve published box beams: the GA (population 20, crossover 0.5, mutation 0.01; twenty
    seeded runs of 30 generations with refinement) finds the published ply-group kinds (the stacking order
    is not identifiable, see the recovery test), breadth and height within 0.1 in, a J no worse than the
    published design's under the same model, and the published non-structural mass within 0.05 kg/m (the
    mass of 0.1 in of wall on breadth and height)."""
    stiffness, mass = TABLE_TARGETS[table]
    width, height, thetas, nonstructural = PUBLISHED[table][material]
    design = run_laminate_design(np.array(stiffness) * REFERENCE, material, seed=0, max_gen=30, num_runs=20,
                                 refine=True, target_mass_per_length=mass * M0, **seed002_box(material))
    published = {kind: sum(1 for theta in thetas[1:] if theta == kind) for kind in (0.0, 45.0, 90.0)}
    assert design.group_counts() == published
    assert design.width / INCH == pytest.approx(width, abs=0.1)
    assert design.height / INCH == pytest.approx(height, abs=0.1)
    published_design = laminate_design_problem(np.array(stiffness) * REFERENCE, material,
                                               initial_group_angles=thetas[1:], **seed002_box(material))
    published_design.setup()
    published_design.set_val("width", [width * INCH])
    published_design.set_val("height", [height * INCH])
    published_design.run_model()
    assert design.objective <= published_design.get_val("stiffness_mismatch")[0]
    assert design.nonstructural_mass_per_length == pytest.approx(nonstructural, abs=0.05)
