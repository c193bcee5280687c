"""Neural-network strain surrogate of Schank (2008), ch. 5, against the exact section recovery.

Published references: Table 15 (load ranges), section 5.4.2 (44 CCD runs, 1,000 LHS cases, 300
random validation cases), Table 16 (hidden nodes 16-17; validation error std 42.87 microstrain
for the von Mises strain, 73.721 for the worst component, gamma13) and section 5.4.3 (errors
centred on zero, 95.4 % within +-86 microstrain = 2 std). The exact maxima come from
SectionStrainComp, never from the network.
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_totals
from openmdao.utils.units import convert_units

from mdo_rotor.components.surrogates import strain_ann as sa
from mdo_rotor.components.surrogates.strain_ann_comp import StrainANNComp
from mdo_rotor.utils.testing import check_partials, run_component

LOWER, UPPER = sa.thesis_load_ranges()
SECTION = sa.schank2008_rsta69_section()
THESIS_VM_OVERALL_STD = sa.THESIS_TABLE_16["von_mises"][2]                   # 42.87 microstrain
THESIS_WORST_OVERALL_STD = max(row[2] for row in sa.THESIS_TABLE_16.values())  # 73.721 (gamma13)


@pytest.fixture(scope="module")
def reduced():
    """The thesis' procedure at a fifth of its size: 44 CCD + 156 LHS training cases, 100 random
    validation cases, 1,000 iterations per network (about 5 s)."""
    return sa.validate_strain_ann(num_lhs=156, num_validation=100, num_iterations=1000, seed=0)


def loads_of(rng, num_cases, inside=0.9):
    center, half = 0.5 * (LOWER + UPPER), 0.5 * (UPPER - LOWER)
    return center + inside * half * rng.uniform(-1.0, 1.0, (num_cases, sa.NUM_LOADS))


# Sampling (section 5.4.2, Table 15)

def test_table_15_ranges_in_si():
    assert LOWER[0] == pytest.approx(4000 * 4.4482216152605)                  # 4,000 lb
    assert UPPER[5] == pytest.approx(1.0e5 * 4.4482216152605 * 0.0254)       # 100,000 in*lb
    assert LOWER[3] == pytest.approx(-convert_units(8000.0, "inch*lbf", "N*m"))


def test_ccd_has_the_thesis_44_runs_on_the_bounds():
    runs = sa.ccd_loads(LOWER, UPPER)
    assert runs.shape == (sa.THESIS_CCD_CASES, 6)
    corners, axial = runs[:32], runs[32:]
    assert np.all(np.isclose(corners, LOWER) | np.isclose(corners, UPPER))
    # 2^(6-1) resolution-VI half fraction: every pair of factors sees all four level combinations
    # equally often (8 times).
    coded = np.sign(corners - 0.5 * (LOWER + UPPER))
    for i in range(6):
        for j in range(i + 1, 6):
            assert np.all(np.unique(coded[:, [i, j]], axis=0, return_counts=True)[1] == 8)
    # Face-centred axial runs: one factor on a bound, the others at the centre.
    off_center = ~np.isclose(axial, 0.5 * (LOWER + UPPER))
    assert np.all(off_center.sum(axis=1) == 1)


def test_latin_hypercube_has_one_case_per_bin():
    cases = sa.lhs_loads(LOWER, UPPER, 1000, seed=3)
    bins = np.floor((cases - LOWER) / (UPPER - LOWER) * 1000).astype(int)
    for j in range(6):
        assert np.array_equal(np.sort(bins[:, j]), np.arange(1000))


def test_exact_maxima_are_homogeneous_and_their_gradients_exact():
    """Maxima of |linear| functions (and of the von Mises norm) are positively homogeneous of
    degree one: f(2x) = 2 f(x), and by Euler's theorem f(x) = grad f(x) . x."""
    loads = loads_of(np.random.default_rng(0), 20)
    maxima, gradients = sa.exact_max_strains(SECTION, loads)
    doubled, _ = sa.exact_max_strains(SECTION, 2.0 * loads)
    assert np.allclose(doubled, 2.0 * maxima, rtol=1e-12)
    assert np.allclose(np.einsum("nkj,nj->nk", gradients, loads), maxima, rtol=1e-10, atol=1e-15)
    # Walls parallel to the section axes carry no gamma23 (t_y t_z = 0 on every wall).
    assert np.all(maxima[:, sa.RESPONSES.index("gamma23")] == 0.0)


# Accuracy against the exact recovery (Table 16)

def test_reduced_network_accuracy_on_held_out_cases(reduced):
    """A fifth of the thesis' sample and iterations: accept four times the thesis' von Mises
    validation std and twice its worst component std; mean errors within one std of zero (the
    full-size test asks for the thesis' centred errors, section 5.4.3)."""
    stats = reduced.validation
    assert stats["von_mises"].std < 4.0 * THESIS_VM_OVERALL_STD
    for response in sa.RESPONSES:
        assert stats[response].std < 2.0 * THESIS_WORST_OVERALL_STD, response
        assert abs(stats[response].mean) <= stats[response].std + 1e-9, response
    assert stats["gamma23"].max_abs == 0.0
    # Model fit error "typically smaller than the validation error, but not significantly".
    assert 0.5 < stats["von_mises"].std / reduced.fit["von_mises"].std < 2.0


@pytest.mark.slow
def test_full_size_network_reproduces_table_16():
    """The thesis' sample: 44 CCD + 1,000 LHS cases for training, 300 random cases held out."""
    result = sa.validate_strain_ann(seed=0)
    assert result.training_loads.shape == (1044, 6) and result.validation_loads.shape == (300, 6)
    stats = result.validation
    assert stats["von_mises"].std < sa.THESIS_VON_MISES_BAND            # 1 std inside the thesis' 2 std
    for response in sa.RESPONSES:
        assert stats[response].std < THESIS_WORST_OVERALL_STD, response
        assert abs(stats[response].mean) <= 0.2 * stats[response].std + 1e-9, response
        assert stats[response].within_two_std >= 0.93, response            # normal: 0.954
        assert 0.7 < (stats[response].std + 1e-12) / (result.fit[response].std + 1e-12) < 1.5, response


# Reproducibility

def test_training_is_reproducible_with_a_seed():
    loads = sa.training_loads(LOWER, UPPER, num_lhs=30, seed=5)
    maxima, gradients = sa.exact_max_strains(SECTION, loads)
    probe = loads_of(np.random.default_rng(1), 5)

    def trained(seed):
        ann = sa.StrainANN(LOWER, UPPER, hidden_nodes=3, num_iterations=30, seed=seed)
        return ann.fit(loads, maxima, gradients).predict(probe)

    assert np.array_equal(trained(0), trained(0))
    assert not np.allclose(trained(0), trained(1))
    assert np.array_equal(sa.training_loads(LOWER, UPPER, 30, seed=5), loads)


# Component

def test_component_matches_exact_recovery_and_has_partials(reduced):
    rng = np.random.default_rng(2)
    loads = loads_of(rng, 4)
    inputs = {name: loads[:, j] for j, name in enumerate(sa.LOAD_NAMES)}
    comp = StrainANNComp(surrogate=reduced.ann, num_cases=4)
    problem = run_component(comp, inputs)
    exact, _ = sa.exact_max_strains(SECTION, loads)
    error = (problem.get_val("max_strain") - exact) * 1e6
    assert np.all(np.abs(error) < 6.0 * np.array([reduced.validation[r].std + 1.0 for r in sa.RESPONSES]))
    # GENN's prediction casts to float (no complex step): central differences, relative steps.
    check_partials(StrainANNComp(surrogate=reduced.ann, num_cases=4), inputs, method="fd", step=1e-6,
                   step_calc="rel", atol=1e-14, rtol=1e-5)


def test_component_drives_a_strain_constraint(reduced):
    """The thesis' use (Eq. 6.6): the maximum von Mises strain of a load case as a constraint;
    total derivatives through the component against central differences."""
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("ann", StrainANNComp(surrogate=reduced.ann), promotes=["*"])
    problem.model.add_design_var("lag_moment", lower=LOWER[5], upper=UPPER[5], ref=UPPER[5])
    problem.model.add_design_var("flap_moment", lower=LOWER[4], upper=UPPER[4], ref=UPPER[4])
    problem.model.add_constraint("max_strain", indices=[6], flat_indices=True, upper=3.9e-3, ref=1e-3)
    problem.model.add_objective("lag_moment", ref=-UPPER[5])
    problem.setup()
    problem.set_val("lag_moment", 0.4 * UPPER[5])
    problem.set_val("flap_moment", -0.3 * UPPER[4])
    problem.run_model()
    assert_check_totals(problem.check_totals(method="fd", form="central", step=1e-6, step_calc="rel",
                                             out_stream=None), atol=1e-8, rtol=1e-5)


# Bad input

def test_untrained_network_is_refused():
    ann = sa.StrainANN(LOWER, UPPER)
    with pytest.raises(RuntimeError, match="not trained"):
        ann.predict(0.5 * (LOWER + UPPER))
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("ann", StrainANNComp(surrogate=ann))
    with pytest.raises(ValueError, match="not trained"):
        problem.setup()
    with pytest.raises(TypeError, match="surrogate"):
        StrainANNComp(surrogate="network")


def test_wrong_shapes_are_refused(reduced):
    with pytest.raises(ValueError, match=r"shape \(n_cases, 6\)"):
        reduced.ann.predict(np.zeros((3, 5)))
    ann = sa.StrainANN(LOWER, UPPER, num_iterations=10)
    loads = sa.ccd_loads(LOWER, UPPER)
    with pytest.raises(ValueError, match="max_strains must have shape"):
        ann.fit(loads, np.zeros((44, 6)))
    with pytest.raises(ValueError, match="needs the training gradients"):
        ann.fit(loads, np.zeros((44, 7)))
    with pytest.raises(ValueError, match="finite"):
        ann.fit(loads, np.full((44, 7), np.nan), np.zeros((44, 7, 6)))
    with pytest.raises(ValueError, match="'torque' has"):
        sa.StrainANN(LOWER, np.where(np.arange(6) == 3, LOWER, UPPER))
    with pytest.raises(ValueError, match="unknown responses"):
        sa.StrainANN(LOWER, UPPER, hidden_nodes={"eps99": 3})


def test_loads_out_of_training_range_warn_or_raise(reduced):
    loads = 0.5 * (LOWER + UPPER)
    loads[3] = 2.0 * UPPER[3]                                          # twice the largest torque
    with pytest.warns(sa.StrainSurrogateRangeWarning, match="'torque'"):
        reduced.ann.predict(loads)
    with pytest.raises(ValueError, match="'torque'"):
        reduced.ann.predict(loads, out_of_range="raise")
    inputs = {name: loads[j] for j, name in enumerate(sa.LOAD_NAMES)}
    with pytest.warns(sa.StrainSurrogateRangeWarning, match="'torque'"):
        run_component(StrainANNComp(surrogate=reduced.ann), inputs)
    with pytest.raises(om.AnalysisError, match="'torque'"):
        run_component(StrainANNComp(surrogate=reduced.ann, out_of_range="raise"), inputs)
    with pytest.raises(ValueError, match="outside the surrogate's ranges"):
        sa.StrainANN(LOWER, UPPER).fit(loads[None, :].repeat(10, 0), np.zeros((10, 7)), np.zeros((10, 7, 6)))
