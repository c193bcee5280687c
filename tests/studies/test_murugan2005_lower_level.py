"""Lower level of Murugan & Ganguli (2005) (studies/murugan_ganguli_2005/lower_level.py): GA box beams for the
upper-level blade properties, against the paper's Tables 6-10 and closed forms.

Published values: S. Murugan and R. Ganguli, J. Aircraft 42(4), 2005 (seed 002), Tables 1, 6, 7-10; derived
checks from the seed 002 digest, sections 2.1, 3.5, 5.4 and 8."""

import json

import numpy as np
import pytest

INCH = 0.0254
WALL = 26 * 0.005 * INCH                        # 26 plies of 0.005 in (seed 002, "0.0127 mm" is a typo for 0.127)
DENSITY = {"graphite_epoxy": 1445.4, "boron_epoxy": 2000.0, "s_glass_epoxy": 2100.0}      # kg/m**3, Table 6
TABLE_7_TARGET = (0.0108, 0.0268, 0.00615, 1.0)                                         # Table 1 baseline


@pytest.fixture(scope="module")
def lower(study_module):
    return study_module("murugan_ganguli_2005", "lower_level")


@pytest.fixture(scope="module")
def quick_table7(lower):
    return lower.design_box_beams(TABLE_7_TARGET, quick=True, seed=0)


def wall_mass(material, width, height):
    """Closed form of the box walls: rho [b h - (b - 2t)(h - 2t)] (kg/m)."""
    return DENSITY[material] * (width * height - (width - 2 * WALL) * (height - 2 * WALL))


def test_stiffness_reference_is_table_1(lower):
    """m0 Omega^2 R^4 with Omega R = 198.12 m/s, R = 4.94 m, m0 = 6.46 kg/m (Table 1): 6.1879e6 N*m**2 (digest
    002, section 2.1); the Table 1 EI_y = 0.0108 is then 66,829 N*m**2."""
    assert lower.STIFFNESS_REFERENCE == pytest.approx(6.1879e6, rel=1e-5)
    targets = lower.dimensional_targets(TABLE_7_TARGET)
    assert targets["EI_flap"] == pytest.approx(66_829, rel=1e-4)
    assert targets["mass_per_length"] == pytest.approx(6.46, rel=1e-15)


def test_quick_table7_design_matches_its_targets_and_books_the_mass(quick_table7):
    """Quick search for the Table 7 (baseline) target, all three materials: every relative stiffness error within
    6 % and J (Eq. 23) below 0.01 (RMS 5.8 %). Bound: the published Table 7 designs themselves reach 5.2 % errors
    in this model (digest 002, section 8.5), and three targets cannot be met with two continuous variables.
    Mass: the box is rho [b h - (b - 2t)(h - 2t)] with the Table 6 densities, and box + non-structural mass is
    m m0 = 6.46 kg/m (Table 7's published sums are 6.46 too). Breadth and height lie within the paper's bounds."""
    bounds = {"graphite_epoxy": ((4, 5), (2, 3)), "boron_epoxy": ((3, 5), (2, 3)), "s_glass_epoxy": ((5, 7), (3, 4))}
    assert set(quick_table7["materials"]) == set(DENSITY)
    for material, design in quick_table7["materials"].items():
        assert all(abs(error) < 0.06 for error in design["relative_errors"].values()), material
        errors = np.array(list(design["relative_errors"].values()))
        assert design["objective"] == pytest.approx(np.sum(errors**2), rel=1e-10)
        assert design["objective"] < 0.01
        assert design["box_mass"] == pytest.approx(wall_mass(material, design["width_m"], design["height_m"]),
                                                   rel=1e-10)
        assert design["box_mass"] + design["nonstructural_mass"] == pytest.approx(6.46, rel=1e-12)
        assert design["nonstructural_mass"] > 0.0
        (b_low, b_high), (h_low, h_high) = bounds[material]
        assert b_low <= design["width_in"] <= b_high and h_low <= design["height_in"] <= h_high
        assert design["width_m"] == pytest.approx(design["width_in"] * INCH, rel=1e-15)
        # Eq. (25): theta_1 = 0, six groups from {0, 45, 90}, 26 plies per wall, symmetric
        assert design["theta_deg"][0] == 0.0 and len(design["theta_deg"]) == 7
        assert set(design["theta_deg"]) <= {0.0, 45.0, 90.0}
        assert sum(design["group_counts"].values()) == 6 and sum(design["ply_counts"].values()) == 26
        assert design["wall_layup_deg"] == design["wall_layup_deg"][::-1]
        # per wall: theta_1 = 0 twice, and every group two plies in each half
        groups, plies = design["group_counts"], design["ply_counts"]
        assert plies["45"] == plies["-45"] == 2 * groups["45"]
        assert (plies["0"], plies["90"]) == (2 + 4 * groups["0"], 4 * groups["90"])
        for name in ("EI_flap", "EI_lag", "GJ"):
            assert design["stiffness_dimensional"][name] == pytest.approx(
                design["stiffness"][name] * 6.46 * 198.12**2 * 4.94**2, rel=1e-12)


def test_quick_design_history_for_plots(quick_table7):
    """GA convergence per generation: one row per run of max_gen + 1 generations, best non-increasing (elitism),
    mean never below best; the refined J is no worse than the GA's."""
    for design in quick_table7["materials"].values():
        best, mean = np.array(design["history"]["best"]), np.array(design["history"]["mean"])
        settings = design["settings"]
        assert best.shape == mean.shape == (settings["num_runs"], settings["max_gen"] + 1)
        assert np.all(np.diff(best, axis=1) <= 0.0) and np.all(mean >= best)
        assert design["objective"] <= design["ga_objective"] + 1e-15
        assert design["objective"] == pytest.approx(min(design["run_objectives"]), rel=1e-12)
        assert (settings["pop_size"], settings["Pc"], settings["Pm"]) == (20, 0.5, 0.01)    # the paper's GA
    json.dumps(quick_table7)


def test_same_seed_same_result(lower):
    """Seeded GA: equal seeds give identical designs and histories, another seed another history."""
    search = {"num_runs": 1, "max_gen": 3}
    first = lower.design_box_beams(TABLE_7_TARGET, materials=["boron_epoxy"], seed=4, search=search)
    second = lower.design_box_beams(TABLE_7_TARGET, materials=["boron_epoxy"], seed=4, search=search)
    other = lower.design_box_beams(TABLE_7_TARGET, materials=["boron_epoxy"], seed=5, search=search)
    assert first == second
    assert first["materials"]["boron_epoxy"]["history"] != other["materials"]["boron_epoxy"]["history"]


def test_published_tables_are_well_formed(lower):
    """Tables 7-10 as printed: theta_1 = 0 and theta_2..theta_7 from {0, 45, 90}; box + non-structural mass equals
    m m0 of the table's target (digest 002, section 3.5: 6.46, 7.1054, 4.845, 7.6532 kg/m) to the printed 1e-4; the
    box masses agree with rho [b h - (b - 2t)(h - 2t)] from the printed breadth and height within 0.2 % (digest
    section 8.4); breadth and height inside the paper's bounds."""
    tables = lower.PUBLISHED_TABLES
    assert sorted(tables) == [7, 8, 9, 10]
    sums = {7: 6.46, 8: 7.1054, 9: 4.845, 10: 7.6532}
    for table, entry in tables.items():
        assert set(entry["target"]) == {"EI_flap", "EI_lag", "GJ", "mass"}
        assert entry["target"]["mass"] * 6.46 == pytest.approx(sums[table], abs=1e-4)
        assert set(entry["materials"]) == set(DENSITY)
        for material, design in entry["materials"].items():
            assert len(design["theta"]) == 7 and design["theta"][0] == 0
            assert set(design["theta"][1:]) <= {0, 45, 90}
            assert design["box_mass"] + design["nonstructural_mass"] == pytest.approx(sums[table], abs=1.5e-4)
            computed = wall_mass(material, design["width_in"] * INCH, design["height_in"] * INCH)
            assert computed == pytest.approx(design["box_mass"], rel=2e-3)
            counts = lower.published_group_counts(table, material)
            assert sum(counts.values()) == 6
    assert lower.published_group_counts(7, "s_glass_epoxy") == {"0": 1, "45": 2, "90": 3}   # theta 90,45,0,45,90,90
    assert tables[10]["target"] == {"EI_flap": 0.0081, "EI_lag": 0.0335, "GJ": 0.0051, "mass": 1.1847}  # Table 5, 5 %
    json.dumps(tables)


def test_published_designs_in_this_model(lower):
    """The printed Table 7 designs evaluated in the model: stiffness errors within 6 % of the baseline target
    (digest 002, section 8.5: graphite/epoxy -5.2/-2.9/+2.7 %, boron/epoxy -3.4/-2.4/+2.7 %, S-glass/epoxy
    -1.5/-1.6/-2.7 %)."""
    evaluated = lower.evaluate_published_designs(tables=(7,))
    expected = {"graphite_epoxy": (-5.2, -2.9, 2.7), "boron_epoxy": (-3.4, -2.4, 2.7),
                "s_glass_epoxy": (-1.5, -1.6, -2.7)}
    for material, errors in expected.items():
        design = evaluated[7][material]
        found = [100 * design["relative_errors"][name] for name in ("EI_flap", "EI_lag", "GJ")]
        np.testing.assert_allclose(found, errors, atol=0.06)
        assert design["theta_deg"] == [float(t) for t in lower.PUBLISHED_TABLES[7]["materials"][material]["theta"]]


@pytest.mark.parametrize("call, match", [
    (lambda m: m.design_box_beams(TABLE_7_TARGET, materials=["aluminium"], quick=True), "unknown material 'aluminium'"),
    (lambda m: m.design_box_beams(TABLE_7_TARGET, materials=[], quick=True), "non-empty sequence"),
    (lambda m: m.design_box_beams(TABLE_7_TARGET, materials=["boron_epoxy", "boron_epoxy"]), "more than once"),
    (lambda m: m.design_box_beams((0.0108, -0.0268, 0.00615, 1.0), quick=True), "EI_lag must be a positive"),
    (lambda m: m.design_box_beams((0.0108, 0.0268, 0.00615, 0.0), quick=True), "mass must be a positive"),
    (lambda m: m.design_box_beams((0.0108, 0.0268, float("nan"), 1.0), quick=True), "GJ must be a positive"),
    (lambda m: m.design_box_beams((0.0108, 0.0268, 0.00615), quick=True), "expected 4 nondimensional values"),
    (lambda m: m.design_box_beams({"EI_flap": 0.01, "EI_lag": 0.02, "GJ": 0.006}, quick=True), "expected the keys"),
    (lambda m: m.design_box_beams(TABLE_7_TARGET, quick=True, search={"generations": 5}), "unknown settings"),
    (lambda m: m.design_box_beam(TABLE_7_TARGET, "boron_epoxy", seed=-2), "seed"),
    (lambda m: m.evaluate_box_beam(TABLE_7_TARGET, "boron_epoxy", 0.1, 0.06, [45, 0, 0, 0, 0, 0, 0]), "theta_1 = 0"),
    (lambda m: m.published_group_counts(11, "boron_epoxy"), "table: expected one of"),
])
def test_bad_input_is_a_clear_error(lower, call, match):
    with pytest.raises(ValueError, match=match):
        call(lower)


# --- Tables 7-10 (slow) -------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def full_designs(lower):
    return {table: lower.design_box_beams(entry["target"], seed=0) for table, entry in lower.PUBLISHED_TABLES.items()}


@pytest.mark.slow
@pytest.mark.parametrize("table", [7, 8, 9, 10])
def test_full_search_reproduces_tables_7_to_10(lower, full_designs, table):
    """Tables 7-10, all three materials, full search (the paper's GA settings, 16 seeded runs of 10 generations
    with refinement; about 90 s for the twelve on one core): the published ply-group counts (the stacking order is
    not identifiable in the membrane model), breadth and height within 0.1 in, a J no worse than the published
    design's in the same model, and the published non-structural mass within 0.05 kg/m (the mass of 0.1 in of wall
    on breadth and height)."""
    published_in_model = lower.evaluate_published_designs(tables=(table,))[table]
    for material, published in lower.PUBLISHED_TABLES[table]["materials"].items():
        design = full_designs[table]["materials"][material]
        assert design["group_counts"] == lower.published_group_counts(table, material), material
        assert design["width_in"] == pytest.approx(published["width_in"], abs=0.1), material
        assert design["height_in"] == pytest.approx(published["height_in"], abs=0.1), material
        assert design["objective"] <= published_in_model[material]["objective"], material
        assert design["nonstructural_mass"] == pytest.approx(published["nonstructural_mass"], abs=0.05), material
